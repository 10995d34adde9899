// Where two disks (or a disk and a wall point, rj = 0) touch: unit normal n from i towards
// j and overlap delta = r_i + r_j - |x_j - x_i| (thesis eq. 2.3 writes D_n = -delta).
// One function for the contact stage and for the measurements that ask later
// (World::pair_state): the pair arrays keep no normal or overlap, so the two must do the
// same operations in the same order to give the same bits.
// T is double for one contact, vdouble for simd_width contacts at once (core/simd.hpp).
#pragma once
#include "core/simd.hpp"

namespace dem2d {

template <class T>
struct ContactGeometryT {
  T nx, ny;           // unit normal from i towards j
  T delta;            // overlap [m], > 0 in contact
  mask_of<T> touch;   // |x_j - x_i| < r_i + r_j
};

template <class T>
inline ContactGeometryT<T> contact_geometry(T xi, T yi, T xj, T yj, T ri, T rj) {
  const T dx = xj - xi, dy = yj - yi;
  const T rs = ri + rj;
  const T d2 = dx * dx + dy * dy;
  const T d = sqrt_of(d2);
  const T inv_d = 1.0 / d;
  return {dx * inv_d, dy * inv_d, rs - d, not_of(d2 >= rs * rs)};
}

}  // namespace dem2d
