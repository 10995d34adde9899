// `dem2d audit`: reruns the verification suite (every case at its default step) and the
// chosen studies with the current build, optionally with scene settings installed for every
// scene they build (scene/scene_patch.hpp), compares each quantity with its baseline
// (comparison.hpp) and writes the report (audit_report.hpp); with update, writes the
// baselines instead (baseline_file.hpp).
#pragma once
#include "scene/scene_patch.hpp"
#include "validation/audit/baseline_file.hpp"
#include "validation/audit/comparison.hpp"
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::audit {

struct AuditOptions {
  std::string size = "smoke";          // the studies' size
  int jobs = 1;                        // runs at once, one thread each
  std::vector<std::string> sets;       // key=value, every scene
  // The reading the baselines are of (validation/study/reading.hpp): its settings come before
  // `sets`, and unlike them may go with --update and --from (the baselines are the reading's).
  std::string reading = "thesis";
  std::vector<std::string> reading_settings;
  std::vector<std::string> studies;    // empty: every registered study
  bool verification = true;            // run the verification suite
  std::string against;                 // the baselines' folder
  std::string report;                  // where report.md and the figures go ("" : none)
  std::string runs;                    // where the studies run ("" : a temporary folder, removed)
  std::string from;                    // audit the studies' outputs already in this folder
  bool update = false;                 // write the baselines
  std::string why;                     // the reason, with update
  bool progress = true;
  std::string command_line;            // for the report
};

// One scope's run: the verification suite or one study.
struct ScopeRun {
  std::string scope;
  const study::Study* study = nullptr;   // nullptr: the verification suite
  std::vector<Quantity> now;
  std::vector<SceneSettingUse> use;      // per setting, over this scope's scenes
  std::string run_dir;                   // the study's outputs (figures' data)
  std::string commit;                    // of the run (or of the summary read with from)
  double wall_s = 0;
  std::string error;                     // the run stopped: its message
  std::vector<std::string> failed_checks;  // the study's asserted checks that failed
  bool has_baseline = false;
  std::string baseline_arch, baseline_commit, baseline_date, baseline_why;
};

struct AuditResult {
  std::vector<ScopeRun> scopes;
  std::vector<Row> rows;  // sorted
  bool failed() const;
  int count(Verdict v) const;
};

// Checks the options (InputError: a usage error, exit 2), then runs, compares and, with
// update, writes the baselines. Returns the comparison (against the old baselines when
// updating).
AuditResult run_audit(const AuditOptions& o);

// A study's outputs read back (--from): o.from/<study>/ or o.from itself when it is that
// study's folder; from an ensemble's folder, the first sample's values with the ensemble's
// bands (band_rules.hpp). InputError when the folder holds no summary of that study and size.
ScopeRun read_study_outputs(const AuditOptions& o, const study::Study& st);

// The notes on settings that changed nothing in a scope ("" : none).
std::string setting_notes(const ScopeRun& s);

}  // namespace dem2d::audit
