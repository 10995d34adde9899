// Rolling resistance by a shifted normal force, read literally (thesis eq. 4.5-4.6):
//   M_r = -lambda Fn sign(w'),  w' = omega_i - omega_j,  sign(0) = 0,  no history.
// The torque on grain i is -lambda Fn sign(w'), on j the opposite (one lever for the pair, or
// each grain's own with LeverOwn, as in rolling_shifted_normal.hpp).
//
// This is the as-written reading, kept so that it can be measured beside the regularised law
// (the elastic-plastic spring of rolling_shifted_normal.hpp), not the default. What it does in
// a packing (docs/model.md, "The literal rolling law"): a contact at rest has w' of either sign
// from one step to the next, so the torque jumps between +lambda Fn and -lambda Fn; its mean
// over a few steps is near zero and it adds little strength, while the chatter keeps the
// unbalanced force of a consolidation well above 1e-3. A rate-independent torque that only
// opposes the current spin cannot hold a couple at rest, which is what rolling resistance in a
// static packing has to do.
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"
#include "contact/rolling_shifted_normal.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

template <class Lever>
struct RollingShiftedNormalLiteral {
  static constexpr bool active = true;
  static constexpr bool has_history = false;
  static constexpr bool same_lever = Lever::same;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "shifted_normal_literal";

  // P: ContactParams (the law reads p.rolling.psi). A contact without a positive normal force
  // carries no torque (the cap lambda Fn is then 0 or negative).
  template <class T, class P>
  static RollingTorqueT<T> torque(const P& p, const KinematicsT<T>& k, T fn, NoHistory&) {
    const T zero = splat<T>(0.0);
    const mask_of<T> loaded = fn > zero;
    const T s = sign_of(k.spin);  // 0 at w' = 0
    const T cap_i = shifted_normal_lever(p.rolling.psi, Lever::same ? k.r_lever : k.ri, k.delta) * fn;
    T cap_j = cap_i;
    if constexpr (!Lever::same) cap_j = shifted_normal_lever(p.rolling.psi, k.rj, k.delta) * fn;
    RollingTorqueT<T> out;
    out.mi = select(loaded, -s * cap_i, zero);
    out.mj = select(loaded, s * cap_j, zero);
    return out;
  }
};

}  // namespace dem2d
