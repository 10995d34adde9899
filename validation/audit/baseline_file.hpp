// Stored baselines of `dem2d audit` (data/baselines/): per scope (the verification suite, or a
// study at one size) one small JSON file with every quantity's value, its band and where the
// band comes from, the commit and date the values came from, the build's vector width, and
// why they were last written (with the earlier reasons kept in "history"):
//
//   {"format": 1, "scope": "biaxial", "size": "smoke", "commit": "...", "date": "...",
//    "arch": "...", "why": "...", "history": [{"date", "commit", "why"}, ...],
//    "quantities": [{"name", "value", "unit", "band", "band_kind", "band_origin",
//                    "reference", "tolerance", "sd", "samples"}, ...]}
//
// band_kind says how the band was found: "tolerance" (a verification row's stated tolerance),
// "checks" (the rate and time-step checks the study runs, validation/audit/band_rules.hpp),
// "check_size" (a check's own difference), "default" (a stated fraction of the value), or
// "ensemble_sd" (the larger of a stated multiple of the seed-to-seed standard deviation and
// the paired band, band_rules.hpp: "sd" and "samples" hold the ensemble's spread).
#pragma once
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::audit {

struct Quantity {
  std::string name;          // the metric's name, or "<case>/<quantity>" of a verification row
  double value = study::no_value;
  std::string unit;
  double band = study::no_value;  // |now - baseline| <= band: within the scatter
  std::string band_kind;
  std::string band_origin;   // in words, with the numbers it was made from
  // verification rows: the analytic reference and the stated tolerance (relative to
  // |reference| unless absolute)
  double reference = study::no_value;
  double tolerance = study::no_value;
  bool absolute = false;
  bool pass = true;          // the row's own check against its reference (verification rows)
  // ensemble bands (band_kind "ensemble_sd")
  double sd = study::no_value;
  int samples = 0;
};

struct HistoryEntry {
  std::string date, commit, why;
};

struct Baseline {
  int format = 1;
  std::string scope;   // "verification" or the study's name
  std::string size;    // "default" (the verification suite's default steps), "smoke" or "full"
  std::string commit;  // the source tree the values came from
  std::string date;    // UTC, ISO 8601
  std::string arch;    // the build's instruction set and vector width (build_arch())
  std::string why;     // the reason given with --update
  std::vector<HistoryEntry> history;  // earlier writes, newest first
  std::vector<Quantity> quantities;

  const Quantity* find(const std::string& name) const;
};

// The file of a scope: DIR/verification.json, DIR/<study>.<size>.json; the curves of a study
// live in DIR/<study>.<size>/ (curve_file.hpp).
std::string baseline_path(const std::string& dir, const std::string& scope, const std::string& size);
std::string curves_dir(const std::string& dir, const std::string& scope, const std::string& size);

std::string write_baseline_text(const Baseline& b);
void write_baseline(const Baseline& b, const std::string& path);
// Throws InputError naming the file and what is wrong (missing member, wrong type, format).
Baseline parse_baseline(const std::string& text, const std::string& source);
Baseline read_baseline(const std::string& path);

// "x86-64-v3 (-march), 4 double lanes": what may change the bits from one build to another.
std::string build_arch();

}  // namespace dem2d::audit
