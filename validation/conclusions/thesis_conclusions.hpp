// The thesis's own conclusions (sections 4.6, 5.9-5.10 and the general conclusion) as checks:
// each is a statement about how one study compares with another or with a formula, so it can
// hold at one reading of the model and not at another. Evaluated from the studies' summary.json
// files of each reading (reports/STUDY for the thesis reading, reports/calibrated/STUDY for the
// calibrated one), never from a run of its own; written to reports/conclusions.md, one table
// with both readings, each verdict by a criterion stated beside it.
#pragma once
#include <string>
#include <vector>

namespace dem2d::conclusions {

struct Verdict {
  std::string reading;   // "thesis", "calibrated"
  std::string state;     // "holds", "does not hold", "not run"
  std::string numbers;   // ours, with intervals where an ensemble gives them
  std::string why;       // one sentence when it does not hold (or what is missing)
};

struct Conclusion {
  int number = 0;
  std::string statement;  // the thesis's words, shortened
  std::string criterion;  // how we decide
  std::vector<Verdict> verdicts;  // one per reading
};

// The six conclusions at each reading whose folder exists under `reports`.
std::vector<Conclusion> evaluate(const std::string& reports);

// Writes reports/conclusions.md; returns the number of conclusions.
int write_conclusions(const std::string& reports);

}  // namespace dem2d::conclusions
