// The scene of thesis 3.5.3 (Figs. 3.13-3.15) and its per-step record: one grain (r = 2 mm,
// Table 3.2, rotation locked) on a plate turned at omega = 0.5 rad/s about a pivot under the
// grain until tan(beta) = mu_s, then held; stick-slip law (thesis eq. 3.5-3.8). The
// verification case tangential_incline_onset and the laws study both run it through
// incline_run.
#pragma once
#include "scene/scene_patch.hpp"
#include <vector>

namespace dem2d::verify {

struct InclineRow {
  double t, beta, ft, fn, vt;  // ft > 0 holds the grain up the slope; vt along the plate (+ up)
  bool slip;
};

struct InclineRun {
  double r = 2e-3, g = 9.81, rho = 2600.0, omega = 0.5;
  double m = 0, P = 0, mu_s = 0, mu_k = 0;
  double dt = 0, wall_s = 0;
  std::vector<InclineRow> rows;  // every step, observer time
};

// hold_s: how long the plate is held at tan(beta) = mu_s (the case: 0.06 s).
InclineRun incline_run(double dt_factor, double hold_s = 0.06, const ScenePatchPtr& patch = nullptr);

}  // namespace dem2d::verify
