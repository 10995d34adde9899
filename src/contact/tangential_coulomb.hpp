// Coulomb friction: Fs = -mu_k Fn sign(Vs) (thesis Table 3.1, first row). Undefined at Vs = 0;
// here sign(0) = 0, so a contact at rest carries no friction (the thesis's criticism).
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct TangentialCoulomb {
  using History = NoHistory;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "coulomb";
  template <class T>
  static TangentialForceT<T> force(const TangentialParams& p, const KinematicsT<T>& k,
                                   History&, T fn) {
    return {-p.mu_k * fn * sign_of(k.vs), k.vs != splat<T>(0.0)};
  }
};

}  // namespace dem2d
