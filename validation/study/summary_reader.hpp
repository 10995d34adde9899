// A metric of another study, read back from its summary.json (report_writer.hpp's schema):
// the oedometer takes phi_peak of the biaxial study, the stress-path study the retaining
// wall's measured K_a and K_p. Looked for beside the caller's report folder first
// (<out>/../<study>/summary.json), then in reports/<study>/ of the source tree.
#pragma once
#include <optional>
#include <string>

namespace dem2d::study {

struct ForeignMetric {
  double value = 0;
  std::string size;    // "smoke", "full" or "?"
  std::string source;  // "reports/biaxial/summary.json (full size, beside this report)"
};

// nullopt when no summary.json is found or it has no finite value of that name.
std::optional<ForeignMetric> read_study_metric(const std::string& out, const std::string& study,
                                               const std::string& metric);

}  // namespace dem2d::study
