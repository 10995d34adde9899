// Parameters of the rolling-resistance laws.
#pragma once
#include "core/simd.hpp"

namespace dem2d {

struct RollingParams {
  double damping = 0.0;  // D_r of the viscous law [N m s per m] (thesis eq. 2.17)
  double psi = 0.5;      // shift coefficient of the shifted-normal law (thesis eq. 4.6)
};

// What a rolling law sees beyond the kinematics. spin_pred is the relative spin
// omega_i - omega_j that the two grains would have at the end of this step under every
// other torque; inv_i_sum = 1/I_i + 1/I_j (1/I_i on a wall). A torque M changes the relative
// spin by M dt inv_i_sum in one step, so |M| <= |spin_pred| / (dt inv_i_sum) stops the spin
// but never reverses it: a resting disk neither chatters nor creeps (issue 2).
// T is double for one contact, vdouble for simd_width contacts (core/simd.hpp).
template <class T>
struct RollingInputT {
  T fn;
  T spin_pred;
  T inv_i_sum;
};
using RollingInput = RollingInputT<double>;

template <class T>
inline T stop_limit(const RollingInputT<T>& in, double dt) {
  const T zero = splat<T>(0.0);
  const T mag = select(in.spin_pred < zero, -in.spin_pred, in.spin_pred);
  return select(in.inv_i_sum > zero, mag / (dt * in.inv_i_sum), zero);
}

}  // namespace dem2d
