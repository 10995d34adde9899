// Stick-slip friction (thesis 3.4, eq. 3.5-3.8, Fig. 3.6-3.7). Stick: Fs = -Ks Ds - nu_s Vs.
// When |Fs| reaches mu_s Fn the contact slips: Fs drops to Fs_min = (2 mu_k - mu_s) Fn with
// the same sign, the spring is reset to Ds = -Fs_min / Ks (eq. 3.8, sign of our convention),
// and the contact sticks again at once. The tooth between mu_s Fn and (2 mu_k - mu_s) Fn has
// mean mu_k Fn. With mu_k = mu_s this is exactly the visco-elastic law.
// Written without branches (selects) so that T may be a vector of contacts (core/simd.hpp).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct TangentialStickSlip {
  using History = SpringHistory;
  template <class T> using HistoryT = SpringHistoryT<T>;
  static constexpr const char* name = "stick_slip";
  template <class T>
  static TangentialForceT<T> force(const TangentialParams& p, const KinematicsT<T>& k,
                                   SpringHistoryT<T>& h, T fn) {
    const T zero = splat<T>(0.0);
    const T trial = spring_trial(p, k, h);  // eq. 3.5, 3.7
    const T cap = p.mu_s * fn;
    const mask_of<T> unloaded = fn <= zero;      // no contact force: no friction, spring reset
    const mask_of<T> stick = mask_of<T>((abs_of(trial) < cap) | unloaded);
    const T fs_min = sign_of(trial) * (2.0 * p.mu_k - p.mu_s) * fn;     // Fs_min
    const T ds_slip = p.ks > 0.0 ? -fs_min / p.ks : zero;                 // eq. 3.8
    h.ds = select(unloaded, zero, select(stick, h.ds, ds_slip));
    return {select(stick, select(unloaded, zero, trial), fs_min), not_of(stick)};
  }
};

}  // namespace dem2d
