// Parallel stages that cost nothing for small scenes. A `#pragma omp parallel for if(...)`
// still enters the OpenMP runtime (about a microsecond per loop), which a scene of one or
// two grains would pay several times a step; here a short loop is a plain loop.
// Each index writes only its own slots, so the result does not depend on the thread count.
// Each thread calls its own copy of the body, and so does the loop on one thread: the caller's
// body is reached through a reference, and as far as the compiler knows a store in the loop
// may change it (a double stored through a pointer may be one of its captured doubles), so
// it reloaded the captured values each iteration; a local copy whose address never escapes
// keeps them in registers (fewer instructions per step, the same bits).
//
// Thread ranges follow each thread's measured speed (ThreadShares). Two threads of one process
// need not run at the same speed (on a shared virtual machine one vCPU may be slower than the
// other, whichever thread sits on it). With equal ranges every stage waits for the slower
// thread; so thread t gets a contiguous range of grains in proportion to its speed over the
// stages of the earlier steps (TeamRanges), the same range in every stage of a step. Which thread computes an index never changes a result:
// each index writes only its own slots, and OR and max are exact in any order.
#pragma once
#include <algorithm>
#include <cstddef>
#include <omp.h>

namespace dem2d {

// Loops over fewer grains or pairs than this run on one thread. `work` is that number; a loop
// over blocks of simd_width items passes the item count, so the threshold does not move with
// the block size.
// With one thread (--threads 1) no loop enters the OpenMP runtime at all.
inline bool parallel_worth(std::size_t work) { return work >= 2048 && omp_get_max_threads() > 1; }

// The contiguous range of each thread of a team over n items, in thread order, in proportion
// to the speed (items per second) each thread had on this loop in the earlier calls, smoothed
// over about four calls. A share stays within [1/2, 3/2] of the equal one before it is
// normalised, so a range never holds fewer than min_items(n, threads) items. A team of more
// than max_threads gets equal ranges and is not timed.
class ThreadShares {
 public:
  static constexpr int max_threads = 64;

  // the first item of thread t of a team of nt (t = nt: n)
  std::size_t bound(std::size_t n, int t, int nt) const {
    if (t >= nt) return n;
    if (nt != nt_) return n * std::size_t(t) / std::size_t(nt);
    return std::min(n, std::size_t(cum_[t] * double(n)));
  }
  // the fewest items a thread's range can hold
  static std::size_t min_items(std::size_t n, int nt) {
    if (nt <= 1) return n;
    const std::size_t m = n / std::size_t(3 * nt);
    return m > 1 ? m - 1 : 0;
  }
  // thread t's own record of its last call (its own cache line)
  void measured(int t, std::size_t items, double seconds) {
    if (t < max_threads) slot_[t] = {double(items), seconds};
  }
  // after the team has joined: the shares of the next call
  void update(int nt) {
    if (nt < 2 || nt > max_threads) return;
    if (nt != nt_) {
      for (int t = 0; t < nt; ++t) share_[t] = 1.0 / nt;
      nt_ = nt;
    }
    double rate[max_threads], sum = 0.0;
    for (int t = 0; t < nt; ++t) {
      if (!(slot_[t].seconds > 0.0) || !(slot_[t].items > 0.0)) return;  // nothing to learn from
      rate[t] = slot_[t].items / slot_[t].seconds;
      sum += rate[t];
    }
    constexpr double gain = 0.25;
    double total = 0.0;
    for (int t = 0; t < nt; ++t) {
      const double target = rate[t] / sum;
      share_[t] = std::clamp((1.0 - gain) * share_[t] + gain * target, 0.5 / nt, 1.5 / nt);
      total += share_[t];
    }
    double c = 0.0;
    for (int t = 0; t < nt; ++t) { share_[t] /= total; cum_[t] = c; c += share_[t]; }
  }

 private:
  struct alignas(64) Slot { double items = 0.0, seconds = 0.0; };
  Slot slot_[max_threads];
  double share_[max_threads] = {};
  double cum_[max_threads] = {};
  int nt_ = 0;
};

// One split of [0, n) grains that every parallel stage of a step uses, so that a thread
// packs, computes the pairs of (by their first grain), gathers and moves the same grains in
// every stage and every step: their data stays in the caches of the core that last wrote it.
// Two cores need not share a cache (a line passed between them can cost far more than a cache
// hit), and with a split per loop every step would move the lines between the split points of
// different loops from one core to the other. The split follows the threads'
// speeds over all the stages of the earlier steps (ThreadShares).
class TeamRanges {
 public:
  // The split for the next stages: called between steps, outside any parallel region.
  void plan(std::size_t n) {
    nt_ = parallel_worth(n) ? std::min(omp_get_max_threads(), ThreadShares::max_threads) : 1;
    for (int t = 0; t <= nt_; ++t) bound_[t] = shares_.bound(n, t, nt_);
  }
  int threads() const { return nt_; }
  std::size_t begin(int t) const { return bound_[t]; }
  std::size_t end(int t) const { return bound_[t + 1]; }
  std::size_t shortest() const {
    std::size_t m = end(0) - begin(0);
    for (int t = 1; t < nt_; ++t) m = std::min(m, end(t) - begin(t));
    return m;
  }
  // thread t's time in a stage (its own cache line)
  void busy(int t, double seconds) { if (t < ThreadShares::max_threads) busy_[t].seconds += seconds; }
  // After the stages of a step: the speeds they showed decide the next split.
  void learn() {
    if (nt_ < 2) return;
    for (int t = 0; t < nt_; ++t) {
      shares_.measured(t, end(t) - begin(t), busy_[t].seconds);
      busy_[t].seconds = 0.0;
    }
    shares_.update(nt_);
  }

 private:
  struct alignas(64) Busy { double seconds = 0.0; };
  ThreadShares shares_;
  std::size_t bound_[ThreadShares::max_threads + 1] = {};
  Busy busy_[ThreadShares::max_threads];
  int nt_ = 1;
};

// range(begin, end) on each range of `team` (a copy of `range` per thread), the results
// combined with `join`, which must be exact in any order (OR, max). A team smaller than
// planned (OMP_THREAD_LIMIT) takes the ranges in turn, so every range is done once.
template <class R, class Range, class Join>
inline R team_reduce(TeamRanges& team, R init, Range&& range, Join&& join) {
  const int nt = team.threads();
  if (nt < 2) {
    auto r = range;
    return join(init, r(team.begin(0), team.end(0)));
  }
  R result = init;
#pragma omp parallel num_threads(nt)
  {
    auto r = range;
    const int t = omp_get_thread_num(), got = omp_get_num_threads();
    const double t0 = omp_get_wtime();
    R mine = init;
    for (int u = t; u < nt; u += got) mine = join(mine, r(team.begin(u), team.end(u)));
    team.busy(t, omp_get_wtime() - t0);
#pragma omp critical(dem2d_team_join)
    result = join(result, mine);
  }
  return result;
}

// range(begin, end) on each range of `team`, for a stage that returns nothing.
template <class Range>
inline void team_for(TeamRanges& team, Range&& range) {
  team_reduce(team, 0, [&range](std::size_t a, std::size_t e) {
    auto r = range;
    r(a, e);
    return 0;
  }, [](int x, int) { return x; });
}

// body(begin, end, phase) on each range of `team` for phase 0, 1, ..., phases - 1: every
// range ends a phase before any starts the next. One thread: the phases in order.
template <class Body>
inline void team_phases(TeamRanges& team, int phases, Body&& body) {
  const int nt = team.threads();
  if (nt < 2) {
    auto b = body;
    for (int phase = 0; phase < phases; ++phase) b(team.begin(0), team.end(0), phase);
    return;
  }
#pragma omp parallel num_threads(nt)
  {
    auto b = body;
    const int t = omp_get_thread_num(), got = omp_get_num_threads();
    double busy = 0.0;
    for (int phase = 0; phase < phases; ++phase) {
      const double t0 = omp_get_wtime();
      for (int u = t; u < nt; u += got) b(team.begin(u), team.end(u), phase);
      busy += omp_get_wtime() - t0;
#pragma omp barrier
    }
    team.busy(t, busy);
  }
}

}  // namespace dem2d
