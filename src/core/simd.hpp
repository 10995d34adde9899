// A few pairs at once: the lane type of the pair loop and the handful of operations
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
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#if defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace dem2d {

#if defined(__AVX512F__)
inline constexpr int simd_width = 8;  // 512-bit lanes (x86-64-v4)
#elif defined(__AVX__)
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
inline bool any_of(vmask m) {  // the lanes' sign bits in one instruction
#if defined(__AVX512F__)
  return _mm512_test_epi64_mask((__m512i)m, (__m512i)m) != 0;
#elif defined(__AVX__)
  return _mm256_movemask_pd((__m256d)m) != 0;
#else
  return _mm_movemask_pd((__m128d)m) != 0;
#endif
}

// |v|: clears the sign bit, as std::fabs does.
inline double abs_of(double v) { return std::fabs(v); }
inline vdouble abs_of(vdouble v) {
  return (vdouble)((vmask)v & (vmask{} + 0x7fffffffffffffffL));
}

// Correctly rounded in both forms (IEEE 754), so the lanes equal std::sqrt.
inline double sqrt_of(double v) { return std::sqrt(v); }
inline vdouble sqrt_of(vdouble v) {
#if defined(__AVX512F__)
  // the masked form with every lane selected is the same instruction; GCC 12's _mm512_sqrt_pd
  // passes an undefined source that -Wmaybe-uninitialized reports at every use
  return (vdouble)_mm512_mask_sqrt_pd((__m512d)v, __mmask8(0xFF), (__m512d)v);
#elif defined(__AVX__)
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
// Records of four consecutive doubles (a packed grain, a PairForce) to and from lanes:
// gather4 puts field f of the record at rec[l] + offset into lane l of out[f]; scatter4 is the
// reverse. A transpose in registers: W wide loads or stores instead of 4 W scalar ones.
typedef long long vindex __attribute__((vector_size(8 * simd_width)));
#if defined(__AVX512F__)
// Records l = 0..7 as out[f] lane l: pairs of records as one 512-bit value ([rec 2m | rec 2m+1]),
// then two rounds of two-source permutes (one instruction each).
inline vdouble join4(const double* lo, const double* hi) {
  vdouble4 a, b;
  std::memcpy(&a, lo, sizeof a); std::memcpy(&b, hi, sizeof b);
  return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}
inline void transpose_records(vdouble a, vdouble c, vdouble e, vdouble g, vdouble out[4]) {
  const vdouble t0 = __builtin_shuffle(a, c, vindex{0, 4, 8, 12, 1, 5, 9, 13});   // f0, f1 of records 0-3
  const vdouble t1 = __builtin_shuffle(a, c, vindex{2, 6, 10, 14, 3, 7, 11, 15});  // f2, f3 of records 0-3
  const vdouble t2 = __builtin_shuffle(e, g, vindex{0, 4, 8, 12, 1, 5, 9, 13});   // records 4-7
  const vdouble t3 = __builtin_shuffle(e, g, vindex{2, 6, 10, 14, 3, 7, 11, 15});
  out[0] = __builtin_shuffle(t0, t2, vindex{0, 1, 2, 3, 8, 9, 10, 11});
  out[1] = __builtin_shuffle(t0, t2, vindex{4, 5, 6, 7, 12, 13, 14, 15});
  out[2] = __builtin_shuffle(t1, t3, vindex{0, 1, 2, 3, 8, 9, 10, 11});
  out[3] = __builtin_shuffle(t1, t3, vindex{4, 5, 6, 7, 12, 13, 14, 15});
}
inline void store_halves(double* lo, double* hi, vdouble v) {
  const vdouble4 a = __builtin_shufflevector(v, v, 0, 1, 2, 3), b = __builtin_shufflevector(v, v, 4, 5, 6, 7);
  std::memcpy(lo, &a, sizeof a); std::memcpy(hi, &b, sizeof b);
}
#elif defined(__AVX__)
// 4 x 4 transpose: row l of the result is column l of the input
inline void transpose4x4(vdouble a, vdouble b, vdouble c, vdouble d, vdouble out[4]) {
  const vdouble t0 = __builtin_shuffle(a, b, vindex{0, 4, 2, 6});  // a0 b0 a2 b2
  const vdouble t1 = __builtin_shuffle(a, b, vindex{1, 5, 3, 7});  // a1 b1 a3 b3
  const vdouble t2 = __builtin_shuffle(c, d, vindex{0, 4, 2, 6});  // c0 d0 c2 d2
  const vdouble t3 = __builtin_shuffle(c, d, vindex{1, 5, 3, 7});  // c1 d1 c3 d3
  out[0] = __builtin_shuffle(t0, t2, vindex{0, 1, 4, 5});
  out[1] = __builtin_shuffle(t1, t3, vindex{0, 1, 4, 5});
  out[2] = __builtin_shuffle(t0, t2, vindex{2, 3, 6, 7});
  out[3] = __builtin_shuffle(t1, t3, vindex{2, 3, 6, 7});
}
#endif

inline vdouble load(const double* p) { vdouble v; std::memcpy(&v, p, sizeof v); return v; }
inline void store(double* p, vdouble v) { std::memcpy(p, &v, sizeof v); }

// Written out lane by lane (no loops over lanes): a loop over an array of lanes made GCC copy
// the records through the stack.
inline void gather4(const double* const rec[simd_width], std::size_t offset, vdouble out[4]) {
#if defined(__AVX512F__)
  transpose_records(join4(rec[0] + offset, rec[1] + offset), join4(rec[2] + offset, rec[3] + offset),
                    join4(rec[4] + offset, rec[5] + offset), join4(rec[6] + offset, rec[7] + offset), out);
#elif defined(__AVX__)
  transpose4x4(load(rec[0] + offset), load(rec[1] + offset), load(rec[2] + offset),
               load(rec[3] + offset), out);
#else
  const vdouble lo0 = load(rec[0] + offset), hi0 = load(rec[0] + offset + 2);
  const vdouble lo1 = load(rec[1] + offset), hi1 = load(rec[1] + offset + 2);
  out[0] = __builtin_shuffle(lo0, lo1, vindex{0, 2});
  out[1] = __builtin_shuffle(lo0, lo1, vindex{1, 3});
  out[2] = __builtin_shuffle(hi0, hi1, vindex{0, 2});
  out[3] = __builtin_shuffle(hi0, hi1, vindex{1, 3});
#endif
}

inline void scatter4(vdouble f0, vdouble f1, vdouble f2, vdouble f3, double* const rec[simd_width]) {
#if defined(__AVX512F__)
  const vdouble u0 = __builtin_shuffle(f0, f1, vindex{0, 8, 1, 9, 2, 10, 3, 11});  // (f0, f1) of lanes 0-3
  const vdouble u1 = __builtin_shuffle(f0, f1, vindex{4, 12, 5, 13, 6, 14, 7, 15});
  const vdouble u2 = __builtin_shuffle(f2, f3, vindex{0, 8, 1, 9, 2, 10, 3, 11});  // (f2, f3) of lanes 0-3
  const vdouble u3 = __builtin_shuffle(f2, f3, vindex{4, 12, 5, 13, 6, 14, 7, 15});
  store_halves(rec[0], rec[1], __builtin_shuffle(u0, u2, vindex{0, 1, 8, 9, 2, 3, 10, 11}));
  store_halves(rec[2], rec[3], __builtin_shuffle(u0, u2, vindex{4, 5, 12, 13, 6, 7, 14, 15}));
  store_halves(rec[4], rec[5], __builtin_shuffle(u1, u3, vindex{0, 1, 8, 9, 2, 3, 10, 11}));
  store_halves(rec[6], rec[7], __builtin_shuffle(u1, u3, vindex{4, 5, 12, 13, 6, 7, 14, 15}));
#elif defined(__AVX__)
  vdouble r[4];
  transpose4x4(f0, f1, f2, f3, r);
  store(rec[0], r[0]); store(rec[1], r[1]); store(rec[2], r[2]); store(rec[3], r[3]);
#else
  store(rec[0], __builtin_shuffle(f0, f1, vindex{0, 2})); store(rec[0] + 2, __builtin_shuffle(f2, f3, vindex{0, 2}));
  store(rec[1], __builtin_shuffle(f0, f1, vindex{1, 3})); store(rec[1] + 2, __builtin_shuffle(f2, f3, vindex{1, 3}));
#endif
}

// The same for one contact (T = double), so a loop body written once serves lanes and tail.
inline void gather4(const double* const rec[1], std::size_t offset, double out[4]) {
  for (int f = 0; f < 4; ++f) out[f] = rec[0][offset + f];
}
inline void scatter4(double f0, double f1, double f2, double f3, double* const rec[1]) {
  rec[0][0] = f0; rec[0][1] = f1; rec[0][2] = f2; rec[0][3] = f3;
}
inline void store(double* p, double v) { *p = v; }
inline double load(const double* p, double) { return *p; }
inline vdouble load(const double* p, vdouble) { return load(p); }
inline void store_flags(std::int32_t* p, bool m) { *p = m; }

// A mask's lanes as 32-bit 1 / 0 (the int32 flags of PairArrays::slip).
typedef int vint32 __attribute__((vector_size(4 * simd_width)));
inline void store_flags(std::int32_t* p, vmask m) {
  const vint32 v = -__builtin_convertvector(m, vint32);
  std::memcpy(p, &v, sizeof v);
}

// The largest lane (the value itself for one contact or grain).
inline double max_lane(double v) { return v; }
inline double max_lane(vdouble v) {
  double m = v[0];
  for (int l = 1; l < simd_width; ++l) m = v[l] > m ? v[l] : m;
  return m;
}


}  // namespace dem2d
