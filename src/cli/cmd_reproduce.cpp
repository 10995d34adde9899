// dem2d reproduce STUDY [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
// Runs one of the thesis's studies end to end and writes its report (figures, data,
// summary.json, report.md) to reports/<study>/ of the source tree, or to --out.
// Studies: biaxial (thesis 3.7). Later studies add their name here.
#include "cli/commands.hpp"
#include "core/types.hpp"
#include "validation/biaxial/biaxial_study.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <memory>

namespace dem2d::cli {

namespace {

struct ReproduceArgs {
  std::string study;
  std::string size = "smoke";
  int jobs = 1;
  std::string out;
  bool reuse_sample = false;
  bool quiet = false;
};

const char* studies = "biaxial";

}  // namespace

void add_reproduce(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand(
      "reproduce", "run a thesis study end to end and write its report (figures, data, summary.json, report.md)");
  sub->add_option("study", a->study, fmt::format("the study: {}", studies))->required();
  sub->add_option("--size", a->size, "smoke (a few hundred grains, minutes; asserts the qualitative shape) or full "
                                     "(the thesis's sample)")
      ->capture_default_str();
  sub->add_option("--jobs", a->jobs, "tests run at once (threads; each test single-threaded)")->capture_default_str();
  sub->add_option("--out", a->out, "report folder (default: reports/<study> of the source tree)");
  sub->add_flag("--reuse-sample", a->reuse_sample,
                "reuse the prepared sample (sample.h5 in the report folder) when its recipe matches");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->callback([a]() {
    if (a->study != "biaxial")
      throw InputError(fmt::format("reproduce: no study named '{}'; the studies are: {}", a->study, studies));
    biaxial::StudyOptions o;
    o.size = a->size;
    o.jobs = a->jobs;
    o.out = a->out.empty() ? std::string(DEM2D_SOURCE_DIR) + "/reports/" + a->study : a->out;
    o.reuse_sample = a->reuse_sample;
    o.progress = !a->quiet;
    const int rc = biaxial::run_study(o);
    // smoke mode: a failed qualitative assertion is a failed run (CI)
    if (rc != 0) std::exit(rc);
  });
}

}  // namespace dem2d::cli
