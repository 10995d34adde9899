// The scene of thesis 3.5.1 (Fig. 3.9) and its per-step record: one grain (r = 2 mm, Table
// 3.2, rotation locked) at its equilibrium overlap on a horizontal wall, driven horizontally
// at V = 1e-5 m/s, stick-slip law (thesis eq. 3.5-3.8). The verification case
// tangential_stick_slip_driven and the laws study both run it through this function.
#pragma once
#include "scene/scene_patch.hpp"
#include <vector>

namespace dem2d::verify {

struct DrivenGrainRun {
  // the set-up
  double r = 2e-3, V = 1e-5, g = 9.81, rho = 2600.0;
  double ks = 0, nu_s = 0, mu_s = 0, mu_k = 0;
  double Fn = 0;          // m g: the normal force at rest on a horizontal wall
  double x_first = 0;     // displacement of the first slip, (mu_s Fn - nu_s V) / Ks
  double period_ref = 0;  // the textbook tooth, 2 (mu_s - mu_k) Fn / Ks (thesis 3.4)
  double period_law = 0;  // with the dashpot offset, (2 (mu_s - mu_k) Fn - nu_s V) / Ks
  double dt = 0, wall_s = 0;
  // every step (observer time): grain x, friction magnitude -Ft (it opposes the drive), Fn,
  // the spring Ds of the contact, and whether the contact slipped in that step
  std::vector<double> x, ft, fn, ds;
  std::vector<char> slip;
};

// Runs the first rise and `teeth` teeth of the law's period (the case: 20.5).
DrivenGrainRun driven_grain_run(double dt_factor, double teeth = 20.5, const ScenePatchPtr& patch = nullptr);

}  // namespace dem2d::verify
