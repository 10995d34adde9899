// Reading and writing JSON files through nlohmann::json (json_file.hpp).
#include "validation/study/json_file.hpp"

#include "core/types.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace dem2d::study {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

const char* type_word(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "not a JSON value";
  }
}

}  // namespace

Json parse_json(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.what(): "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
    const std::string w = e.what();
    const std::size_t colon = w.find(": ");
    const std::size_t upto = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(upto), '\n');
    throw InputError(fmt::format("{}: line {}: {}", source, line, colon == std::string::npos ? w : w.substr(colon + 2)));
  }
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open '{}': no such file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str(), path);
}

std::string json_text(const Json& j) {
  // invalid UTF-8 in a string (a path, a note) is written as U+FFFD instead of throwing
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void write_json_file(const Json& j, const std::string& path) {
  const std::string text = json_text(j);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
  f << text;
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
}

double six_digits(double v) {
  if (!std::isfinite(v)) return v;
  return std::strtod(fmt::format("{:.6g}", v).c_str(), nullptr);
}

const Json* member(const Json& o, const std::string& key) {
  if (!o.is_object()) return nullptr;
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

double as_number(const Json& v) { return v.is_number() ? v.get<double>() : nan_v; }

std::string as_string(const Json& v) { return v.is_string() ? v.get<std::string>() : std::string(); }

double number_of(const Json& o, const std::string& key, const std::string& where) {
  const Json* v = member(o, key);
  if (!v) throw InputError(fmt::format("{}: no \"{}\"; expected a number", where, key));
  if (v->is_null()) return nan_v;
  if (!v->is_number())
    throw InputError(fmt::format("{}: \"{}\" is {}; expected a number", where, key, type_word(*v)));
  return v->get<double>();
}

double number_or(const Json& o, const std::string& key, double fallback) {
  const Json* v = member(o, key);
  return v ? as_number(*v) : fallback;
}

std::string string_of(const Json& o, const std::string& key, const std::string& where) {
  const Json* v = member(o, key);
  if (!v || !v->is_string())
    throw InputError(fmt::format("{}: \"{}\" is {}; expected a string", where, key, v ? type_word(*v) : "absent"));
  return v->get<std::string>();
}

std::string string_or(const Json& o, const std::string& key, const std::string& fallback) {
  const Json* v = member(o, key);
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

const Json& array_of(const Json& o, const std::string& key, const std::string& where) {
  const Json* v = member(o, key);
  if (!v || !v->is_array())
    throw InputError(fmt::format("{}: \"{}\" is {}; expected an array", where, key, v ? type_word(*v) : "absent"));
  return *v;
}

}  // namespace dem2d::study
