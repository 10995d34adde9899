// dem2d calibrate [--study biaxial] [--metric phi_peak] [--target 29.86] [--key materials.sand.psi]
//                 [--bracket LO,HI] [--size full] [--seeds 4] [--jobs 2] [--tolerance 0.5]
//                 [--out reports/calibration] [--reading-name calibrated] [--reading-file FILE]
// Finds the value of one scene key at which a study's ensemble mean of one metric is the
// target (validation/calibration/calibration.hpp), writes the report and the named reading.
#include "cli/commands.hpp"
#include "core/types.hpp"
#include "validation/calibration/calibration.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace dem2d::cli {

void add_calibrate(CLI::App& app) {
  auto o = std::make_shared<calibration::Options>();
  auto bracket = std::make_shared<std::vector<double>>(std::vector<double>{o->lo, o->hi});
  o->out = std::string(DEM2D_SOURCE_DIR) + "/reports/calibration";
  auto* sub = app.add_subcommand(
      "calibrate", "find the value of one scene key (default materials.sand.psi) at which a study's ensemble mean of "
                   "one metric (default the biaxial phi_peak) is a target (default the thesis's 29.86 deg); write "
                   "reports/calibration/ and the named reading data/readings/calibrated.toml");
  sub->add_option("--study", o->study, "the study whose metric is the target")->capture_default_str();
  sub->add_option("--metric", o->metric, "the metric of its summary.json")->capture_default_str();
  sub->add_option("--target", o->target, "the value to reach (the thesis's)")->capture_default_str();
  sub->add_option("--key", o->key, "the scene key to calibrate (as --set takes it; docs/running.md)")
      ->capture_default_str();
  sub->add_option("--bracket", *bracket, "LO,HI: values of the key with the metric on either side of the target")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  sub->add_option("--size", o->size, "the study's size: smoke or full")->capture_default_str();
  sub->add_option("--seeds", o->seeds, "samples of each iterate's ensemble (>= 2; 3 or more for a reading)")
      ->capture_default_str();
  sub->add_option("--jobs", o->jobs, "runs at once (each on one thread, each its own process)")->capture_default_str();
  sub->add_option("--tolerance", o->tolerance, "stop when |mean - target| <= this and the 95 % interval holds the "
                                               "target (the metric's unit)")
      ->capture_default_str();
  sub->add_option("--resolution", o->resolution, "iterates run at the key rounded to this step (0: as the solver "
                                                 "asks)")
      ->capture_default_str();
  sub->add_option("--bracket-why", o->bracket_why, "one sentence: where the bracket comes from (for the report)");
  sub->add_option("--max-iterations", o->max_iterations, "evaluations after the bracket's two")->capture_default_str();
  sub->add_option("--out", o->out, "the report folder")->capture_default_str();
  sub->add_option("--reading-name", o->reading_name, "the name of the reading written")->capture_default_str();
  sub->add_option("--reading-file", o->reading_file,
                  "where the reading goes (default data/readings/NAME.toml of the source tree)");
  auto quiet = std::make_shared<bool>(false);
  sub->add_flag("--quiet", *quiet, "no progress lines");
  sub->callback([o, bracket, quiet]() {
    calibration::Options c = *o;
    c.lo = (*bracket)[0];
    c.hi = (*bracket)[1];
    c.progress = !*quiet;
    c.out = std::filesystem::absolute(c.out).string();
    if (c.reading_file.empty())
      c.reading_file = std::string(DEM2D_SOURCE_DIR) + "/data/readings/" + c.reading_name + ".toml";
    c.exe = std::filesystem::read_symlink("/proc/self/exe").string();
    const calibration::Result r = calibration::calibrate(c);
    if (r.stopped_at >= 0) {
      const auto& it = r.iterates[std::size_t(r.stopped_at)];
      fmt::print("calibrate: {} = {} gives {} = {:.3f} +- {:.3f} ({} seeds); root {:.4f} +- {:.4f}; reading '{}' in {}\n",
                 c.key, calibration::setting_value(it.x), c.metric, it.mean, it.sd, it.n, r.root, r.root_se,
                 c.reading_name, c.reading_file);
    } else {
      fmt::print("calibrate: no iterate met the criterion ({}); report in {}/report.md\n", r.reason, c.out);
      std::exit(1);
    }
  });
}

}  // namespace dem2d::cli
