// A study's plan: the list of its independent runs, so that they can run anywhere (one after
// the other here, as a Slurm job array, under GNU parallel) and be assembled afterwards.
//
// A run is the whole study at one sample seed: generic for every study (no study splits its
// own tests), and the unit whose outputs (summary.json, report.md, items.tsv, figures) the
// study layer already writes. With --seeds 1 the plan is the one plain run into the report
// folder, at each recipe's own seed: the outputs of a plain `dem2d reproduce STUDY`. With
// --seeds K > 1 run k is the study at sample seed k into <out>/seed_<k>; ensemble.hpp
// assembles them into <out>.
//
// A run is complete when its outputs exist and its stamp (run.json, written last) carries
// the key of the program that would run it now: the source commit and a hash of the
// executable, so that a rebuilt program (a changed engine, a dirty tree) runs it again.
#pragma once
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::study {

struct RunSpec {
  std::string id;     // "biaxial" (one run) or "biaxial/seed_3"
  std::string study;  // the study's name
  std::string size;   // smoke | full
  unsigned long seed = 0;  // Options::seed: 0 = the recipes' own seeds
  std::string out;    // the run's folder
};

// The runs of `study` at `size` with `seeds` samples into the report folder `out`.
std::vector<RunSpec> plan_runs(const Study& study, const std::string& size, int seeds, const std::string& out);

// The run of that id in the plan; throws InputError listing the plan's ids when there is none.
const RunSpec& find_run(const std::vector<RunSpec>& plan, const std::string& id);

// The files every complete run holds (besides the figures its items name).
const std::vector<std::string>& run_outputs();

// One line of the manifest (JSON): {"kind": "run", "id", "study", "size", "seed", "out",
// "needs": [], "writes": [...]}; the last line of a plan is the assembly:
// {"kind": "assemble", "id": "<study>/assemble", "needs": [every run id], "writes": [...]}.
std::string plan_line(const RunSpec& r);
std::string assemble_line(const std::vector<RunSpec>& plan, const std::string& out);

// The key of this program: source commit and a hash of the running executable.
std::string run_key();
// True when r.out holds every output and a stamp of this id, size, seed and key.
bool run_complete(const RunSpec& r, const std::string& key);
// True when r.out holds a stamp of this id and size (any key) and every output: what the
// assembly takes.
bool run_present(const RunSpec& r);
// The asserted checks' verdict its stamp records (false without a stamp).
bool stamped_pass(const RunSpec& r);

// Runs one run: drops its old stamp, runs the study (run_study) with o's jobs, progress and
// reuse_sample at the run's seed into the run's folder, then writes the stamp. Returns the
// Report.
Report execute_run(const Study& study, const RunSpec& r, const Options& o, const std::string& key);

}  // namespace dem2d::study
