// Viscous rolling resistance (thesis eq. 2.16-2.17): T_r = -D_r w', with the rolling velocity
// w' = r_i r_j / (r_i + r_j) (omega_i - omega_j) (ContactKinematics::r_eff). The stop limit keeps a large D_r from reversing the spin in one step.
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"

namespace dem2d {

struct RollingViscous {
  static constexpr bool active = true;
  static constexpr const char* name = "viscous";
  template <class T>
  static T torque(const RollingParams& p, const KinematicsT<T>& k, const RollingInputT<T>& in) {
    const T zero = splat<T>(0.0);
    const T m = p.damping * k.r_eff * abs_of(in.spin_pred);
    const T mag = min_of(m, stop_limit(in, k.dt));
    return select(in.spin_pred > zero, -mag, select(in.spin_pred < zero, mag, zero));
  }
};

}  // namespace dem2d
