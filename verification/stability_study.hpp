// Stability study: stiff and extreme cases, each a real run, written to
// reports/verification/stability.md by `dem2d verify --stability`. Unlike the cases of
// case.hpp (one analytic quantity per row with a tolerance), a row here may also be an
// outcome: a run that must be caught by the instability detection (InstabilityError, with
// its message quoted), a pair of runs that must give the same bits, or a cost.
#pragma once
#include "core/types.hpp"
#include <limits>
#include <string>
#include <vector>

namespace dem2d::verify {

struct StabilityRow {
  std::string case_name;  // the scene, e.g. "head-on collision", "disk at rest on a plane"
  std::string setting;    // what this run changes, e.g. "kn = 1.2e9 (100x), dt = 5.2e-08 s"
  std::string measured;   // what was measured
  double value = std::numeric_limits<double>::quiet_NaN();      // ours (NaN: see value_text)
  double reference = std::numeric_limits<double>::quiet_NaN();  // formula / expectation
  double error = std::numeric_limits<double>::quiet_NaN();      // relative unless stated
  std::string value_text, reference_text;  // when not a number, or to add the unit
  double wall_s = 0.0;    // run time of the simulation(s) behind the row
  double cpu_s = 0.0;     // CPU time of the same (the machine may be shared: costs compare CPU time)
  long long steps = 0;    // steps taken
  double dt = 0.0;        // [s]
  std::string outcome;    // "stable", "caught", "bounded", "same bits", "bits differ", ...
  bool as_expected = false;  // the outcome (and error, where one is stated) is what was expected
  // when the run stopped with InstabilityError: its message, step and grain
  std::string message;
  long long error_step = -1;
  index_t error_grain = -1;
};

struct StabilitySection {
  std::string title;   // e.g. "1. Stiffness 10x, 100x, 1000x"
  std::string setup;   // the set-up in a few sentences (a reader needs no code)
  std::string finding; // what the rows show
  std::vector<StabilityRow> rows;
};

// The six sections; each runs its scenes for real.
// factors: stiffness multiples of the thesis kn = 1.2e7 (1 is the baseline).
StabilitySection stability_stiffness(const std::vector<double>& factors = {1, 10, 100, 1000});
StabilitySection stability_step_above_critical();
// ratios: large/small radius (1 is the baseline); n_small small disks, 4 large ones.
StabilitySection stability_size_ratio(const std::vector<double>& ratios = {1, 10, 50}, int n_small = 2000,
                                      long long steps = 3000);
StabilitySection stability_fast_impact();
StabilitySection stability_heavy_damping();
StabilitySection stability_friction_limits(long long steps = 20000);

// Every section with the default settings, in report order.
std::vector<StabilitySection> stability_study();
// The rows of every section, flattened.
std::vector<StabilityRow> stability_rows();

// Runs the study and writes dir/stability.md (creating dir).
void write_stability_report(const std::string& dir);

}  // namespace dem2d::verify
