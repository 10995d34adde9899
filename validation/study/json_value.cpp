#include "validation/study/json_value.hpp"

#include "core/types.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace dem2d::study {

namespace {

struct Parser {
  const std::string& t;
  const std::string& src;
  std::size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1;
    for (std::size_t k = 0; k < i && k < t.size(); ++k) line += t[k] == '\n';
    throw InputError(fmt::format("{}: line {}: {}", src, line, what));
  }
  void ws() {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\n' || t[i] == '\r' || t[i] == '\t')) ++i;
  }
  bool word(const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (t.compare(i, n, w) == 0) {
      i += n;
      return true;
    }
    return false;
  }
  std::string str() {
    if (t[i] != '"') fail("expected a string");
    ++i;
    std::string o;
    while (i < t.size() && t[i] != '"') {
      char c = t[i++];
      if (c == '\\') {
        if (i >= t.size()) break;
        const char e = t[i++];
        switch (e) {
          case 'n': o += '\n'; break;
          case 't': o += '\t'; break;
          case 'r': o += '\r'; break;
          case 'b': o += '\b'; break;
          case 'f': o += '\f'; break;
          case 'u': {
            if (i + 4 > t.size()) fail("expected four hex digits after \\u");
            const unsigned long cp = std::strtoul(t.substr(i, 4).c_str(), nullptr, 16);
            i += 4;
            // UTF-8 of a code point of the basic plane (the writer escapes control characters only)
            if (cp < 0x80) o += char(cp);
            else if (cp < 0x800) { o += char(0xC0 | (cp >> 6)); o += char(0x80 | (cp & 0x3F)); }
            else { o += char(0xE0 | (cp >> 12)); o += char(0x80 | ((cp >> 6) & 0x3F)); o += char(0x80 | (cp & 0x3F)); }
            break;
          }
          default: o += e;
        }
      } else {
        o += c;
      }
    }
    if (i >= t.size()) fail("a string is not closed");
    ++i;
    return o;
  }
  Json value() {
    ws();
    if (i >= t.size()) fail("expected a value, found the end of the file");
    Json v;
    const char c = t[i];
    if (c == '{') {
      v.type = Json::Type::object;
      ++i;
      ws();
      if (i < t.size() && t[i] == '}') { ++i; return v; }
      for (;;) {
        ws();
        if (i >= t.size() || t[i] != '"') fail("expected a member name in quotes");
        std::string k = str();
        ws();
        if (i >= t.size() || t[i] != ':') fail(fmt::format("expected ':' after \"{}\"", k));
        ++i;
        v.members.emplace_back(std::move(k), value());
        ws();
        if (i < t.size() && t[i] == ',') { ++i; continue; }
        if (i < t.size() && t[i] == '}') { ++i; return v; }
        fail("expected ',' or '}' in an object");
      }
    }
    if (c == '[') {
      v.type = Json::Type::array;
      ++i;
      ws();
      if (i < t.size() && t[i] == ']') { ++i; return v; }
      for (;;) {
        v.items.push_back(value());
        ws();
        if (i < t.size() && t[i] == ',') { ++i; continue; }
        if (i < t.size() && t[i] == ']') { ++i; return v; }
        fail("expected ',' or ']' in an array");
      }
    }
    if (c == '"') {
      v.type = Json::Type::string;
      v.s = str();
      return v;
    }
    if (word("true")) { v.type = Json::Type::boolean; v.b = true; return v; }
    if (word("false")) { v.type = Json::Type::boolean; return v; }
    if (word("null")) return v;
    if (word("NaN") || word("nan")) {  // not JSON, but what a careless writer leaves
      v.type = Json::Type::number;
      v.n = std::numeric_limits<double>::quiet_NaN();
      return v;
    }
    const char* b = t.c_str() + i;
    char* e = nullptr;
    v.n = std::strtod(b, &e);
    if (e == b) fail(fmt::format("expected a value, found '{}'", t.substr(i, 12)));
    v.type = Json::Type::number;
    i += std::size_t(e - b);
    return v;
  }
};

const char* type_word(Json::Type t) {
  switch (t) {
    case Json::Type::null: return "null";
    case Json::Type::boolean: return "a boolean";
    case Json::Type::number: return "a number";
    case Json::Type::string: return "a string";
    case Json::Type::array: return "an array";
    case Json::Type::object: return "an object";
  }
  return "?";
}

}  // namespace

const Json* Json::get(const std::string& key) const {
  if (type != Type::object) return nullptr;
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

double Json::number(const std::string& key, const std::string& where) const {
  const Json* v = get(key);
  if (!v) throw InputError(fmt::format("{}: no \"{}\"; expected a number", where, key));
  if (v->type == Type::null) return std::numeric_limits<double>::quiet_NaN();
  if (v->type != Type::number)
    throw InputError(fmt::format("{}: \"{}\" is {}; expected a number", where, key, type_word(v->type)));
  return v->n;
}

double Json::number_or(const std::string& key, double fallback) const {
  const Json* v = get(key);
  if (!v) return fallback;
  if (v->type == Type::number) return v->n;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string Json::string(const std::string& key, const std::string& where) const {
  const Json* v = get(key);
  if (!v || v->type != Type::string)
    throw InputError(fmt::format("{}: \"{}\" is {}; expected a string", where, key, v ? type_word(v->type) : "absent"));
  return v->s;
}

std::string Json::string_or(const std::string& key, const std::string& fallback) const {
  const Json* v = get(key);
  return v && v->type == Type::string ? v->s : fallback;
}

const std::vector<Json>& Json::array(const std::string& key, const std::string& where) const {
  const Json* v = get(key);
  if (!v || v->type != Type::array)
    throw InputError(fmt::format("{}: \"{}\" is {}; expected an array", where, key, v ? type_word(v->type) : "absent"));
  return v->items;
}

Json parse_json(const std::string& text, const std::string& source) {
  Parser p{text, source};
  Json v = p.value();
  p.ws();
  if (p.i != text.size()) p.fail("text after the end of the JSON value");
  return v;
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open '{}': no such file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str(), path);
}

std::string json_quote(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += char(c);
    } else if (c == '\n') {
      o += "\\n";
    } else if (c == '\t') {
      o += "\\t";
    } else if (c < 0x20) {
      o += fmt::format("\\u{:04x}", c);
    } else {
      o += char(c);
    }
  }
  return o + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{}", v);  // the shortest text that reads back as the same bits
}

}  // namespace dem2d::study
