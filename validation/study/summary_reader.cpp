#include "validation/study/summary_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace dem2d::study {

std::optional<ForeignMetric> read_study_metric(const std::string& out, const std::string& study,
                                               const std::string& metric) {
  const std::string here = (std::filesystem::path(out) / ".." / study / "summary.json").lexically_normal().string();
  const std::string repo = std::string(DEM2D_SOURCE_DIR) + "/reports/" + study + "/summary.json";
  // metric names are [A-Za-z0-9_]: no regex escaping needed; a null value (NaN) is no match
  const std::regex re("\"name\": \"" + metric + "\", \"value\": ([-0-9.eE+]+)");
  static const std::regex size_re("\"size\": \"([a-z]+)\"");
  for (const std::string& p : {here, repo}) {
    std::ifstream f(p);
    if (!f) continue;
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string text = ss.str();
    std::smatch m;
    if (!std::regex_search(text, m, re)) continue;
    std::smatch sz;
    ForeignMetric r;
    r.value = std::stod(m[1].str());
    r.size = std::regex_search(text, sz, size_re) ? sz[1].str() : "?";
    r.source = fmt::format("reports/{}/summary.json ({} size{})", study, r.size, p == here ? ", beside this report" : "");
    return r;
  }
  return std::nullopt;
}

}  // namespace dem2d::study
