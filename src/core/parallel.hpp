// Parallel loops that cost nothing for small scenes. A `#pragma omp parallel for if(...)`
// still enters the OpenMP runtime (about a microsecond per loop), which a scene of one or
// two grains would pay several times a step; here a short loop is a plain loop.
// Each index writes only its own slots, so the result does not depend on the thread count.
// Each thread calls its own copy of the body, and so does the loop on one thread: the caller's
// body is reached through a reference, and as far as the compiler knows a store in the loop
// may change it (a double stored through a pointer may be one of its captured doubles), so
// it reloaded the captured values each iteration; a local copy whose address never escapes
// keeps them in registers (callgrind, bench N 4500: 18 % fewer instructions per
// one-thread step for the plain model, 13 % for the thesis model, the same bits).
//
// Thread ranges follow each thread's measured speed (ThreadShares). The two vCPUs of the
// machine this was written on do not run at the same speed when both work in one process
// (2026-12-13, bench N 18000 plain, two threads bound to vCPUs {0},{1} and then {1},{0}: the
// thread on vCPU 1 took 92 us for its half of the gather, the one on vCPU 0 50 us, whichever
// thread sat where; two separate one-thread processes ran at full speed side by side). With
// equal ranges every loop waits for the slower vCPU; so each loop (each call site, that is
// each body type, and each calling thread) gives thread t a contiguous range in proportion to
// its speed on that loop in the earlier calls. Which thread computes an index never changes a
// result: each index writes only its own slots, and OR and max are exact in any order.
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

namespace detail {

// No second loop (shared_ranges).
struct NoThen {
  template <class R>
  R operator()(R none, int, int) const { return none; }
};

// One parallel region over [0, n): each thread calls range(begin, end) on its own range of
// `shares`, then then(result, t, nt) (a short second loop, not timed), and its result is
// combined into `result` with `join`, which must be exact in any order (OR, max).
template <class R, class Range, class Join, class Then = NoThen>
inline R shared_ranges(ThreadShares& shares, std::size_t n, R result, Range&& range, Join&& join,
                       Then&& then = Then{}) {
  int team = 1;
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (t == 0) team = nt;
    const std::size_t a = shares.bound(n, t, nt), e = shares.bound(n, t + 1, nt);
    const double t0 = omp_get_wtime();
    const R mine = range(a, e);
    shares.measured(t, e - a, omp_get_wtime() - t0);
    const R part = join(mine, then(R{}, t, nt));
#pragma omp critical(dem2d_shared_ranges_join)
    result = join(result, part);
  }
  shares.update(team);
  return result;
}

}  // namespace detail

// range(begin, end) on each thread's own range of [0, n) (a copy of `range` per thread),
// the results combined with `join`, which must be exact in any order (OR, max); on one
// thread join(init, range(0, n)). For loops whose body wants its whole range at once (blocks
// of simd_width grains, or stages fused block by block). `shares` is one per call site and
// calling thread: a static thread_local of the instantiation for that range type.
template <class R, class Range, class Join>
inline R parallel_reduce(std::size_t n, R init, Range&& range, Join&& join, std::size_t work = 0) {
  if (parallel_worth(work ? work : n)) {
    static thread_local ThreadShares shares;
    return detail::shared_ranges(shares, n, init, [&](std::size_t a, std::size_t e) {
      auto r = range;
      return r(a, e);
    }, join);
  }
  auto r = range;
  return join(init, r(std::size_t(0), n));
}

// body(k) for every k in [0, n), each thread on its own copy of the body (see above).
template <class Body>
inline void parallel_for(std::size_t n, Body&& body, std::size_t work = 0) {
  parallel_reduce(n, 0, [&body](std::size_t a, std::size_t e) {
    auto b = body;
    for (std::size_t k = a; k < e; ++k) b(k);
    return 0;
  }, [](int x, int) { return x; }, work);
}

namespace detail {

// The OR of body(k) over [a, e), on the calling thread's own copy of the body.
template <class Body>
inline int any_over(const Body& body, std::size_t a, std::size_t e) {
  auto b = body;
  int flag = 0;
  for (std::size_t k = a; k < e; ++k) flag |= b(k);
  return flag;
}

}  // namespace detail

// parallel_any (below) over [0, n), then over [0, m) of a second body in the same region, split
// evenly: a loop too short to pay for a region of its own (the grain-wall pairs after the
// grain pairs). The result is the OR of all flags of both.
template <class Body, class Then>
inline int parallel_any_then(std::size_t n, Body&& body, std::size_t m, Then&& then, std::size_t work = 0) {
  if (parallel_worth(work ? work : n)) {
    static thread_local ThreadShares shares;
    return detail::shared_ranges(shares, n, 0, [&](std::size_t a, std::size_t e) {
      return detail::any_over(body, a, e);
    }, [](int x, int y) { return x | y; }, [&](int, int t, int nt) {
      return detail::any_over(then, m * std::size_t(t) / std::size_t(nt), m * std::size_t(t + 1) / std::size_t(nt));
    });
  }
  const int flag = detail::any_over(body, 0, n);  // the first loop first, as in the region
  return flag | detail::any_over(then, 0, m);
}

// The same as parallel_for for a body that returns a flag; the result is the OR of all flags.
template <class Body>
inline int parallel_any(std::size_t n, Body&& body, std::size_t work = 0) {
  return parallel_any_then(n, body, 0, [](std::size_t) { return 0; }, work);
}

// Splits [0, n) into one contiguous range per thread, in thread order (in proportion to the
// threads' measured speeds, at least ThreadShares::min_items(n, threads) each), and calls
// body(begin, end, phase) for phase 0, 1, ..., phases - 1: every thread ends a phase before
// any thread starts the next. One thread: the phases in order over [0, n).
template <class Body>
inline void parallel_phases(std::size_t n, int phases, Body&& body, std::size_t work = 0) {
  if (parallel_worth(work ? work : n)) {
    static thread_local ThreadShares mine;
    ThreadShares& shares = mine;  // the calling thread's, also inside the team
    int team = 1;
#pragma omp parallel
    {
      auto b = body;
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      if (t == 0) team = nt;
      const std::size_t a = shares.bound(n, t, nt), e = shares.bound(n, t + 1, nt);
      double busy = 0.0;
      for (int phase = 0; phase < phases; ++phase) {
        const double t0 = omp_get_wtime();
        b(a, e, phase);
        busy += omp_get_wtime() - t0;
#pragma omp barrier
      }
      shares.measured(t, e - a, busy);
    }
    shares.update(team);
  } else {
    auto b = body;
    for (int phase = 0; phase < phases; ++phase) b(std::size_t(0), n, phase);
  }
}

}  // namespace dem2d
