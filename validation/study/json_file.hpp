// JSON files of the studies and the audit (summary.json, the audit's baselines, run stamps, a
// calibration's summary) through nlohmann::json: a file read with errors that name it and the
// line, typed reads of an object's members, and a file written with two-space indentation.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

namespace dem2d::study {

// Members keep the order they are written in (nlohmann::json would sort them by name).
using Json = nlohmann::ordered_json;

// Throw InputError naming `source` (the path) and, for a syntax error, its line.
Json parse_json(const std::string& text, const std::string& source);
Json read_json_file(const std::string& path);
// Two-space indentation and a closing newline. A double is written as the shortest text that
// reads back as the same bits; NaN and the infinities as null, which number_of reads as NaN.
std::string json_text(const Json& j);
void write_json_file(const Json& j, const std::string& path);

// v with six significant digits: the precision summary.json has always given a thesis value,
// a run time and an ensemble's mean and spread (a metric's own value is written in full).
double six_digits(double v);

// The member `key` of object o; nullptr when absent or o is not an object.
const Json* member(const Json& o, const std::string& key);
// A number as a double (null and anything else: NaN); a string ("" when not one).
double as_number(const Json& v);
std::string as_string(const Json& v);
// Typed reads of a member: throw InputError naming `where` and the key when it is absent or of
// another type (number_of takes null as NaN). The _or forms give `fallback` when absent (and
// number_or NaN when it is there but not a number).
double number_of(const Json& o, const std::string& key, const std::string& where);
double number_or(const Json& o, const std::string& key, double fallback);
std::string string_of(const Json& o, const std::string& key, const std::string& where);
std::string string_or(const Json& o, const std::string& key, const std::string& fallback);
const Json& array_of(const Json& o, const std::string& key, const std::string& where);

}  // namespace dem2d::study
