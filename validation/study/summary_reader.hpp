// A study's summary.json read back (report_writer.hpp writes it): as a whole Report, what the
// assembly of an ensemble (ensemble.hpp) averages; or one metric of another study: the
// oedometer takes phi_peak of the biaxial study, the retaining wall phi_peak and phi_c, the
// stress-path study the biaxial q peaks and the wall's measured K_a and K_p. Such a metric is
// looked for beside the caller's report folder first (<out>/../<study>/summary.json), then in
// reports/<study>/ of the source tree. The other study's folder may hold an ensemble
// (ensemble.hpp): its value is then the mean over the samples, or the first sample's own.
#pragma once
#include "validation/study/study.hpp"

#include <optional>
#include <string>

namespace dem2d::study {

// The study's Report as written: study, size, commit, grains, wall_s, threads, metrics, checks
// and items (its Text is not in summary.json); null numbers are NaN. Throws InputError naming
// the file and what is wrong when it is not such a summary.
Report read_summary(const std::string& path);
Report parse_summary(const std::string& text, const std::string& source);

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
