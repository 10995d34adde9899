#include "validation/study/baseline_bands.hpp"

#include "core/simd.hpp"
#include "core/types.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <fstream>

namespace dem2d::study {

namespace {

std::string q(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

}  // namespace

void write_baseline_bands(const std::string& study, const std::string& size, const std::string& commit,
                          const std::string& first_run, const std::vector<BandInput>& bands, const std::string& path) {
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  int samples = 0;
  for (const auto& b : bands) samples = std::max(samples, b.samples);
  const std::string cmd = fmt::format("dem2d reproduce {} --size {} --seeds {}", study, size, samples);
  std::string o = "{\n";
  o += "  \"format\": 1,\n";
  o += fmt::format("  \"scope\": {},\n  \"size\": {},\n  \"commit\": {},\n  \"date\": {},\n", q(study), q(size),
                   q(commit), q(date));
  o += fmt::format("  \"arch\": {},\n", q(fmt::format("{} double lanes", simd_width)));
  o += fmt::format("  \"why\": {},\n  \"history\": [],\n  \"quantities\": [",
                   q(fmt::format("bands of {} sd over an ensemble of {} samples ({})", ensemble_band_sds, samples, cmd)));
  bool first = true;
  for (const auto& b : bands) {
    if (!std::isfinite(b.value) || !(b.sd > 0) || b.samples < 2) continue;
    const std::string origin =
        fmt::format("{} x the sd {:.6g} {} of {} samples ({}); value of {}", ensemble_band_sds, b.sd, b.unit,
                    b.samples, cmd, first_run);
    o += fmt::format("{}\n    {{\"name\": {}, \"value\": {:.17g}, \"unit\": {}, \"band\": {:.17g}, \"band_kind\": "
                     "\"ensemble_sd\", \"band_origin\": {}, \"sd\": {:.17g}, \"samples\": {}}}",
                     first ? "" : ",", q(b.name), b.value, q(b.unit), ensemble_band_sds * b.sd, q(origin), b.sd,
                     b.samples);
    first = false;
  }
  o += first ? "]\n}\n" : "\n  ]\n}\n";
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
  f << o;
}

}  // namespace dem2d::study
