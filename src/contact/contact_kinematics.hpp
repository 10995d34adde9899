// What a contact law sees of one contact: nothing of the world, only this, so a law can be
// tested alone (tests/unit/test_contact_laws.cpp).
// Conventions: n points from grain i to grain j (or to the wall contact point), s is n turned
// by +90 degrees (thesis 3.3). Overlap delta = r_i + r_j - |x_j - x_i| > 0 in contact
// (thesis eq. 2.3 writes D_n = -delta).
// T is double for one contact, vdouble for simd_width contacts at once (core/simd.hpp).
#pragma once
#include "core/simd.hpp"

namespace dem2d {

template <class T>
struct KinematicsT {
  T delta;      // overlap [m], > 0 in contact
  T vn;         // approach speed (v_i - v_j).n [m/s], > 0 when closing (thesis eq. 2.6)
  T vs;         // sliding speed of i over j at the contact point, along s [m/s] (eq. 2.13)
  T spin;       // relative spin omega_i - omega_j [rad/s] (eq. 4.5)
  T ri, rj;     // the radii; rj = 0 on a wall [m]
  T r_eff;      // r_i r_j / (r_i + r_j); r_i on a wall [m] (thesis eq. 2.16)
  T r_lever;    // radius of eq. 4.6: 2 r_eff for two grains, r_i on a wall [m]
  double dt;    // time step [s]
};

using ContactKinematics = KinematicsT<double>;

}  // namespace dem2d
