// Consolidation to a stress as a stage of a run (thesis 3.7 and 4.3: "until the static
// equilibrium is reached"): every servo-controlled wall carries its target stress within a
// relative tolerance and the sample is static (the unbalanced force ratio of the loaded
// grains below a tolerance). The isotropic compression of a sample, the consolidation of a
// biaxial test at sigma_3 and the oedometer's steps all end this way, so the test lives
// here once and every caller runs it through Simulation's loop (run/simulation.hpp).
#pragma once
#include "run/simulation.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dem2d::sample {

struct EquilibriumCriterion {
  double stress_tolerance = 0.01;     // |sigma_wall - target| <= this x target, every servo wall
  double unbalanced_tolerance = 1e-3; // measure::unbalanced_force_ratio_loaded below this
  // The test reads every contact (O(N)): every this many steps ("every few hundred").
  long long check_every = 200;
  double max_time = 5.0;              // [s] simulated since the stage began; then an error
  std::string max_time_key = "max_time";  // the caller's name of max_time, for the message
  std::string label = "consolidation";  // for messages: "prepare", "biaxial test 's3_50kPa'"
  std::string hint;                   // what to change when max_time passes (appended to the error)
  bool keep_state = false;            // keep a copy of the world at the moment it is reached
};

// What the stage saw at its last check (read it after the run, or in a progress callback).
struct EquilibriumState {
  std::vector<int> walls;             // the servo walls, in wall order
  std::vector<double> stress;         // their last measured stress [Pa] (compression > 0)
  double unbalanced = 0;              // last ratio; +inf while a wall is off its target
  bool reached = false;
  double t_start = 0;                 // [s] when the stage began
  std::optional<World> state;         // with keep_state: the world at t_k of the check that passed
};

// Compressive stress on wall w as its servo measures it: the grains' push against the wall's
// inward direction over its loaded length (walls/wall_motion.hpp).
double servo_wall_stress(const Wall& w, const std::vector<Wall>& all);

// The stage's hooks. `progress` (optional) is called after every step with the world and the
// state; it decides itself how often to print. Throws InputError from its end test when
// max_time passes, naming the stresses, the ratio and criterion.hint.
StageHooks equilibrium_stage(const EquilibriumCriterion& criterion, std::shared_ptr<EquilibriumState> state,
                             std::function<void(const World&, const EquilibriumState&)> progress = nullptr);

}  // namespace dem2d::sample
