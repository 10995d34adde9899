// The little JSON the audit reads back: its own baseline files and the studies' summary.json
// (validation/study/report_writer.hpp). Objects keep their keys in file order; numbers are
// doubles; null is a number NaN when read with number(). Parse errors are InputError naming
// the file, the line and what was expected.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dem2d::study {

struct Json {
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<Json> items;                                // array
  std::vector<std::pair<std::string, Json>> members;      // object, in file order

  const Json* get(const std::string& key) const;          // nullptr: absent (or not an object)
  // Typed reads of a member; throw InputError naming `where` and the key when absent or of
  // another type (number() takes null as NaN, and `fallback` when absent if given).
  double number(const std::string& key, const std::string& where) const;
  double number_or(const std::string& key, double fallback) const;
  std::string string(const std::string& key, const std::string& where) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  const std::vector<Json>& array(const std::string& key, const std::string& where) const;
};

Json parse_json(const std::string& text, const std::string& source);
Json read_json_file(const std::string& path);

// A JSON string literal of s (quotes, backslashes and control characters escaped).
std::string json_quote(const std::string& s);
// A number as JSON: the shortest text that reads back as the same double; null for NaN.
std::string json_number(double v);

}  // namespace dem2d::study
