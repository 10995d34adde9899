// Parameters shared by the tangential laws (thesis Tables 3.1-3.3).
#pragma once
#include "contact/contact_kinematics.hpp"

namespace dem2d {

struct TangentialParams {
  double ks = 0.0;    // tangential stiffness [N/m per m]
  double nu_s = 0.0;  // tangential damping [kg/s per m]
  double mu_s = 0.0;  // static friction coefficient (mu of the one-mu laws)
  double mu_k = 0.0;  // kinetic friction coefficient (<= mu_s)
};

// What a tangential law returns: the force along s on grain i, and whether it slipped.
template <class T>
struct TangentialForceT {
  T ft{};
  mask_of<T> slipping{};
};
using TangentialForce = TangentialForceT<double>;

// History of the laws that keep none: occupies no storage, so an absent law costs nothing.
struct NoHistory {};

// History of the spring laws: the elongation D_s of the tangential spring (eq. 2.9, 3.7).
template <class T>
struct SpringHistoryT {
  T ds{};
};
using SpringHistory = SpringHistoryT<double>;

// The spring laws' common trial: D_s += V_s dt (eq. 3.7), then Fs = -Ks D_s - nu_s V_s
// (eq. 2.9 with the dashpot, eq. 3.5).
template <class T>
inline T spring_trial(const TangentialParams& p, const KinematicsT<T>& k, SpringHistoryT<T>& h) {
  h.ds += k.vs * k.dt;
  return -p.ks * h.ds - p.nu_s * k.vs;
}

}  // namespace dem2d
