#include "validation/study/summary_json.hpp"

#include "core/types.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace dem2d::study {

namespace {

struct Value {
  enum Kind { null, boolean, number, string, array, object } kind = null;
  bool b = false;
  double x = no_value;
  std::string s;
  std::vector<Value> items;
  std::vector<std::pair<std::string, Value>> members;

  const Value* get(const std::string& key) const {
    for (const auto& m : members)
      if (m.first == key) return &m.second;
    return nullptr;
  }
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : t_(text), src_(source) {}

  Value document() {
    Value v = value();
    space();
    if (p_ != t_.size()) fail("text after the end of the document");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("'{}': not a study summary (character {}: {})", src_, p_, what));
  }
  void space() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\n' || t_[p_] == '\t' || t_[p_] == '\r')) ++p_;
  }
  bool take(char c) {
    space();
    if (p_ < t_.size() && t_[p_] == c) {
      ++p_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(fmt::format("expected '{}'", c));
  }
  bool word(const char* w) {
    const std::string s(w);
    if (t_.compare(p_, s.size(), s) == 0) {
      p_ += s.size();
      return true;
    }
    return false;
  }
  std::string str() {
    expect('"');
    std::string o;
    while (p_ < t_.size() && t_[p_] != '"') {
      char c = t_[p_++];
      if (c == '\\') {
        if (p_ >= t_.size()) fail("unfinished escape");
        const char e = t_[p_++];
        c = e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;  // \" \\ \/ as themselves
      }
      o += c;
    }
    expect('"');
    return o;
  }
  Value value() {
    space();
    if (p_ >= t_.size()) fail("unexpected end");
    Value v;
    const char c = t_[p_];
    if (c == '{') {
      ++p_;
      v.kind = Value::object;
      if (take('}')) return v;
      do {
        space();
        std::string k = str();
        expect(':');
        v.members.emplace_back(std::move(k), value());
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      ++p_;
      v.kind = Value::array;
      if (take(']')) return v;
      do v.items.push_back(value());
      while (take(','));
      expect(']');
    } else if (c == '"') {
      v.kind = Value::string;
      v.s = str();
    } else if (word("true")) {
      v.kind = Value::boolean;
      v.b = true;
    } else if (word("false")) {
      v.kind = Value::boolean;
    } else if (word("null")) {
      v.kind = Value::null;
    } else {
      const char* begin = t_.c_str() + p_;
      char* end = nullptr;
      v.x = std::strtod(begin, &end);
      if (end == begin) fail("expected a value");
      v.kind = Value::number;
      p_ += std::size_t(end - begin);
    }
    return v;
  }

  const std::string& t_;
  const std::string& src_;
  std::size_t p_ = 0;
};

}  // namespace

Report parse_summary_json(const std::string& text, const std::string& source) {
  const Value doc = Parser(text, source).document();
  auto need = [&](const Value& o, const char* key, Value::Kind kind, bool null_ok = false) -> const Value& {
    const Value* v = o.get(key);
    if (!v || !(v->kind == kind || (null_ok && v->kind == Value::null)))
      throw InputError(fmt::format("'{}': not a study summary ('{}' missing or of the wrong type)", source, key));
    return *v;
  };
  if (doc.kind != Value::object) throw InputError(fmt::format("'{}': not a study summary (not an object)", source));
  Report r;
  r.study = need(doc, "study", Value::string).s;
  r.size = need(doc, "size", Value::string).s;
  r.commit = need(doc, "commit", Value::string).s;
  r.grains = std::size_t(need(doc, "grains", Value::number).x);
  r.wall_s = need(doc, "wall_s", Value::number, true).x;
  r.threads = int(need(doc, "threads", Value::number).x);
  for (const Value& m : need(doc, "metrics", Value::array).items)
    r.metrics.push_back({need(m, "name", Value::string).s, need(m, "value", Value::number, true).x,
                         need(m, "thesis", Value::number, true).x, need(m, "unit", Value::string).s,
                         need(m, "note", Value::string).s});
  for (const Value& c : need(doc, "checks", Value::array).items)
    r.checks.push_back({need(c, "name", Value::string).s, need(c, "pass", Value::boolean).b,
                        need(c, "detail", Value::string).s, need(c, "asserted", Value::boolean).b});
  for (const Value& i : need(doc, "items", Value::array).items)
    r.items.push_back({need(i, "id", Value::string).s, need(i, "file", Value::string).s,
                       need(i, "metric", Value::string).s, need(i, "status", Value::string).s,
                       need(i, "note", Value::string).s});
  return r;
}

Report read_summary_json(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(fmt::format("cannot read '{}'", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_summary_json(ss.str(), path);
}

}  // namespace dem2d::study
