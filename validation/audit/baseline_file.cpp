#include "validation/audit/baseline_file.hpp"

#include "core/simd.hpp"
#include "core/types.hpp"
#include "plot/gnuplot.hpp"
#include "validation/study/json_value.hpp"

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

using study::Json;
using study::json_number;
using study::json_quote;
using study::parse_json;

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
  std::string o = "{\n";
  o += fmt::format("  \"format\": {},\n", b.format);
  o += fmt::format("  \"scope\": {},\n", json_quote(b.scope));
  o += fmt::format("  \"size\": {},\n", json_quote(b.size));
  o += fmt::format("  \"commit\": {},\n", json_quote(b.commit));
  o += fmt::format("  \"date\": {},\n", json_quote(b.date));
  o += fmt::format("  \"arch\": {},\n", json_quote(b.arch));
  o += fmt::format("  \"why\": {},\n", json_quote(b.why));
  o += "  \"history\": [";
  for (std::size_t k = 0; k < b.history.size(); ++k)
    o += fmt::format("{}\n    {{\"date\": {}, \"commit\": {}, \"why\": {}}}", k ? "," : "", json_quote(b.history[k].date),
                     json_quote(b.history[k].commit), json_quote(b.history[k].why));
  o += b.history.empty() ? "],\n" : "\n  ],\n";
  o += "  \"quantities\": [";
  for (std::size_t k = 0; k < b.quantities.size(); ++k) {
    const Quantity& q = b.quantities[k];
    o += fmt::format("{}\n    {{\"name\": {}, \"value\": {}, \"unit\": {}, \"band\": {}, \"band_kind\": {}, \"band_origin\": {}",
                     k ? "," : "", json_quote(q.name), json_number(q.value), json_quote(q.unit), json_number(q.band),
                     json_quote(q.band_kind), json_quote(q.band_origin));
    if (std::isfinite(q.tolerance))
      o += fmt::format(", \"reference\": {}, \"tolerance\": {}, \"absolute\": {}", json_number(q.reference),
                       json_number(q.tolerance), q.absolute ? "true" : "false");
    if (q.samples > 0) o += fmt::format(", \"sd\": {}, \"samples\": {}", json_number(q.sd), q.samples);
    o += "}";
  }
  o += b.quantities.empty() ? "]\n" : "\n  ]\n";
  o += "}\n";
  return o;
}

void write_baseline(const Baseline& b, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  plot::write_file(path, write_baseline_text(b));
}

Baseline parse_baseline(const std::string& text, const std::string& source) {
  const Json j = parse_json(text, source);
  if (j.type != Json::Type::object) throw InputError(fmt::format("{}: expected a JSON object", source));
  Baseline b;
  const double f = j.number("format", source);
  if (f != 1) throw InputError(fmt::format("{}: \"format\" is {}; this dem2d reads format 1", source, f));
  b.scope = j.string("scope", source);
  b.size = j.string("size", source);
  b.commit = j.string("commit", source);
  b.date = j.string("date", source);
  b.arch = j.string("arch", source);
  b.why = j.string("why", source);
  if (b.why.empty()) throw InputError(fmt::format("{}: \"why\" is empty; every baseline records its reason", source));
  if (j.get("history"))
    for (const auto& h : j.array("history", source))
      b.history.push_back({h.string_or("date", ""), h.string_or("commit", ""), h.string_or("why", "")});
  const auto& qs = j.array("quantities", source);
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const Json& e = qs[k];
    const std::string where = fmt::format("{}: quantities[{}]", source, k);
    Quantity q;
    q.name = e.string("name", where);
    const std::string w = fmt::format("{}: quantity '{}'", source, q.name);
    if (b.find(q.name)) throw InputError(fmt::format("{} appears twice", w));
    q.value = e.number("value", w);
    q.unit = e.string_or("unit", "");
    q.band = e.number("band", w);
    q.band_kind = e.string("band_kind", w);
    q.band_origin = e.string("band_origin", w);
    static const std::vector<std::string> kinds = {"tolerance", "checks", "check_size", "default", "ensemble_sd"};
    if (std::find(kinds.begin(), kinds.end(), q.band_kind) == kinds.end())
      throw InputError(fmt::format("{}: band_kind '{}'; expected tolerance, checks, check_size, default or ensemble_sd",
                                   w, q.band_kind));
    if (!(q.band >= 0)) throw InputError(fmt::format("{}: band {}; expected a number >= 0", w, q.band));
    q.reference = e.number_or("reference", study::no_value);
    q.tolerance = e.number_or("tolerance", study::no_value);
    if (const Json* a = e.get("absolute")) q.absolute = a->type == Json::Type::boolean && a->b;
    q.sd = e.number_or("sd", study::no_value);
    q.samples = int(e.number_or("samples", 0));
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
