#include "validation/study/summary_reader.hpp"

#include "validation/study/json_value.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace dem2d::study {

namespace fs = std::filesystem;

std::optional<ForeignMetric> read_study_metric(const std::string& out, const std::string& study,
                                               const std::string& metric, Sample which) {
  const std::string here = (fs::path(out) / ".." / study).lexically_normal().string();
  const std::string repo = std::string(DEM2D_SOURCE_DIR) + "/reports/" + study;
  for (const std::string& dir : {here, repo}) {
    std::string path = dir + "/summary.json";
    if (!fs::exists(path)) continue;
    try {
      Json j = read_json_file(path);
      const int samples = int(j.number_or("samples", 1));
      const Json* runs = j.get("runs");
      std::string what;
      if (samples >= 2 && which == Sample::first && runs && !runs->items.empty()) {
        // the first sample's own summary: <dir>/<run id after "study/">/summary.json
        const std::string id = runs->items.front().s;
        path = dir + "/" + id.substr(id.find('/') + 1) + "/summary.json";
        if (!fs::exists(path)) continue;
        j = read_json_file(path);
        what = ", its first sample " + id;
      } else if (samples >= 2) {
        what = fmt::format(", mean of {} samples", samples);
      }
      for (const auto& m : j.array("metrics", path)) {
        if (m.string_or("name", "") != metric) continue;
        const double v = m.number_or("value", no_value);
        if (!std::isfinite(v)) break;
        ForeignMetric r;
        r.value = v;
        r.size = j.string_or("size", "?");
        if (what.rfind(", mean", 0) == 0) {
          r.sd = m.number_or("sd", no_value);
          r.samples = samples;
        }
        r.source = fmt::format("reports/{}/summary.json ({} size{}{})", study, r.size, what,
                               dir == here ? ", beside this report" : "");
        return r;
      }
    } catch (const std::exception&) {
      continue;  // not a summary we can read: as if absent
    }
  }
  return std::nullopt;
}

}  // namespace dem2d::study
