// Visco-elastic friction (Cundall-Strack): spring + dashpot capped at mu Fn (thesis eq.
// 2.9-2.12 and Table 3.1, third row). When capped, the spring is moved so that it holds
// exactly mu Fn (eq. 2.12): the contact slides without memory of the earlier stick.
// The one-mu law uses mu = mu_s (thesis ch. 4 writes the law with one mu).
// Written without branches (selects) so that T may be a vector of contacts (core/simd.hpp).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct TangentialViscoElastic {
  using History = SpringHistory;
  template <class T> using HistoryT = SpringHistoryT<T>;
  static constexpr const char* name = "visco_elastic";
  template <class T>
  static TangentialForceT<T> force(const TangentialParams& p, const KinematicsT<T>& k,
                                   SpringHistoryT<T>& h, T fn) {
    const T trial = spring_trial(p, k, h);
    const T cap = p.mu_s * fn;
    const auto stick = abs_of(trial) <= cap;
    const T capped = sign_of(trial) * cap;                        // eq. 2.11
    const T ds_slip = p.ks > 0.0 ? -capped / p.ks : splat<T>(0.0);  // eq. 2.12: spring holds mu Fn
    h.ds = select(stick, h.ds, ds_slip);
    return {select(stick, trial, capped), not_of(stick)};
  }
};

}  // namespace dem2d
