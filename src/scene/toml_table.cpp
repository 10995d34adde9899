// The typed reading of a scene file's TOML tables (toml_table.hpp): the text of values in
// messages, where a value came from, elements of arrays of tables, unique names.
#include "scene/toml_table.hpp"

#include "scene/closest_key.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace dem2d::scene_detail {

// ---------------------------------------------------------------------------------------
// Formatting values for messages and for Scene::flat_parameters.

std::string fmt_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  // Shortest text that reads back to the same double, so messages show what was written.
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // Whole numbers below a million in full (2600, not 2.6e3); otherwise "1.2e+07" -> "1.2e7"
  // and "1e-05" -> "1e-5", the way people write them in a scene file.
  if (v == std::floor(v) && std::abs(v) < 1e6) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  std::string s = buf;
  const auto e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    std::string sign;
    if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
      if (ex[0] == '-') sign = "-";
      ex = ex.substr(1);
    }
    while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
    s = mant + "e" + sign + ex;
  }
  return s;
}

std::string show(const toml::node& n, bool quote_strings) {
  if (auto s = n.as_string()) return quote_strings ? "\"" + s->get() + "\"" : s->get();
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) return fmt_double(f->get());
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) out += ", ";
      out += show((*a)[k], true);
    }
    return out + "]";
  }
  if (auto t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out += first ? " " : ", ";
      first = false;
      out += std::string(k.str()) + " = " + show(v, true);
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;
  n.visit([&](auto&& v) { os << v; });
  return os.str();
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? sep : "") + v[k];
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string hint(const std::string& key, const std::vector<std::string>& valid) {
  const std::string c = closest_key(key, valid);
  return c.empty() ? "" : " (did you mean '" + c + "'?)";
}

// Where a value came from: its line in the file, or the --set override that put it there.

std::string where(const Ctx& c, const toml::node* n) {
  if (!n) return "";
  const auto it = c.origin.find(n);
  if (it != c.origin.end()) return " (from --set '" + it->second + "')";
  const auto line = n->source().begin.line;
  return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

[[noreturn]] void fail(const Ctx& c, const toml::node* n, const std::string& msg) {
  throw InputError(c.source + ": " + msg + where(c, n));
}

std::string element_path(const std::string& array_path, const toml::table& t, std::size_t i,
                         bool by_name) {
  if (by_name)
    if (auto n = t.get("name"))
      if (auto s = n->as_string(); s && !s->get().empty()) return array_path + "." + s->get();
  return array_path + "[" + std::to_string(i) + "]";
}

const toml::table& element_table(const Ctx& c, const toml::array& a, std::size_t i,
                                 const std::string& array_path) {
  const toml::node& e = a[i];
  if (auto t = e.as_table()) return *t;
  fail(c, &e, "'" + array_path + "[" + std::to_string(i) + "]' = " + show(e) +
                  ": expected a table (write [[" + array_path + "]] sections, or { key = value } items)");
}

const std::vector<std::string> named_arrays = {"materials", "groups", "walls", "stages", "probes"};

void check_unique_name(const Tbl& t, const std::string& kind, const std::string& name,
                       const std::vector<std::string>& taken) {
  if (!t.has("name")) {  // a default name (stages, probes) that an explicit one already took
    if (std::find(taken.begin(), taken.end(), name) != taken.end())
      fail(t.c, &t.t, "'" + t.path + "' has no name and its default name '" + name +
                          "' is taken: give it a name = \"...\"");
    return;
  }
  t.require("name", !name.empty(), "a non-empty " + kind + " name");
  if (std::find(taken.begin(), taken.end(), name) != taken.end())
    t.bad("name", "a name not used by another " + kind);
}

}  // namespace dem2d::scene_detail
