#include "validation/study/summary_reader.hpp"

#include "core/types.hpp"
#include "validation/study/json_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace dem2d::study {

namespace fs = std::filesystem;

namespace {

enum class T { number, string, boolean, array };

bool is(const Json& v, T t) {
  switch (t) {
    case T::number: return v.is_number();
    case T::string: return v.is_string();
    case T::boolean: return v.is_boolean();
    case T::array: return v.is_array();
  }
  return false;
}

const Json& need(const Json& o, const char* key, T type, const std::string& source, bool null_ok = false) {
  const Json* v = member(o, key);
  if (!v || !(is(*v, type) || (null_ok && v->is_null())))
    throw InputError(fmt::format("'{}': not a study summary ('{}' missing or of the wrong type)", source, key));
  return *v;
}

double number(const Json& o, const char* key, const std::string& source, bool null_ok = false) {
  return as_number(need(o, key, T::number, source, null_ok));  // null: NaN
}

Report from_json(const Json& doc, const std::string& source) {
  if (!doc.is_object()) throw InputError(fmt::format("'{}': not a study summary (not an object)", source));
  auto str = [&](const Json& o, const char* key) { return need(o, key, T::string, source).get<std::string>(); };
  auto boolean = [&](const Json& o, const char* key) { return need(o, key, T::boolean, source).get<bool>(); };
  Report r;
  r.study = str(doc, "study");
  r.size = str(doc, "size");
  r.commit = str(doc, "commit");
  // reading, settings, headline_only: absent from summaries written before readings existed
  if (const Json* v = member(doc, "reading"); v && v->is_string()) r.reading = v->get<std::string>();
  if (const Json* v = member(doc, "settings"); v && v->is_array())
    for (const Json& x : *v)
      if (x.is_string()) r.settings.push_back(x.get<std::string>());
  if (const Json* v = member(doc, "headline_only"); v && v->is_boolean()) r.headline_only = v->get<bool>();
  r.grains = std::size_t(number(doc, "grains", source));
  r.wall_s = number(doc, "wall_s", source, true);
  r.threads = int(number(doc, "threads", source));
  for (const Json& m : need(doc, "metrics", T::array, source))
    r.metrics.push_back({str(m, "name"), number(m, "value", source, true), number(m, "thesis", source, true),
                         str(m, "unit"), str(m, "note")});
  for (const Json& c : need(doc, "checks", T::array, source))
    r.checks.push_back({str(c, "name"), boolean(c, "pass"), str(c, "detail"), boolean(c, "asserted")});
  for (const Json& i : need(doc, "items", T::array, source))
    r.items.push_back({str(i, "id"), str(i, "file"), str(i, "metric"), str(i, "status"), str(i, "note")});
  return r;
}

}  // namespace

Report parse_summary(const std::string& text, const std::string& source) {
  return from_json(parse_json(text, source), source);
}

Report read_summary(const std::string& path) { return from_json(read_json_file(path), path); }

std::optional<ForeignMetric> read_study_metric(const std::string& out, const std::string& study,
                                               const std::string& metric, Sample which) {
  const std::string here = (fs::path(out) / ".." / study).lexically_normal().string();
  const std::string repo = std::string(DEM2D_SOURCE_DIR) + "/reports/" + study;
  for (const std::string& dir : {here, repo}) {
    std::string path = dir + "/summary.json";
    if (!fs::exists(path)) continue;
    try {
      Json j = read_json_file(path);
      const int samples = int(number_or(j, "samples", 1));
      const Json* runs = member(j, "runs");
      std::string what;
      if (samples >= 2 && which == Sample::first && runs && runs->is_array() && !runs->empty()) {
        // the first sample's own summary: <dir>/<run id after "study/">/summary.json
        const std::string id = as_string(runs->front());
        path = dir + "/" + id.substr(id.find('/') + 1) + "/summary.json";
        if (!fs::exists(path)) continue;
        j = read_json_file(path);
        what = ", its first sample " + id;
      } else if (samples >= 2) {
        what = fmt::format(", mean of {} samples", samples);
      }
      for (const Json& m : array_of(j, "metrics", path)) {
        if (string_or(m, "name", "") != metric) continue;
        const double v = number_or(m, "value", no_value);
        if (!std::isfinite(v)) break;
        ForeignMetric r;
        r.value = v;
        r.size = string_or(j, "size", "?");
        if (what.rfind(", mean", 0) == 0) {
          r.sd = number_or(m, "sd", no_value);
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
