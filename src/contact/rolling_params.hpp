// Parameters, history and result of the rolling-resistance laws.
#pragma once
#include "core/simd.hpp"

namespace dem2d {

struct RollingParams {
  double damping = 0.0;    // D_r of the viscous law [N m s per m] (thesis eq. 2.17)
  double psi = 0.5;        // shift coefficient of the shifted-normal law (thesis eq. 4.6)
  // The rolling spring of the shifted-normal law: k_r = stiffness * ks * r_eff^2 [N m/rad per
  // m] (Iwashita and Oda 1998 take k_r = ks r^2). Dimensionless; 1 by default.
  double stiffness = 1.0;
};

// History of the rolling spring: the elastic relative rolling angle theta_r [rad] of the
// contact (Ai, Chen, Rotter and Ooi 2011, Powder Technol. 206, model "type C").
template <class T>
struct RollingHistoryT {
  T theta{};
};
using RollingHistory = RollingHistoryT<double>;

// What a rolling law returns: the torque on grain i and the torque on grain j (or on the
// wall, which ignores it). With one lever radius for both grains mj = -mi: the pair's torques
// are a pure couple and angular momentum is kept.
template <class T>
struct RollingTorqueT {
  T mi{}, mj{};
};
using RollingTorque = RollingTorqueT<double>;

}  // namespace dem2d
