// Rolling resistance by a shifted normal force (thesis eq. 4.5-4.6):
//   M_r = -lambda Fn w'/|w'|, w' = omega_i - omega_j, lambda = psi sqrt(r^2 - (r - delta/2)^2).
// Read as a rate-independent torque of magnitude lambda Fn whenever the contact rolls. The
// sign function is undefined at w' = 0 and, applied literally, makes a resting contact chatter
// at +-lambda Fn every step (docs/model.md shows it measured). So the law is regularised as an
// elastic-plastic rolling spring (Iwashita and Oda 1998, J. Eng. Mech. 124(3); Ai, Chen,
// Rotter and Ooi 2011, Powder Technol. 206, "type C" without its viscous part):
//   theta_r += w' dt,   M = -k_r theta_r,   |M| <= lambda Fn,
// and theta_r is set back to the cap when the contact rolls beyond it (plastic rolling).
// In sustained rolling the torque is exactly lambda Fn, whatever the rate and the time step.
// k_r = stiffness * ks * r_eff^2 (RollingParams::stiffness): with the default 1 the rolling
// oscillator is slower than the tangential one, so it never sets the time step
// (world/time_step.cpp), and the elastic rolling angle at the cap is a few milliradians.
//
// Lever radius r of eq. 4.6 (the thesis writes r_i, the grain's own radius):
//   LeverHarmonic (default): for two grains the harmonic mean 2 r_i r_j / (r_i + r_j), one
//     cap for the pair, so the two torques are a couple (angular momentum is kept) and equal
//     grains get exactly the thesis's r_i; on a wall the grain's radius.
//   LeverOwn: each grain its own r, as eq. 4.6 is written: the torque on i is capped at
//     lambda(r_i) Fn, on j at lambda(r_j) Fn; the spring slides at the larger cap.
// Written without branches (selects) so that T may be a vector of contacts (core/simd.hpp).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

// lambda of eq. 4.6 for lever radius r and overlap delta (0 where r delta - delta^2/4 <= 0).
template <class T>
inline T shifted_normal_lever(double psi, T r, T delta) {
  const T a = r - 0.5 * delta;
  const T s = r * r - a * a;  // = r delta - delta^2/4
  const T zero = splat<T>(0.0);
  // the square root of a negative s is never used; max keeps it out of the lanes
  return select(s > zero, psi * sqrt_of(max_of(s, zero)), zero);
}

// v limited to [-cap, cap] (cap >= 0).
template <class T>
inline T clamp_to(T v, T cap) {
  return select(abs_of(v) > cap, sign_of(v) * cap, v);
}

struct LeverHarmonic { static constexpr bool same = true; static constexpr const char* name = "harmonic"; };
struct LeverOwn { static constexpr bool same = false; static constexpr const char* name = "own"; };

template <class Lever>
struct RollingShiftedNormal {
  static constexpr bool active = true;
  static constexpr bool has_history = true;
  static constexpr bool same_lever = Lever::same;
  template <class T> using HistoryT = RollingHistoryT<T>;
  static constexpr const char* name = "shifted_normal";

  // The rolling spring's stiffness k_r [N m/rad per m] for a contact of effective radius r_eff.
  template <class T, class P>
  static T stiffness(const P& p, T r_eff) {
    return (p.rolling.stiffness * p.tangential.ks) * (r_eff * r_eff);
  }

  // P: ContactParams (the law reads p.rolling and the tangential stiffness p.tangential.ks).
  // A contact without a positive normal force carries no torque and forgets its angle.
  template <class T, class P>
  static RollingTorqueT<T> torque(const P& p, const KinematicsT<T>& k, T fn, RollingHistoryT<T>& h) {
    const T zero = splat<T>(0.0);
    const T kr = stiffness(p, k.r_eff);
    h.theta += k.spin * k.dt;
    const T spring = kr * h.theta;  // the spring's torque on j; on i it is -spring
    const mask_of<T> loaded = fn > zero;
    // the caps of the two grains: one cap for the pair with the harmonic lever, each grain's own
    // otherwise (0 for the wall of a wall contact); the spring slides at the larger
    const T cap_i = shifted_normal_lever(p.rolling.psi, Lever::same ? k.r_lever : k.ri, k.delta) * fn;
    T cap_j = cap_i;
    if constexpr (!Lever::same) cap_j = shifted_normal_lever(p.rolling.psi, k.rj, k.delta) * fn;
    const T cap = Lever::same ? cap_i : max_of(cap_i, cap_j);
    const mask_of<T> rolls = abs_of(spring) > cap;
    const T m = select(rolls, sign_of(spring) * cap, spring);
    h.theta = select(loaded, select(rolls, m / kr, h.theta), zero);
    RollingTorqueT<T> out;
    if constexpr (Lever::same) {
      out.mj = select(loaded, m, zero);  // |m| <= cap: a couple
      out.mi = -out.mj;
    } else {
      out.mi = select(loaded, -clamp_to(m, cap_i), zero);
      out.mj = select(loaded, clamp_to(m, cap_j), zero);
    }
    return out;
  }
};

}  // namespace dem2d
