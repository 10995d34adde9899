#include "validation/audit/baseline_file.hpp"

#include "core/simd.hpp"
#include "core/types.hpp"
#include "plot/gnuplot.hpp"
#include "validation/study/json_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#ifndef DEM2D_ARCH_NAME
#define DEM2D_ARCH_NAME "unknown"
#endif

namespace dem2d::audit {

using study::array_of;
using study::Json;
using study::member;
using study::number_of;
using study::number_or;
using study::parse_json;
using study::string_of;
using study::string_or;

const Quantity* Baseline::find(const std::string& name) const {
  for (const auto& q : quantities)
    if (q.name == name) return &q;
  return nullptr;
}

std::string baseline_path(const std::string& dir, const std::string& scope, const std::string& size) {
  return scope == "verification" ? dir + "/verification.json" : fmt::format("{}/{}.{}.json", dir, scope, size);
}

std::string curves_dir(const std::string& dir, const std::string& scope, const std::string& size) {
  return fmt::format("{}/{}.{}", dir, scope, size);
}

std::string build_arch() {
  return fmt::format("-march={}, {} double lanes", DEM2D_ARCH_NAME, simd_width);
}

std::string write_baseline_text(const Baseline& b) {
  Json j = Json::object();
  j["format"] = b.format;
  j["scope"] = b.scope;
  j["size"] = b.size;
  j["commit"] = b.commit;
  j["date"] = b.date;
  j["arch"] = b.arch;
  j["why"] = b.why;
  Json history = Json::array(), quantities = Json::array();
  for (const HistoryEntry& h : b.history)
    history.push_back(Json::object({{"date", h.date}, {"commit", h.commit}, {"why", h.why}}));
  // every number in full: the shortest text that reads back as the same bits
  for (const Quantity& q : b.quantities) {
    Json e = Json::object({{"name", q.name}, {"value", q.value}, {"unit", q.unit}, {"band", q.band},
                           {"band_kind", q.band_kind}, {"band_origin", q.band_origin}});
    if (std::isfinite(q.tolerance)) {
      e["reference"] = q.reference;
      e["tolerance"] = q.tolerance;
      e["absolute"] = q.absolute;
    }
    if (q.samples > 0) {
      e["sd"] = q.sd;
      e["samples"] = q.samples;
    }
    quantities.push_back(std::move(e));
  }
  j["history"] = std::move(history);
  j["quantities"] = std::move(quantities);
  return study::json_text(j);
}

void write_baseline(const Baseline& b, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  plot::write_file(path, write_baseline_text(b));
}

Baseline parse_baseline(const std::string& text, const std::string& source) {
  const Json j = parse_json(text, source);
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object", source));
  Baseline b;
  const double f = number_of(j, "format", source);
  if (f != 1) throw InputError(fmt::format("{}: \"format\" is {}; this dem2d reads format 1", source, f));
  b.scope = string_of(j, "scope", source);
  b.size = string_of(j, "size", source);
  b.commit = string_of(j, "commit", source);
  b.date = string_of(j, "date", source);
  b.arch = string_of(j, "arch", source);
  b.why = string_of(j, "why", source);
  if (b.why.empty()) throw InputError(fmt::format("{}: \"why\" is empty; every baseline records its reason", source));
  if (member(j, "history"))
    for (const Json& h : array_of(j, "history", source))
      b.history.push_back({string_or(h, "date", ""), string_or(h, "commit", ""), string_or(h, "why", "")});
  const Json& qs = array_of(j, "quantities", source);
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const Json& e = qs[k];
    const std::string where = fmt::format("{}: quantities[{}]", source, k);
    Quantity q;
    q.name = string_of(e, "name", where);
    const std::string w = fmt::format("{}: quantity '{}'", source, q.name);
    if (b.find(q.name)) throw InputError(fmt::format("{} appears twice", w));
    q.value = number_of(e, "value", w);
    q.unit = string_or(e, "unit", "");
    q.band = number_of(e, "band", w);
    q.band_kind = string_of(e, "band_kind", w);
    q.band_origin = string_of(e, "band_origin", w);
    static const std::vector<std::string> kinds = {"tolerance", "checks", "check_size", "default", "ensemble_sd"};
    if (std::find(kinds.begin(), kinds.end(), q.band_kind) == kinds.end())
      throw InputError(fmt::format("{}: band_kind '{}'; expected tolerance, checks, check_size, default or ensemble_sd",
                                   w, q.band_kind));
    if (!(q.band >= 0)) throw InputError(fmt::format("{}: band {}; expected a number >= 0", w, q.band));
    q.reference = number_or(e, "reference", study::no_value);
    q.tolerance = number_or(e, "tolerance", study::no_value);
    if (const Json* a = member(e, "absolute")) q.absolute = a->is_boolean() && a->get<bool>();
    q.sd = number_or(e, "sd", study::no_value);
    q.samples = int(number_or(e, "samples", 0));
    if (q.band_kind == "ensemble_sd" && !(q.samples >= 2 && q.sd >= 0))
      throw InputError(fmt::format("{}: an ensemble_sd band needs \"sd\" >= 0 and \"samples\" >= 2", w));
    b.quantities.push_back(std::move(q));
  }
  return b;
}

Baseline read_baseline(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open baseline '{}': no such file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_baseline(ss.str(), path);
}

}  // namespace dem2d::audit
