// dem2d reproduce STUDY | all | --list  [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
//                                      [--seeds K] [--rerun] [--reading NAME] [--set KEY=VALUE ...]
//                                      [--headline-only]
// dem2d reproduce STUDY --plan [--ids] | --run ID | --assemble   (same --size, --seeds, --out)
// Runs the thesis's studies end to end and writes each report (figures, data, summary.json,
// report.md) to reports/<study>/ of the source tree, or to --out; then rewrites the index of
// the thesis, reports/README.md (validation/study/thesis_index.hpp). A study is a plan of
// independent runs (validation/study/run_plan.hpp: one per sample seed), run here one after
// the other, skipping those already complete, or one by one elsewhere (--run: a Slurm array
// task, GNU parallel), then assembled (validation/study/ensemble.hpp).
#include "cli/commands.hpp"
#include "core/types.hpp"
#include "scene/scene_patch.hpp"
#include "validation/study/ensemble.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/reading.hpp"
#include "validation/study/run_plan.hpp"
#include "validation/study/study.hpp"
#include "validation/conclusions/thesis_conclusions.hpp"
#include "validation/study/thesis_index.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <memory>
#include <optional>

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
  int seeds = 1;
  bool plan = false, ids = false, assemble = false, rerun = false;
  std::string run;
  std::string reading = "thesis";
  std::vector<std::string> sets;
  bool headline_only = false;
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
  sub->add_option("--seeds", a->seeds,
                  "samples of the ensemble: K > 1 runs the study once per sample seed 1..K into <out>/seed_<k> "
                  "and reports each metric's mean, sd and 95 % interval")
      ->capture_default_str();
  auto* plan = sub->add_flag("--plan", a->plan,
                             "write the study's independent runs (id, needs, writes) as JSON lines and run nothing");
  sub->add_flag("--ids", a->ids, "with --plan: the run ids only, one a line (for GNU parallel, Slurm)")->needs(plan);
  auto* run = sub->add_option("--run", a->run, "run one run of the plan (its id from --plan) into its folder");
  auto* assemble = sub->add_flag("--assemble", a->assemble,
                                 "assemble the runs present into the report (summary.json, report.md, figures); "
                                 "names the missing ones and exits 1 if any");
  plan->excludes(run)->excludes(assemble);
  run->excludes(assemble);
  sub->add_flag("--rerun", a->rerun, "run again the runs whose outputs are complete (otherwise skipped)");
  sub->add_option("--reading", a->reading,
                  "the reading of the model (data/readings/NAME.toml: thesis, the parameters as written; calibrated; "
                  "literal; or a path to a .toml file); a reading other than thesis writes to reports/NAME/STUDY")
      ->capture_default_str();
  sub->add_option("--set", a->sets,
                  "a setting for every scene after the reading's, e.g. --set materials.sand.psi=0.2 (keys: "
                  "docs/running.md); a study's own variations keep their values");
  sub->add_flag("--headline-only", a->headline_only,
                "run only what the study's headline numbers need (a calibration iterate): no readings, no rate or "
                "time-step checks");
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
    const bool step = a->plan || a->assemble || !a->run.empty();
    if (step && a->study == "all")
      throw InputError("reproduce: --plan, --run and --assemble take one study, not all");
    if (a->size != "smoke" && a->size != "full")
      throw InputError(fmt::format("reproduce: --size {}; expected smoke or full", a->size));
    // the reading and --set: parsed and checked once, carried by the options to every scene of the runs
    const study::Reading reading = study::load_reading(a->reading);
    std::vector<std::string> settings = reading.settings;
    settings.insert(settings.end(), a->sets.begin(), a->sets.end());
    const ScenePatchPtr patch = settings.empty() ? nullptr : ScenePatch::from_texts(settings);
    bool ok = true, missing = false;
    // a run made at other settings, or with the headline runs only, is not this run
    std::string key = step && a->plan ? "" : study::run_key();
    if (!key.empty()) {
      for (const auto& s : settings) key += " set " + s;
      if (a->headline_only) key += " headline-only";
    }
    for (const study::Study* s : todo) {
      study::Options o;
      o.size = a->size;
      o.jobs = a->jobs;
      o.out = a->study != "all" && !a->out.empty() ? a->out
                                                   : study::reading_report_folder(reports, reading.name, s->name);
      o.reading = reading.name;
      o.settings = settings;
      o.patch = patch;
      o.headline_only = a->headline_only;
      o.reuse_sample = a->reuse_sample;
      o.progress = !a->quiet;
      const std::vector<study::RunSpec> plan = study::plan_runs(*s, a->size, a->seeds, o.out);
      if (a->plan) {
        for (const auto& r : plan) fmt::print("{}\n", a->ids ? r.id : study::plan_line(r));
        if (!a->ids) fmt::print("{}\n", study::assemble_line(plan, o.out));
        return;
      }
      if (!a->assemble) {
        std::vector<const study::RunSpec*> runs;
        if (!a->run.empty()) runs.push_back(&study::find_run(plan, a->run));
        else for (const auto& r : plan) runs.push_back(&r);
        for (const study::RunSpec* r : runs) {
          if (!a->rerun && study::run_complete(*r, key)) {
            study::say(o, fmt::format("{}: complete in {} (same recipe, commit and program); skipped (--rerun runs "
                                      "it again)", r->id, r->out));
            ok = ok && study::stamped_pass(*r);
            continue;
          }
          ok = study::execute_run(*s, *r, o, key).passed() && ok;
        }
        if (!a->run.empty()) break;
      }
      if (a->assemble || plan.size() > 1) {
        const study::Assembly as = study::assemble(*s, plan, o.out, reading.name);
        ok = ok && as.pass;
        if (!as.missing.empty()) {
          missing = true;
          std::string m;
          for (const auto& id : as.missing) m += (m.empty() ? "" : ", ") + id;
          fmt::print(stderr, "reproduce {}: assembled {} of {} runs; missing: {}\n", s->name, as.present.size(),
                     plan.size(), m);
        } else if (plan.size() > 1) {
          study::say(o, fmt::format("{}: {} runs assembled into {}", s->name, plan.size(), o.out));
        }
      }
    }
    if (!a->run.empty()) {
      if (!ok && a->size == "smoke") std::exit(1);
      return;
    }
    // The index reads every study's items.tsv under the reports folder; a single study run
    // into another folder leaves the repository's index alone.
    if ((a->study == "all" || a->out.empty()) && !a->headline_only) {
      const int n = study::write_thesis_index(reports, std::string(DEM2D_SOURCE_DIR) + "/data/thesis_items.tsv");
      if (!a->quiet) fmt::print(stderr, "index of the thesis ({} rows): {}/README.md\n", n, reports);
      const int nc = conclusions::write_conclusions(reports);
      if (!a->quiet) fmt::print(stderr, "the thesis's conclusions at each reading ({}): {}/conclusions.md\n", nc, reports);
    }
    // smoke: a failed asserted check is a failed run (CI); a missing run fails an assembly
    if ((!ok && a->size == "smoke") || missing) std::exit(1);
  });
}

}  // namespace dem2d::cli
