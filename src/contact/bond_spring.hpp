// The bond law of the flexible chain (thesis 5.5.2, Fig. 5.10; Kabanemi and Hetu 2012):
//   normal   F_cn = -K_Cn delta_n - nu_Cn V_n       (both signs: the bond holds in tension)
//   shear    F_cs =  K_Cs delta_s + nu_Cs V_s       (delta_s accumulated, thesis eq. 3.7)
//   bending  M_b  =  K_Cr theta                     (theta: relative rotation since bonding)
// Written in the engine's conventions (contact/contact_kinematics.hpp): n from i to j, s = n
// turned +90 deg, the force on i is -Fn n + Ft s and on j the opposite; the torque of Ft is
// r Ft on each grain (eq. 2.14). delta_n here is the bond's shortening d0 - d (> 0 pressed),
// so Fn = K_Cn (d0 - d) + nu_Cn V_n pushes the grains apart when pressed and pulls them back
// when stretched; the shear spring and dashpot oppose the sliding of i over j, as the
// tangential law's (Ft = -K_Cs delta_s - nu_Cs V_s with delta_s += V_s dt); the bending
// spring turns i back by -K_Cr theta and j by +K_Cr theta, theta = (theta_i - theta_j) - theta0.
// A pure function of the parameters, the bond's kinematics and its history slot.
#pragma once
#include "contact/bond_params.hpp"

namespace dem2d {

struct BondKinematics {
  double shortening;  // d0 - d [m]: > 0 pressed, < 0 stretched
  double vn;          // approach speed (v_i - v_j).n [m/s]
  double vs;          // sliding speed of i over j at the bond point along s (eq. 2.13) [m/s]
  double theta;       // relative rotation (theta_i - theta_j) - theta0 [rad]
  double dt;          // time step [s]
};

struct BondLoad {
  double fn;  // normal force: > 0 pushes the grains apart
  double ft;  // shear force on i along s (on j the opposite)
  double mi;  // bending moment on i (on j: -mi)
};

// ds is the shear spring's history, advanced by vs dt (as the tangential spring, eq. 3.7).
inline BondLoad bond_load(const BondParams& p, const BondKinematics& k, double& ds) {
  ds += k.vs * k.dt;
  BondLoad l;
  l.fn = p.kn * k.shortening + p.nu_n * k.vn;
  l.ft = -p.ks * ds - p.nu_s * k.vs;
  l.mi = -p.kr * k.theta;
  return l;
}

// The bond's stored energy: the three springs (their dashpots store none).
inline double bond_energy(const BondParams& p, double shortening, double ds, double theta) {
  return 0.5 * (p.kn * shortening * shortening + p.ks * ds * ds + p.kr * theta * theta);
}

}  // namespace dem2d
