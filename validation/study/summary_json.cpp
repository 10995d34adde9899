#include "validation/study/summary_json.hpp"

#include "core/types.hpp"
#include "validation/study/json_value.hpp"

#include <fmt/format.h>

namespace dem2d::study {

namespace {

using T = Json::Type;

const Json& need(const Json& o, const char* key, T type, const std::string& source, bool null_ok = false) {
  const Json* v = o.get(key);
  if (!v || !(v->type == type || (null_ok && v->type == T::null)))
    throw InputError(fmt::format("'{}': not a study summary ('{}' missing or of the wrong type)", source, key));
  return *v;
}

double number(const Json& o, const char* key, const std::string& source, bool null_ok = false) {
  const Json& v = need(o, key, T::number, source, null_ok);
  return v.type == T::null ? no_value : v.n;
}

Report from_json(const Json& doc, const std::string& source) {
  if (doc.type != T::object) throw InputError(fmt::format("'{}': not a study summary (not an object)", source));
  auto str = [&](const Json& o, const char* key) { return need(o, key, T::string, source).s; };
  auto boolean = [&](const Json& o, const char* key) { return need(o, key, T::boolean, source).b; };
  Report r;
  r.study = str(doc, "study");
  r.size = str(doc, "size");
  r.commit = str(doc, "commit");
  // reading, settings, headline_only: absent from summaries written before readings existed
  if (const Json* v = doc.get("reading"); v && v->type == T::string) r.reading = v->s;
  if (const Json* v = doc.get("settings"); v && v->type == T::array)
    for (const Json& x : v->items)
      if (x.type == T::string) r.settings.push_back(x.s);
  if (const Json* v = doc.get("headline_only"); v && v->type == T::boolean) r.headline_only = v->b;
  r.grains = std::size_t(number(doc, "grains", source));
  r.wall_s = number(doc, "wall_s", source, true);
  r.threads = int(number(doc, "threads", source));
  for (const Json& m : need(doc, "metrics", T::array, source).items)
    r.metrics.push_back({str(m, "name"), number(m, "value", source, true), number(m, "thesis", source, true),
                         str(m, "unit"), str(m, "note")});
  for (const Json& c : need(doc, "checks", T::array, source).items)
    r.checks.push_back({str(c, "name"), boolean(c, "pass"), str(c, "detail"), boolean(c, "asserted")});
  for (const Json& i : need(doc, "items", T::array, source).items)
    r.items.push_back({str(i, "id"), str(i, "file"), str(i, "metric"), str(i, "status"), str(i, "note")});
  return r;
}

}  // namespace

Report parse_summary_json(const std::string& text, const std::string& source) {
  return from_json(parse_json(text, source), source);
}

Report read_summary_json(const std::string& path) { return from_json(read_json_file(path), path); }

}  // namespace dem2d::study
