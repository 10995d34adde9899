// A metric of another study, read back from its summary.json (report_writer.hpp's schema):
// the oedometer takes phi_peak of the biaxial study, the retaining wall phi_peak and phi_c,
// the stress-path study the biaxial q peaks and the wall's measured K_a and K_p. Looked for
// beside the caller's report folder first (<out>/../<study>/summary.json), then in
// reports/<study>/ of the source tree. The other study's folder may hold an ensemble
// (ensemble.hpp): its value is then the mean over the samples, or the first sample's own.
#pragma once
#include "validation/study/study.hpp"

#include <optional>
#include <string>

namespace dem2d::study {

struct ForeignMetric {
  double value = 0;
  std::string size;    // "smoke", "full" or "?"
  std::string source;  // "reports/biaxial/summary.json (full size, mean of 5 samples, beside this report)"
  double sd = no_value;  // an ensemble's seed-to-seed sd (NaN for one run)
  int samples = 1;
};

// mean: an ensemble's mean (one run: its value); first: the first sample's own value, the
// sample a plain run of that study makes (for a comparison of the same sample).
enum class Sample { mean, first };

// nullopt when no summary.json is found or it has no finite value of that name.
std::optional<ForeignMetric> read_study_metric(const std::string& out, const std::string& study,
                                               const std::string& metric, Sample which = Sample::mean);

}  // namespace dem2d::study
