// dem2d reproduce STUDY | all | --list  [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
// Runs the thesis's studies end to end and writes each report (figures, data, summary.json,
// report.md) to reports/<study>/ of the source tree, or to --out; then rewrites the index of
// the thesis, reports/README.md (validation/study/thesis_index.hpp).
#include "cli/commands.hpp"
#include "core/types.hpp"
#include "validation/study/study.hpp"
#include "validation/study/thesis_index.hpp"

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
  bool list = false;
};

std::string study_names() {
  std::string s;
  for (const auto& st : study::registry()) s += (s.empty() ? "" : ", ") + st.name;
  return s;
}

}  // namespace

void add_reproduce(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* sub = app.add_subcommand(
      "reproduce", "run a thesis study (or all) end to end and write its report (figures, data, summary.json, "
                   "report.md) and the index reports/README.md");
  sub->add_option("study", a->study, fmt::format("the study ({}), or all", study_names()));
  sub->add_flag("--list", a->list, "list the studies and what of the thesis each reproduces");
  sub->add_option("--size", a->size, "smoke (reduced samples, minutes; asserts the physics' shape; what CI runs) or "
                                     "full (the thesis's samples)")
      ->capture_default_str();
  sub->add_option("--jobs", a->jobs, "independent runs at once (threads; each run single-threaded)")
      ->capture_default_str();
  sub->add_option("--out", a->out,
                  "report folder (default: reports/<study> of the source tree); with all: the reports folder");
  sub->add_flag("--reuse-sample", a->reuse_sample,
                "reuse a prepared sample (sample.h5 in the report folder) when its recipe matches");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->callback([a]() {
    if (a->list) {
      for (const auto& s : study::registry()) fmt::print("{:<14} {} (thesis {})\n", s.name, s.title, s.thesis);
      return;
    }
    if (a->study.empty()) throw InputError(fmt::format("reproduce: name a study ({}), all, or --list", study_names()));
    std::vector<const study::Study*> todo;
    if (a->study == "all") {
      for (const auto& s : study::registry()) todo.push_back(&s);
    } else if (const study::Study* s = study::find_study(a->study)) {
      todo.push_back(s);
    } else {
      throw InputError(fmt::format("reproduce: no study named '{}'; the studies are: {} (or all)", a->study,
                                   study_names()));
    }
    const std::string reports = a->study == "all" && !a->out.empty() ? a->out
                                                                     : std::string(DEM2D_SOURCE_DIR) + "/reports";
    bool ok = true;
    for (const study::Study* s : todo) {
      study::Options o;
      o.size = a->size;
      o.jobs = a->jobs;
      o.out = a->study != "all" && !a->out.empty() ? a->out : reports + "/" + s->name;
      o.reuse_sample = a->reuse_sample;
      o.progress = !a->quiet;
      const study::Report r = study::run_study(*s, o);
      ok = ok && r.passed();
    }
    // The index reads every study's items.tsv under the reports folder; a single study run
    // into another folder leaves the repository's index alone.
    if (a->study == "all" || a->out.empty()) {
      const int n = study::write_thesis_index(reports, std::string(DEM2D_SOURCE_DIR) + "/data/thesis_items.tsv");
      if (!a->quiet) fmt::print(stderr, "index of the thesis ({} rows): {}/README.md\n", n, reports);
    }
    // smoke: a failed asserted check is a failed run (CI)
    if (!ok && a->size == "smoke") std::exit(1);
  });
}

}  // namespace dem2d::cli
