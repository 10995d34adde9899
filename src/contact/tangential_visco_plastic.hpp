// Visco-plastic friction: Fs = -min(nu_s |Vs|, mu Fn) sign(Vs) (thesis Table 3.1, second row;
// the table sets mu = mu_k).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct TangentialViscoPlastic {
  using History = NoHistory;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "visco_plastic";
  template <class T>
  static TangentialForceT<T> force(const TangentialParams& p, const KinematicsT<T>& k,
                                   History&, T fn) {
    const T viscous = p.nu_s * abs_of(k.vs);
    const T cap = p.mu_k * fn;
    return {-min_of(viscous, cap) * sign_of(k.vs), mask_of<T>((viscous >= cap) & (k.vs != splat<T>(0.0)))};
  }
};

}  // namespace dem2d
