// The assembly of a study's runs (run_plan.hpp) into its report folder. One run (--seeds 1):
// the run's own outputs are the study's; the assembly only checks they are there. An
// ensemble (--seeds K): from each run's summary.json, every metric's mean, sample standard
// deviation and 95 % t-interval of the mean (ensemble_stats.hpp); each check passes when it
// passes in every sample; each figure drawn by plot_lines as the mean curve with a +- sd band
// (band_figure.hpp), other figures as drawn in the first run; the thesis's numbers against
// the interval. Writes summary.json (report_writer.hpp's schema, a metric's value being the
// mean, with sd, ci95, n and the values of each sample added), report.md and items.tsv.
// `dem2d audit --update --from` the folder takes the audit's bands from it (band_rules.hpp).
#pragma once
#include "validation/study/run_plan.hpp"
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::study {

struct Assembly {
  std::vector<std::string> present, missing;  // run ids
  bool pass = false;                          // every asserted check of every present run
};

// Assembles the present runs of `plan` into `out`; names the missing ones (in report.md and
// summary.json, and returned). Throws InputError when no run is present.
// reading: the reading the assembly is made for (Options::reading); the runs' summaries say
// which settings they ran, and the report names both when the runs carry no reading name of
// their own (runs made by `dem2d calibrate` with --set, say).
Assembly assemble(const Study& study, const std::vector<RunSpec>& plan, const std::string& out,
                  const std::string& reading = "thesis");

}  // namespace dem2d::study
