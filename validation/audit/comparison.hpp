// Quantity by quantity, the baseline against now: change, band, |change| / band, verdict.
//   same     the same bits (or both not a number)
//   within   |change| <= band
//   MOVED    |change| > band (also: one of the two is not a number)
//   FAIL     a verification row that now fails its own tolerance against its reference
//   new      no baseline for it (not a failure: `dem2d audit --update` records it)
//   GONE     in the baseline, no longer produced
// An audit fails (exit 1) on any MOVED, FAIL or GONE.
#pragma once
#include "validation/audit/baseline_file.hpp"

#include <string>
#include <vector>

namespace dem2d::audit {

enum class Verdict { same, within, moved, fail, added, gone };
const char* verdict_word(Verdict v);
bool is_failure(Verdict v);

struct Row {
  std::string scope;   // "verification" or the study
  std::string name;
  std::string unit;
  double baseline = study::no_value, now = study::no_value;
  double change = study::no_value;  // now - baseline
  double band = study::no_value;
  double ratio = study::no_value;   // |change| / band (inf for a change against a zero band)
  Verdict verdict = Verdict::same;
  std::string band_origin;
};

// The rows of one scope: every quantity of `now` against `base` (nullptr: no baseline file),
// then the baseline's quantities that `now` lacks.
std::vector<Row> compare(const std::string& scope, const Baseline* base, const std::vector<Quantity>& now);

// Failures first, then by |change| / band, largest first; ties by scope and name.
void sort_rows(std::vector<Row>& rows);

// The table as text (fixed-width columns) or Markdown.
std::string format_table(const std::vector<Row>& rows, bool markdown);

}  // namespace dem2d::audit
