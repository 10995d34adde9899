// Rolling resistance by a shifted normal force (thesis eq. 4.5-4.6):
//   M_r = -lambda Fn w'/|w'|, w' = omega_i - omega_j, lambda = psi sqrt(r^2 - (r - delta/2)^2).
// The sign function is undefined at w' = 0 and, applied literally, makes a resting disk
// chatter. Here the torque is the smaller of lambda Fn and the torque that brings the
// predicted relative spin to exactly zero in this step (rolling_params.hpp, stop_limit), so
// a disk whose driving torque is below lambda Fn stays at rest to round-off.
// r in eq. 4.6: the grain radius on a wall; for two grains the harmonic mean
// 2 r_i r_j / (r_i + r_j), so both grains receive the same torque (angular momentum balance)
// and equal grains get exactly the thesis's r_i.
// Written without branches (selects) so that T may be a vector of contacts (core/simd.hpp).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"

namespace dem2d {

template <class T>
inline T shifted_normal_lever(double psi, T r, T delta) {
  const T a = r - 0.5 * delta;
  const T s = r * r - a * a;  // = r delta - delta^2/4
  const T zero = splat<T>(0.0);
  // the square root of a negative s is never used; max keeps it out of the lanes
  return select(s > zero, psi * sqrt_of(max_of(s, zero)), zero);
}

struct RollingShiftedNormal {
  static constexpr bool active = true;
  static constexpr const char* name = "shifted_normal";
  template <class T>
  static T torque(const RollingParams& p, const KinematicsT<T>& k, const RollingInputT<T>& in) {
    const T zero = splat<T>(0.0);
    const T full = shifted_normal_lever(p.psi, k.r_lever, k.delta) * in.fn;
    const T mag = min_of(full, stop_limit(in, k.dt));
    const T m = select(in.spin_pred > zero, -mag, mag);
    return select(mask_of<T>((in.spin_pred == zero) | (in.fn <= zero)), zero, m);
  }
};

}  // namespace dem2d
