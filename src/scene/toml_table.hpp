// The typed reading of a scene file's TOML tables: where a value came from, a table's getters
// that name the key path and the expected type, and the text of values in messages. Private to
// the scene reader (scene_toml*.cpp, scene_override.cpp, flat_parameters.cpp).
#pragma once
#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dem2d::scene_detail {

// ---------------------------------------------------------------------------------------
// Formatting values for messages and for Scene::flat_parameters.

std::string fmt_double(double v);

// TOML-like text of a node. quote_strings = false gives bare strings at the top level
// (flat_parameters); strings inside arrays are always quoted so the text stays unambiguous.
std::string show(const toml::node& n, bool quote_strings = true);

// "a string", "an integer", "a number"... as a message names the type of a node.
std::string type_name(const toml::node& n);
std::string join(const std::vector<std::string>& v, const std::string& sep = ", ");
std::string trim(const std::string& s);
// " (did you mean '...'?)" with the closest of `valid`, or "" when none is close.
std::string hint(const std::string& key, const std::vector<std::string>& valid);

// ---------------------------------------------------------------------------------------
// Where a value came from: its line in the file, or the --set override that put it there.

struct Ctx {
  std::string source;
  std::map<const toml::node*, std::string> origin;  // nodes inserted by an override
};

std::string where(const Ctx& c, const toml::node* n);

// Throws InputError "<source>: <msg> (line N)" (or "(from --set '...')").
[[noreturn]] void fail(const Ctx& c, const toml::node* n, const std::string& msg);

// ---------------------------------------------------------------------------------------
// A table being read: typed getters that name the key path and the expected type.

struct Tbl {
  const Ctx& c;
  const toml::table& t;
  std::string path;  // "" at the root

  std::string kp(const std::string& k) const { return path.empty() ? k : path + "." + k; }
  const toml::node* get(const std::string& k) const { return t.get(k); }
  bool has(const std::string& k) const { return t.contains(k); }

  [[noreturn]] void bad(const std::string& k, const std::string& expected) const {
    const toml::node* n = get(k);
    fail(c, n, "key '" + kp(k) + "' = " + show(*n) + ": expected " + expected);
  }
  [[noreturn]] void bad_type(const std::string& k, const std::string& expected) const {
    bad(k, expected + ", not " + type_name(*get(k)));
  }
  [[noreturn]] void missing(const std::string& k, const std::string& what) const {
    fail(c, &t, (path.empty() ? std::string("the file") : "'" + path + "'") + " needs key '" + k +
                    "' (" + what + ")");
  }

  void check_keys(const std::vector<std::string>& valid) const {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
      const std::string h = hint(key, valid);
      fail(c, &v, "unknown key '" + kp(key) + "'" +
                      (h.empty() ? " (valid keys here: " + join(valid) + ")" : h));
    }
  }

  std::optional<double> num(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (auto f = n->as_floating_point()) return f->get();
    if (auto i = n->as_integer()) return static_cast<double>(i->get());
    bad_type(k, "a number");
  }
  std::optional<long long> integer(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (auto i = n->as_integer()) return i->get();
    bad_type(k, "an integer");
  }
  std::optional<std::string> str(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (auto s = n->as_string()) return s->get();
    bad_type(k, "a string");
  }
  std::optional<bool> boolean(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    if (auto b = n->as_boolean()) return b->get();
    bad_type(k, "true or false");
  }
  std::optional<Vec2> vec2(const std::string& k, const std::string& what = "[x, y]") const {
    const toml::node* n = get(k);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2) bad(k, "an array of two numbers " + what);
    Vec2 v;
    for (int d = 0; d < 2; ++d) {
      const toml::node& e = (*a)[static_cast<std::size_t>(d)];
      if (auto f = e.as_floating_point()) v[d] = f->get();
      else if (auto i = e.as_integer()) v[d] = static_cast<double>(i->get());
      else bad(k, "an array of two numbers " + what);
    }
    return v;
  }
  const toml::table* table(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return nullptr;
    if (auto tt = n->as_table()) return tt;
    bad_type(k, "a table");
  }
  const toml::array* array(const std::string& k) const {
    const toml::node* n = get(k);
    if (!n) return nullptr;
    if (auto a = n->as_array()) return a;
    bad_type(k, "an array");
  }

  // Range checks: the message names the key, the value and what was expected.
  void require(const std::string& k, bool ok, const std::string& expected) const {
    if (!ok) bad(k, expected);
  }
};

// An element of an array of tables, with its path for messages: "materials.sand" when it
// has a (string) name, "grains.list[3]" otherwise.
std::string element_path(const std::string& array_path, const toml::table& t, std::size_t i,
                         bool by_name);

// Element i of an array that must hold tables; any other element is refused with the way to
// write one.
const toml::table& element_table(const Ctx& c, const toml::array& a, std::size_t i,
                                 const std::string& array_path);

// The arrays of tables whose elements are named by their name (materials.sand) in a --set
// override and in Scene::flat_parameters.
extern const std::vector<std::string> named_arrays;

template <class T>
const T* find_named(const std::vector<T>& v, const std::string& name) {
  for (const auto& x : v)
    if (x.name == name) return &x;
  return nullptr;
}
template <class T>
std::vector<std::string> names_of(const std::vector<T>& v) {
  std::vector<std::string> out;
  for (const auto& x : v) out.push_back(x.name);
  return out;
}

// A name that must be unique within its list and not empty.
void check_unique_name(const Tbl& t, const std::string& kind, const std::string& name,
                       const std::vector<std::string>& taken);

}  // namespace dem2d::scene_detail
