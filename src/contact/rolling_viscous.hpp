// Viscous rolling resistance (thesis eq. 2.16-2.17): T_r = -D_r w', with the rolling velocity
// w' = r_i r_j / (r_i + r_j) (omega_i - omega_j) (KinematicsT::r_eff), from the spins estimated
// at the integer step (eq. 2.20). A dashpot like the normal one: the time step must resolve
// it (world/time_step.cpp includes the rolling dashpot).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct RollingViscous {
  static constexpr bool active = true;
  static constexpr bool has_history = false;
  static constexpr bool same_lever = true;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "viscous";
  // P: ContactParams (the law reads p.rolling)
  template <class T, class P>
  static RollingTorqueT<T> torque(const P& p, const KinematicsT<T>& k, T fn, NoHistory&) {
    const T m = select(fn > splat<T>(0.0), -p.rolling.damping * k.r_eff * k.spin, splat<T>(0.0));
    return {m, -m};
  }
};

}  // namespace dem2d
