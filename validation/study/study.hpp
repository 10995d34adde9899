// The study layer: what every thesis study is made of, so that a study holds only its own
// physics (its plan, its reductions, its figures and its words). A study is a function from
// Options to a Report; the layer runs its independent runs on a pool (job_pool.hpp), prepares
// or reuses its samples by recipe (sample_cache.hpp), and writes summary.json, report.md and
// its rows of the thesis index (report_writer.hpp, thesis_index.hpp) from the Report.
//
//   dem2d reproduce --list | STUDY | all   [--size smoke|full] [--jobs N] [--seeds K]
//   dem2d reproduce STUDY --plan | --run ID | --assemble   (run_plan.hpp, ensemble.hpp)
#pragma once
#include "scene/scene_patch.hpp"
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace dem2d::study {

inline constexpr double no_value = std::numeric_limits<double>::quiet_NaN();

struct Options {
  std::string size = "smoke";  // smoke: reduced, minutes, what CI runs; full: the thesis's size
  int jobs = 1;                // independent runs at once (one thread each)
  std::string out;             // the study's report folder
  bool reuse_sample = false;   // reuse a prepared sample in `out` when its recipe matches
  bool progress = true;        // status lines on stderr
  // Sample seed of every sample the study prepares (sample_cache.hpp): 0 keeps each recipe's
  // own seed (a plain run); k > 0 is the k-th sample of an ensemble (run_plan.hpp).
  unsigned long seed = 0;
  // The reading the study runs at (data/readings/NAME.toml, validation/study/reading.hpp):
  // "thesis" (the thesis's parameters as written, no settings) by default. settings: the
  // reading's key=value pairs and any --set after them; patch: the same parsed once, applied to
  // every scene the study builds (scene/scene_patch.hpp; run_study makes it from settings when
  // the caller has not). A study's own variations keep their values.
  std::string reading = "thesis";
  std::vector<std::string> settings;
  ScenePatchPtr patch;
  // Run only what the study's headline numbers need (a calibration's iterate): the readings
  // and rate and time-step checks are left out, and the report says so.
  bool headline_only = false;
  // "thesis", or "calibrated (materials.sand.psi=0.17)": for the words of a report.
  std::string reading_label() const;
};

// One number of the study (summary.json "metrics", the tables of report.md). thesis: NaN
// when the thesis gives none. `dem2d audit` compares every metric with its baseline; a
// study that reruns a test at half the rate or half the time step reports the differences as
// metrics named rate_check_<quantity>_diff (in the quantity's unit) or
// rate_check_<quantity>_rel_diff (in %), likewise eps_check_..., and the audit takes its band
// for every metric whose name starts with <quantity> from them (validation/audit/band_rules.hpp).
struct Metric {
  std::string name;
  double value = no_value;
  double thesis = no_value;
  std::string unit;
  std::string note;
};

// A pass/fail statement on the physics. asserted = false: reported, never fails the run.
struct Check {
  std::string name;
  bool pass = false;
  std::string detail;
  bool asserted = true;
};

// One row of the thesis index (reports/README.md): a figure or table of the thesis
// (data/thesis_items.tsv names them), the file of ours beside it, and its key number.
struct Item {
  std::string id;           // as in data/thesis_items.tsv, e.g. "Fig 3.12"
  std::string file;         // ours, relative to the study's folder, e.g. "fig_3_12_ft.png"
  std::string metric;       // name of the key Metric ("" when the figure is a shape only)
  // reproduced: within tolerance of the thesis (or its shape checks pass); differs: with
  // `note` saying by how much
  std::string status;
  std::string note;
};

// The four parts of report.md the study writes itself (Markdown); the layer adds the
// header (commit, size, grains, run time), the metric table against the thesis (value,
// thesis, error), the checks and the index of figures.
struct Text {
  std::string title;       // "# ..." line of report.md
  std::string setup;       // set-up: samples, parameters, the choices where the thesis is ambiguous
  std::string results;     // what the figures show, beside the thesis
  std::string discussion;  // why it differs, what was measured to find out
  std::string regenerate;  // how to remake what is not committed (large HDF5 files)
};

struct Report {
  std::string study, size, commit;
  std::string reading = "thesis";     // Options::reading
  std::vector<std::string> settings;  // Options::settings, as applied
  bool headline_only = false;
  std::size_t grains = 0;   // the largest sample of the study
  double wall_s = 0;        // the whole study, preparation included
  int threads = 1;          // --jobs
  std::vector<Metric> metrics;
  std::vector<Check> checks;
  std::vector<Item> items;
  Text text;
  // Set by the layer: true when every asserted check passes.
  bool passed() const;
};

// A figure whose curves `dem2d audit` draws over the baseline's: the stem of a .dat/.gp pair the
// study writes with plot_lines (plot/pictures.hpp), and the titles of the series to overlay
// (empty: every series).
struct Overlay {
  std::string figure;               // e.g. "fig_3_19_q_axial"
  std::vector<std::string> series;  // e.g. {"sigma_3 = 100 kPa"}
};

struct Study {
  std::string name;   // dem2d reproduce NAME; reports/NAME
  std::string title;  // one line for --list
  std::string thesis; // the sections and figures it reproduces, e.g. "3.4-3.5, Figs 3.9-3.15"
  std::function<Report(const Options&)> run;  // the study's runs and reductions
  // Writes the figures and data files into o.out (the Report's items name them). Optional: a
  // study whose figures need more than the Report (trajectories, snapshots) draws them in run.
  std::function<void(const Options&, const Report&)> draw;
  // Optional: the curves `dem2d audit` overlays, baseline against now.
  std::vector<Overlay> overlay = {};
};

// A study whose figures need the series its run keeps in memory (trajectories, loops):
// run(options, data) fills Data and returns the Report, draw(data, folder) draws from it,
// both inside the study's run, so nothing is kept between two runs.
template <class Data, class Run, class Draw>
Study study_with_series(std::string name, std::string title, std::string thesis, Run run, Draw draw) {
  return {std::move(name), std::move(title), std::move(thesis),
          [run, draw](const Options& o) {
            Data data;
            Report r = run(o, data);
            draw(data, o.out);
            return r;
          },
          nullptr};
}

// Every registered study, in report order (registry.cpp).
const std::vector<Study>& registry();
const Study* find_study(const std::string& name);

// Runs one study: validates the options, creates o.out, runs it, stamps commit, wall time and
// threads, draws its figures, writes summary.json, report.md and items.tsv. Returns the Report.
Report run_study(const Study& s, const Options& o);

}  // namespace dem2d::study
