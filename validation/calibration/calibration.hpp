// Calibration of one named scene key against one study metric (dem2d calibrate): the value x of
// KEY (default materials.sand.psi) at which the ensemble mean of METRIC (default the biaxial
// phi_peak) equals TARGET (default the thesis's 29.86 deg), at full size.
//
// f(x) = mean over the seeds of METRIC at KEY = x, minus TARGET, is found by GSL's Brent
// bracketing solver (gsl_root_fsolver_brent) from a bracket [lo, hi] with f of opposite signs.
// Each evaluation of f is an ensemble: the study's plan at K sample seeds, with --set KEY=x and
// the headline runs only, every run an independent process (`dem2d reproduce STUDY --run ID`),
// `jobs` at once, then assembled (`--assemble`). So a calibration killed halfway skips the
// runs it has finished when started again, and its runs are the ones Slurm or GNU parallel
// would run (the commands are in the report).
//
// Both ends of the bracket are evaluated first. It stops at the first iterate whose 95 %
// interval of the mean holds TARGET and whose mean is
// within `tolerance` of it (the interval alone is too wide with a few seeds), or after
// max_iterations. The root is interpolated linearly between the two iterates nearest TARGET on
// either side; its uncertainty is the standard error of the mean there over the local slope.
// The reading written (data/readings/<name>.toml) takes the stopping iterate's value: the one a
// measured ensemble backs.
#pragma once
#include <string>
#include <vector>

namespace dem2d::calibration {

struct Options {
  std::string study = "biaxial";
  std::string metric = "phi_peak";
  double target = 29.86;
  std::string key = "materials.sand.psi";
  double lo = 0.15, hi = 0.2;  // the bracket of KEY (see the report for why these)
  std::string size = "full";
  int seeds = 3;
  int jobs = 3;                // runs at once, one thread each (more than the cores: the tail packs)
  double tolerance = 0.3;      // |mean - target| to stop, in METRIC's unit
  int max_iterations = 8;      // evaluations after the bracket's two
  // Iterates are run at x rounded to this step (a value a reader can quote; finer than the
  // ensemble resolves): 0 keeps GSL's x as it is.
  double resolution = 0.005;
  std::string bracket_why;     // where the bracket comes from, for the report
  std::string out;             // reports/calibration
  std::string reading_name = "calibrated";
  std::string reading_file;    // data/readings/calibrated.toml
  std::string exe;             // the dem2d that runs the iterates (this one)
  bool progress = true;
};

struct Iterate {
  int index = 0;
  double x = 0;
  double mean = 0, sd = 0, lo95 = 0, hi95 = 0;
  int n = 0;
  std::vector<double> values;  // one per seed
  double wall_s = 0;
  std::string folder;
  std::string unit;
};

struct Result {
  std::vector<Iterate> iterates;  // in the order evaluated
  int stopped_at = -1;            // index into iterates of the stopping iterate (-1: none met)
  double root = 0, root_se = 0, root_lo95 = 0, root_hi95 = 0, slope = 0;
  double wall_s = 0;
  std::string reason;             // why it stopped
};

// Runs the calibration, writes out/report.md, out/summary.json, the figure, and the reading
// (when an iterate met the criterion). Throws InputError on a bad bracket or a failed run.
Result calibrate(const Options& o);

// The value written for KEY in a setting: the shortest decimal that reads back as x.
std::string setting_value(double x);

}  // namespace dem2d::calibration
