// A few pairs at once: the lane type of the pair loop (issue 5) and the handful of operations
// the contact laws need, for `double` (one contact) and `vdouble` (simd_width contacts).
// The laws are written once as templates on the value type T (contact/*.hpp): the wall
// contacts, the loop's tail and the unit tests use T = double, the grain pairs T = vdouble.
// Every lane does exactly the IEEE operations the scalar code does, in the same order
// (no FMA contraction, -ffp-contract=off in CMakeLists.txt), so a contact gives the same bits
// in a lane as alone, and the thread count, which moves the tail, changes nothing.
// GCC/Clang vector extensions: +, -, *, / and comparisons act lane by lane, a comparison
// gives a mask of 0 / -1 lanes, and `m ? a : b` picks lane by lane.
#pragma once
#include <cmath>
#include <cstring>
#include <type_traits>
#if defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace dem2d {

#if defined(__AVX__)
inline constexpr int simd_width = 4;  // 256-bit lanes (x86-64-v3)
#else
inline constexpr int simd_width = 2;  // 128-bit lanes (SSE2, every x86-64)
#endif

typedef double vdouble __attribute__((vector_size(8 * simd_width)));
// what a comparison of two vdouble gives (64-bit integer lanes, 0 or -1)
using vmask = decltype(vdouble{} < vdouble{});

// The mask type of a value type: bool for double, vmask for vdouble.
template <class T> using mask_of = decltype(T{} < T{});

template <class T> inline T splat(double v) {
  if constexpr (std::is_same_v<T, double>) return v;
  else return T{} + v;
}

inline double select(bool m, double a, double b) { return m ? a : b; }
inline vdouble select(vmask m, vdouble a, vdouble b) { return m ? a : b; }

// Lane-wise not: !m for one contact, ~m for a vector (whose lanes are 0 or -1).
inline bool not_of(bool m) { return !m; }
inline vmask not_of(vmask m) { return ~m; }

inline bool any_of(bool m) { return m; }
inline bool any_of(vmask m) {
  long r = 0;
  for (int l = 0; l < simd_width; ++l) r |= m[l];
  return r != 0;
}

// |v|: clears the sign bit, as std::fabs does.
inline double abs_of(double v) { return std::fabs(v); }
inline vdouble abs_of(vdouble v) {
  return (vdouble)((vmask)v & (vmask{} + 0x7fffffffffffffffL));
}

// Correctly rounded in both forms (IEEE 754), so the lanes equal std::sqrt.
inline double sqrt_of(double v) { return std::sqrt(v); }
inline vdouble sqrt_of(vdouble v) {
#if defined(__AVX__)
  return (vdouble)_mm256_sqrt_pd((__m256d)v);
#else
  return (vdouble)_mm_sqrt_pd((__m128d)v);
#endif
}

// std::max(a, b) and std::min(a, b) lane by lane: (a < b) ? b : a and (b < a) ? b : a.
template <class T> inline T max_of(T a, T b) { return select(a < b, b, a); }
template <class T> inline T min_of(T a, T b) { return select(b < a, b, a); }

// sign(v) in {-1, 0, 1} (0 for v = 0), as a value.
inline double sign_of(double v) { return (v > 0.0) - (v < 0.0); }
inline vdouble sign_of(vdouble v) {
  const vdouble zero{};
  return select(v > zero, zero + 1.0, select(v < zero, zero - 1.0, zero));
}

// Four doubles as one value, whatever simd_width is: a record of four fields summed field by
// field (one AVX add, or two SSE2 adds).
typedef double vdouble4 __attribute__((vector_size(32)));
inline vdouble4 load4(const double* p) { vdouble4 v; std::memcpy(&v, p, sizeof v); return v; }

inline vdouble load(const double* p) { vdouble v; std::memcpy(&v, p, sizeof v); return v; }
inline void store(double* p, vdouble v) { std::memcpy(p, &v, sizeof v); }

}  // namespace dem2d
