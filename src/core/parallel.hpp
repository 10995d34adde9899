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
#pragma once
#include <cstddef>
#include <omp.h>

namespace dem2d {

// Loops over fewer grains or pairs than this run on one thread. `work` is that number; a loop
// over blocks of simd_width items passes the item count, so the threshold does not move with
// the block size.
// With one thread (--threads 1) no loop enters the OpenMP runtime at all.
inline bool parallel_worth(std::size_t work) { return work >= 2048 && omp_get_max_threads() > 1; }

template <class Body>
inline void parallel_for(std::size_t n, Body&& body, std::size_t work = 0) {
  if (parallel_worth(work ? work : n)) {
#pragma omp parallel
    {
      auto b = body;
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < n; ++k) b(k);
    }
  } else {
    auto b = body;
    for (std::size_t k = 0; k < n; ++k) b(k);
  }
}

// The same for a body that returns a flag; the result is the OR of all flags.
template <class Body>
inline int parallel_any(std::size_t n, Body&& body, std::size_t work = 0) {
  int flag = 0;
  if (parallel_worth(work ? work : n)) {
#pragma omp parallel reduction(| : flag)
    {
      auto b = body;
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < n; ++k) flag |= b(k);
    }
  } else {
    auto b = body;
    for (std::size_t k = 0; k < n; ++k) flag |= b(k);
  }
  return flag;
}

// parallel_any for a body that is plain arithmetic on arrays indexed by k alone (no
// indirection, no branches): `omp simd` lets the compiler vectorise it, which it cannot
// prove safe itself for many arrays. Each lane does the same IEEE operations, so the
// results are the same bits (no FMA contraction: -mno-fma -ffp-contract=off, CMakeLists.txt).
template <class Body>
inline int parallel_any_simd(std::size_t n, Body&& body, std::size_t work = 0) {
  int flag = 0;
  if (parallel_worth(work ? work : n)) {
#pragma omp parallel
    {
      auto b = body;
#pragma omp for simd schedule(static) reduction(| : flag)
      for (std::size_t k = 0; k < n; ++k) flag |= b(k);
    }
  } else {
    auto b = body;
#pragma omp simd reduction(| : flag)
    for (std::size_t k = 0; k < n; ++k) flag |= b(k);
  }
  return flag;
}

// The largest value of body(k) (>= 0).
template <class Body>
inline double parallel_max(std::size_t n, Body&& body, std::size_t work = 0) {
  double m = 0.0;
  if (parallel_worth(work ? work : n)) {
#pragma omp parallel reduction(max : m)
    {
      auto b = body;
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < n; ++k) { const double v = b(k); m = v > m ? v : m; }
    }
  } else {
    auto b = body;
    for (std::size_t k = 0; k < n; ++k) { const double v = b(k); m = v > m ? v : m; }
  }
  return m;
}

// Splits [0, n) into one contiguous range per thread, in thread order, each of n / threads
// grains rounded down or up, and calls body(begin, end, phase) for phase 0, 1,
// ..., phases - 1: every thread ends a phase before any thread starts the next. One thread:
// the phases in order over [0, n).
template <class Body>
inline void parallel_phases(std::size_t n, int phases, Body&& body, std::size_t work = 0) {
  if (parallel_worth(work ? work : n)) {
#pragma omp parallel
    {
      auto b = body;
      const std::size_t t = std::size_t(omp_get_thread_num()), nt = std::size_t(omp_get_num_threads());
      const std::size_t a = n * t / nt, e = n * (t + 1) / nt;
      for (int phase = 0; phase < phases; ++phase) {
        b(a, e, phase);
#pragma omp barrier
      }
    }
  } else {
    auto b = body;
    for (int phase = 0; phase < phases; ++phase) b(std::size_t(0), n, phase);
  }
}

}  // namespace dem2d
