// Scene file reader: TOML (toml++) -> dem2d::Scene. docs/scenes.md is the reference for
// every key; this file must stay in step with it. The reading is strict on purpose: an
// unknown key is an error (with the closest valid key), since a silently ignored typo in a
// verification scene would give a wrong result that looks right.
#include "scene/scene_toml.hpp"

#include "contact/contact_param_table.hpp"
#include "scene/closest_key.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace dem2d {

namespace {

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

// TOML-like text of a node. quote_strings = false gives bare strings at the top level
// (flat_parameters); strings inside arrays are always quoted so the text stays unambiguous.
std::string show(const toml::node& n, bool quote_strings = true) {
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

std::string join(const std::vector<std::string>& v, const std::string& sep = ", ") {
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

// ---------------------------------------------------------------------------------------
// Where a value came from: its line in the file, or the --set override that put it there.

struct Ctx {
  std::string source;
  std::map<const toml::node*, std::string> origin;  // nodes inserted by an override
};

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

// ---------------------------------------------------------------------------------------
// Enumerations.

template <class E>
struct Names {
  std::vector<std::pair<std::string, E>> items;
  std::vector<std::string> words() const {
    std::vector<std::string> w;
    for (auto& [s, e] : items) w.push_back(s);
    return w;
  }
  std::optional<E> find(const std::string& s) const {
    for (auto& [w, e] : items)
      if (w == s) return e;
    return std::nullopt;
  }
  std::string name(E e) const {
    for (auto& [w, v] : items)
      if (v == e) return w;
    return "?";
  }
};

// The names of the laws live with the laws (contact/law_kinds.hpp).
template <class E, std::size_t N>
Names<E> names_of_kinds(const KindName<E> (&kinds)[N]) {
  Names<E> n;
  for (const auto& k : kinds) n.items.emplace_back(k.name, k.kind);
  return n;
}

const Names<TangentialLawKind> tangential_names = names_of_kinds(tangential_law_names);
const Names<RollingLawKind> rolling_names = names_of_kinds(rolling_law_names);
const Names<RollingLeverKind> lever_names = names_of_kinds(rolling_lever_names);
const Names<NeighbourKind> neighbour_names{{{"auto", NeighbourKind::automatic},
                                            {"listed", NeighbourKind::listed},
                                            {"all_pairs", NeighbourKind::all_pairs},
                                            {"cell_grid", NeighbourKind::cell_grid}}};
const Names<WallMotionKind> motion_names{{{"fixed", WallMotionKind::fixed},
                                          {"translate", WallMotionKind::translate},
                                          {"rotate", WallMotionKind::rotate},
                                          {"servo", WallMotionKind::servo}}};
const Names<ProbeKind> probe_names{{{"grain", ProbeKind::grain},
                                    {"contact", ProbeKind::contact},
                                    {"wall", ProbeKind::wall},
                                    {"energy", ProbeKind::energy},
                                    {"contacts", ProbeKind::contacts}}};

template <class E>
std::optional<E> read_enum(const Tbl& t, const std::string& k, const Names<E>& names) {
  const auto s = t.str(k);
  if (!s) return std::nullopt;
  if (auto e = names.find(*s)) return e;
  t.bad(k, "one of " + join(names.words()) + hint(*s, names.words()));
}

// ---------------------------------------------------------------------------------------
// Contact parameters (materials, interactions, walls): keys, ranges and the mixing rule are
// the rows of contact/contact_param_table.cpp.

// Reads the contact keys present in t over `p` (which holds the defaults). mu_k given
// without mu_s is kept; mu_s given without mu_k sets mu_k = mu_s (the one-mu laws).
void read_contact(const Tbl& t, ContactParams& p) {
  for (const auto& row : contact_param_table()) {
    if (auto v = t.num(row.key)) {
      t.require(row.key, row.in_range(*v), row.expected);
      row.ref(p) = *v;
    }
  }
  if (t.has("mu_s") && !t.has("mu_k")) p.tangential.mu_k = p.tangential.mu_s;
}

// The checks that involve more than one key. `what` names the owner ("materials.sand").
void check_contact(const Ctx& c, const toml::node* n, const std::string& what,
                   const ContactParams& p) {
  try {
    validate_contact(p, what);
  } catch (const InputError& e) {
    fail(c, n, e.what());
  }
}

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

// ---------------------------------------------------------------------------------------
// The parts of the file.

struct Reader {
  Ctx& c;
  Scene& s;
  const toml::table& root;

  // Whether the number of grains is known here (inline grains only, no snapshot file).
  bool grain_count_known() const { return s.grains.snapshot_file.empty(); }
  index_t grain_count() const {
    std::size_t n = s.grains.inline_grains.size();
    for (const auto& ch : s.bonds.chains) n += std::size_t(ch.n);
    return static_cast<index_t>(n);
  }

  void check_grain_index(const Tbl& t, const std::string& k, long long i,
                         const toml::node* at = nullptr) const {
    const bool ok = i >= 0 && (!grain_count_known() || i < grain_count());
    if (ok) return;
    const std::string expected =
        grain_count_known() ? "a grain index from 0 to " + std::to_string(grain_count() - 1) +
                                  " (the scene has " + std::to_string(grain_count()) +
                                  (grain_count() == 1 ? " grain)" : " grains)")
                            : "a grain index >= 0";
    if (at) fail(c, at, "key '" + t.kp(k) + "' holds " + std::to_string(i) + ": expected " + expected);
    t.bad(k, expected);
  }

  void read_top() {
    Tbl t{c, root, ""};
    t.check_keys({"title", "gravity", "duration", "max_overlap_fraction", "model", "neighbour",
                  "time_step", "materials", "interactions", "groups", "grains", "bonds", "walls", "stages",
                  "probes", "output"});
    if (auto v = t.str("title")) s.title = *v;
    if (auto g = t.vec2("gravity", "[gx, gy] in m/s^2")) s.gravity = *g;
    if (auto f = t.num("max_overlap_fraction")) {
      t.require("max_overlap_fraction", *f > 0, "a positive fraction of a radius");
      s.max_overlap_fraction = *f;
    }
  }

  void read_model() {
    const toml::table* mt = Tbl{c, root, ""}.table("model");
    if (!mt) return;
    Tbl t{c, *mt, "model"};
    t.check_keys({"tangential", "rolling", "rolling_lever", "clip_normal"});
    if (auto e = read_enum(t, "tangential", tangential_names)) s.tangential = *e;
    if (auto e = read_enum(t, "rolling", rolling_names)) s.rolling = *e;
    if (auto e = read_enum(t, "rolling_lever", lever_names)) s.rolling_lever = *e;
    if (auto b = t.boolean("clip_normal")) s.clip_normal = *b;
  }

  void read_materials() {
    const toml::array* a = Tbl{c, root, ""}.array("materials");
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "materials");
      Tbl t{c, et, element_path("materials", et, i, true)};
      std::vector<std::string> keys = {"name", "density"};
      keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
      t.check_keys(keys);
      MaterialSpec m;
      if (auto n = t.str("name")) m.name = *n;
      else t.missing("name", "the material's name, used by groups, interactions and walls");
      check_unique_name(t, "material", m.name, names_of(s.materials));
      if (auto d = t.num("density")) {
        t.require("density", *d > 0, "a positive density in kg/m^3");
        m.density = *d;
      }
      if (!t.has("kn")) t.missing("kn", "normal stiffness in N/m per m");
      read_contact(t, m.contact);
      check_contact(c, &et, t.path, m.contact);
      s.materials.push_back(m);
    }
  }

  const MaterialSpec* material_ref(const Tbl& t, const std::string& k, const std::string& name) const {
    if (auto m = find_named(s.materials, name)) return m;
    const auto all = names_of(s.materials);
    t.bad(k, "the name of a material (" + (all.empty() ? std::string("none is defined") : join(all)) +
                 ")" + hint(name, all));
  }

  void read_interactions() {
    const toml::array* a = Tbl{c, root, ""}.array("interactions");
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "interactions");
      Tbl t{c, et, "interactions[" + std::to_string(i) + "]"};
      std::vector<std::string> keys = {"materials"};
      keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
      t.check_keys(keys);
      const toml::array* pair = t.array("materials");
      if (!pair) t.missing("materials", "the two material names, [\"a\", \"b\"]");
      if (pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string())
        t.bad("materials", "two material names, [\"a\", \"b\"]");
      InteractionSpec in;
      in.material_a = *(*pair)[0].value<std::string>();
      in.material_b = *(*pair)[1].value<std::string>();
      const MaterialSpec* ma = material_ref(t, "materials", in.material_a);
      const MaterialSpec* mb = material_ref(t, "materials", in.material_b);
      if (in.material_a == in.material_b)
        t.bad("materials", "two different materials (a material's own contacts use its own keys)");
      for (const auto& o : s.interactions)
        if ((o.material_a == in.material_a && o.material_b == in.material_b) ||
            (o.material_a == in.material_b && o.material_b == in.material_a))
          t.bad("materials", "a pair not given by an earlier [[interactions]]");
      // Keys not given take the mix of the two materials (scene.hpp, InteractionSpec), the
      // rule build_world uses for a pair without an interaction.
      in.contact = mix_contact(ma->contact, mb->contact);
      read_contact(t, in.contact);
      check_contact(c, &et, t.path + " (" + in.material_a + "-" + in.material_b + ")", in.contact);
      s.interactions.push_back(in);
    }
  }

  void read_groups() {
    const toml::array* a = Tbl{c, root, ""}.array("groups");
    if (!a) {
      // No [[groups]]: one group "default" of the first material (docs/scenes.md).
      if (!s.materials.empty()) {
        GroupSpec g;
        g.name = "default";
        g.material = s.materials.front().name;
        s.groups.push_back(g);
      }
      return;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "groups");
      Tbl t{c, et, element_path("groups", et, i, true)};
      t.check_keys({"name", "material", "lock_rotation", "lock_x", "lock_y", "velocity", "omega",
                    "gravity"});
      GroupSpec g;
      if (auto n = t.str("name")) g.name = *n;
      else t.missing("name", "the group's name, used by grains");
      check_unique_name(t, "group", g.name, names_of(s.groups));
      if (auto m = t.str("material")) g.material = material_ref(t, "material", *m)->name;
      else if (s.materials.size() == 1) g.material = s.materials.front().name;
      else t.missing("material", "the name of one of the [[materials]]");
      if (auto b = t.boolean("lock_rotation")) g.lock_rotation = *b;
      if (auto b = t.boolean("lock_x")) g.lock_x = *b;
      if (auto b = t.boolean("lock_y")) g.lock_y = *b;
      g.velocity = t.vec2("velocity", "[vx, vy] in m/s");
      g.omega = t.num("omega");
      g.gravity = t.vec2("gravity", "[gx, gy] in m/s^2");
      s.groups.push_back(g);
    }
  }

  std::string group_ref(const Tbl& t, const std::string& k, const std::string& name) const {
    if (find_named(s.groups, name)) return name;
    const auto all = names_of(s.groups);
    t.bad(k, "the name of a group (" + (all.empty() ? std::string("none is defined") : join(all)) +
                 ")" + hint(name, all));
  }

  std::string default_group(const Tbl& t) const {
    if (s.groups.empty())
      fail(c, &t.t, "'" + t.path + "': there is no group for the grains: define [[materials]] (and [[groups]])");
    return s.groups.front().name;
  }

  void read_grains() {
    const toml::table* gt = Tbl{c, root, ""}.table("grains");
    if (!gt) fail(c, &root, "no grains: give [grains] with list = [...] and/or file = \"sample.h5\"");
    Tbl t{c, *gt, "grains"};
    t.check_keys({"list", "file", "file_group", "snapshot"});
    if (const toml::array* a = t.array("list")) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string ep = "grains.list[" + std::to_string(i) + "]";
        const toml::node& e = (*a)[i];
        GrainSpec g;
        if (const toml::array* xyr = e.as_array()) {
          // Compact form [x, y, r]: the default group, at rest.
          const std::string expected = ": expected [x, y, r] (three numbers in metres) or { x = .., y = .., r = .. }";
          if (xyr->size() != 3 || !(*xyr)[0].is_number() || !(*xyr)[1].is_number() || !(*xyr)[2].is_number())
            fail(c, &e, "'" + ep + "' = " + show(e) + expected);
          g.x = *(*xyr)[0].value<double>();
          g.y = *(*xyr)[1].value<double>();
          g.r = *(*xyr)[2].value<double>();
          if (!(g.r > 0))
            fail(c, &e, "key '" + ep + ".r' = " + fmt_double(g.r) + ": expected a positive radius in metres");
          g.group = default_group(t);
        } else {
          const toml::table& et = element_table(c, *a, i, "grains.list");
          Tbl gt2{c, et, ep};
          gt2.check_keys({"x", "y", "r", "vx", "vy", "theta", "omega", "group"});
          for (const char* k : {"x", "y", "r"})
            if (!gt2.has(k)) gt2.missing(k, std::string(k) == "r" ? "radius in metres" : "centre coordinate in metres");
          g.x = *gt2.num("x");
          g.y = *gt2.num("y");
          g.r = *gt2.num("r");
          gt2.require("r", g.r > 0, "a positive radius in metres");
          if (auto v = gt2.num("vx")) g.vx = *v;
          if (auto v = gt2.num("vy")) g.vy = *v;
          if (auto v = gt2.num("theta")) g.theta = *v;
          if (auto v = gt2.num("omega")) g.omega = *v;
          if (auto v = gt2.str("group")) g.group = group_ref(gt2, "group", *v);
          else g.group = default_group(gt2);
        }
        s.grains.inline_grains.push_back(g);
      }
    }
    if (auto f = t.str("file")) {
      t.require("file", !f->empty(), "the path of a sample file (HDF5)");
      s.grains.snapshot_file = *f;
      if (auto g = t.str("file_group")) s.grains.snapshot_group = group_ref(t, "file_group", *g);
      else s.grains.snapshot_group = default_group(t);
      if (auto k = t.integer("snapshot")) {
        t.require("snapshot", *k >= -1, "a snapshot index >= 0, or -1 for the last one");
        s.grains.snapshot_index = static_cast<int>(*k);
      }
    } else {
      for (const char* k : {"file_group", "snapshot"})
        if (t.has(k)) t.bad(k, "no such key without grains.file (it describes the sample file)");
    }
    if (s.grains.inline_grains.empty() && s.grains.snapshot_file.empty())
      fail(c, gt, "no grains: [grains] needs a non-empty list = [...] or file = \"sample.h5\"");
  }


  // [bonds]: the bond law's parameters, listed pairs, chains (docs/scenes.md, bonds).
  void read_bonds() {
    const toml::table* bt = Tbl{c, root, ""}.table("bonds");
    if (!bt) return;
    Tbl t{c, *bt, "bonds"};
    t.check_keys({"kn", "ks", "nu_n", "nu_s", "kr", "list", "chains"});
    BondParams& p = s.bonds.params;
    p = BondParams{0, 0, 0, 0, 0};
    if (auto v = t.num("kn")) { t.require("kn", *v > 0, "a positive normal bond stiffness K_Cn in N/m per m"); p.kn = *v; }
    else t.missing("kn", "the bond's normal stiffness K_Cn in N/m per m");
    struct Opt { const char* key; double* to; const char* what; };
    for (const Opt& o : {Opt{"ks", &p.ks, "a shear bond stiffness K_Cs >= 0 in N/m per m"},
                         Opt{"nu_n", &p.nu_n, "a normal bond damping >= 0 in kg/s per m"},
                         Opt{"nu_s", &p.nu_s, "a shear bond damping >= 0 in kg/s per m"},
                         Opt{"kr", &p.kr, "a bending bond stiffness K_Cr >= 0 in N m/rad per m"}})
      if (auto v = t.num(o.key)) { t.require(o.key, *v >= 0, o.what); *o.to = *v; }
    if (const toml::array* ca = t.array("chains")) {
      for (std::size_t i = 0; i < ca->size(); ++i) {
        const toml::table& et = element_table(c, *ca, i, "bonds.chains");
        Tbl ct{c, et, "bonds.chains[" + std::to_string(i) + "]"};
        ct.check_keys({"group", "n", "r", "spacing", "start", "direction", "on_top", "x0", "lift"});
        ChainSpec ch;
        if (auto g = ct.str("group")) ch.group = group_ref(ct, "group", *g);
        else ch.group = default_group(ct);
        if (auto n = ct.integer("n")) { ct.require("n", *n >= 2, "a number of grains >= 2"); ch.n = int(*n); }
        else ct.missing("n", "the number of grains of the chain");
        if (auto r = ct.num("r")) { ct.require("r", *r > 0, "a positive radius in metres"); ch.r = *r; }
        else ct.missing("r", "the radius of the chain's grains in metres");
        ch.spacing = 2.0 * ch.r;
        if (auto d = ct.num("spacing"))
          { ct.require("spacing", *d >= 2.0 * ch.r, "a centre distance >= 2 r = " + fmt_double(2.0 * ch.r) + " m"); ch.spacing = *d; }
        if (auto b = ct.boolean("on_top")) ch.on_top = *b;
        if (ch.on_top) {
          for (const char* k : {"start", "direction"})
            if (ct.has(k)) ct.bad(k, "no such key with on_top = true (the chain lies horizontal from x0 along +x)");
          if (auto x = ct.num("x0")) ch.x0 = *x;
          else ct.missing("x0", "the x of the first grain's centre, with on_top = true");
          if (auto l = ct.num("lift")) { ct.require("lift", *l >= 0, "a gap >= 0 in metres above the grains' top"); ch.lift = *l; }
        } else {
          for (const char* k : {"x0", "lift"})
            if (ct.has(k)) ct.bad(k, "no such key without on_top = true (give start = [x, y] instead)");
          if (auto st = ct.vec2("start", "[x, y] in metres")) ch.start = *st;
          else ct.missing("start", "the first grain's centre [x, y] in metres, or on_top = true with x0");
          if (auto d = ct.vec2("direction", "[dx, dy]")) {
            ct.require("direction", d->norm() > 0, "a non-zero direction [dx, dy]");
            ch.direction = d->normalized();
          }
        }
        s.bonds.chains.push_back(ch);
      }
    }
    if (const toml::array* la = t.array("list")) {
      for (std::size_t i = 0; i < la->size(); ++i) {
        const toml::node& e = (*la)[i];
        const std::string ep = "bonds.list[" + std::to_string(i) + "]";
        const toml::array* pr = e.as_array();
        if (!pr || pr->size() != 2 || !(*pr)[0].is_integer() || !(*pr)[1].is_integer())
          fail(c, &e, "'" + ep + "' = " + show(e) + ": expected two grain indices [i, j]");
        const long long a = *(*pr)[0].value<long long>(), b = *(*pr)[1].value<long long>();
        for (long long g : {a, b})
          if (g < 0 || (grain_count_known() && g >= grain_count()))
            fail(c, &e, "'" + ep + "' = " + show(e) + ": expected grain indices from 0 to " +
                            (grain_count_known() ? std::to_string(grain_count() - 1) : std::string("the last grain")) +
                            " (the inline grains, then the sample file's, then the chains')");
        if (a == b) fail(c, &e, "'" + ep + "' = " + show(e) + ": expected two different grains");
        const auto key = std::make_pair(index_t(std::min(a, b)), index_t(std::max(a, b)));
        for (const auto& o : s.bonds.list)
          if (o == key) fail(c, &e, "'" + ep + "' = " + show(e) + ": the pair is bonded twice");
        s.bonds.list.push_back(key);
      }
    }
    if (!s.bonds.present()) fail(c, bt, "'bonds' bonds nothing: give list = [[i, j], ...] and/or [[bonds.chains]]");
  }

  void read_servo(const Tbl& wt, WallSpec& w) {
    const toml::table* st = wt.table("servo");
    if (!st) wt.missing("servo", "a [walls.servo] table with target_stress and direction, for motion = \"servo\"");
    Tbl t{c, *st, wt.path + ".servo"};
    t.check_keys({"target_stress", "direction", "alpha", "max_speed", "length", "between"});
    if (auto v = t.num("target_stress")) {
      t.require("target_stress", *v >= 0, "a compressive stress >= 0 in Pa");
      w.servo.target_stress = *v;
    } else t.missing("target_stress", "the normal stress to hold, in Pa");
    if (auto d = t.vec2("direction", "[dx, dy], the direction the wall moves to push inwards")) {
      t.require("direction", d->norm() > 0, "a non-zero direction [dx, dy]");
      w.servo.direction = d->normalized();
    } else t.missing("direction", "[dx, dy], the direction the wall moves to push inwards");
    if (auto v = t.num("alpha")) {
      t.require("alpha", *v > 0 && *v <= 1, "a fraction in (0, 1] of the force error removed per step");
      w.servo.alpha = *v;
    }
    if (auto v = t.num("max_speed")) {
      t.require("max_speed", *v >= 0, "a speed >= 0 in m/s (0 holds the wall still)");
      w.servo.max_speed = *v;
    }
    if (auto v = t.num("length")) {
      t.require("length", *v >= 0, "a loaded length >= 0 in metres (0: the segment length)");
      w.servo.length = *v;
    }
    if (const toml::array* b = t.array("between")) {
      if (b->size() != 2 || !(*b)[0].is_string() || !(*b)[1].is_string())
        t.bad("between", "the names of two walls, [\"left\", \"right\"]");
      w.servo.between = {*(*b)[0].value<std::string>(), *(*b)[1].value<std::string>()};
      if (w.servo.length > 0) t.bad("between", "no 'between' when 'length' is given (use one of them)");
    }
  }

  void read_walls() {
    const toml::array* a = Tbl{c, root, ""}.array("walls");
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "walls");
      Tbl t{c, et, element_path("walls", et, i, true)};
      std::vector<std::string> keys = {"name", "a", "b", "material", "motion", "velocity", "pivot",
                                       "omega", "servo"};
      keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
      t.check_keys(keys);
      WallSpec w;
      if (auto n = t.str("name")) w.name = *n;
      else t.missing("name", "the wall's name, used by probes, stages and servo.between");
      check_unique_name(t, "wall", w.name, names_of(s.walls));
      if (auto p = t.vec2("a", "[x, y] in metres")) w.a = *p;
      else t.missing("a", "first end point [x, y] in metres");
      if (auto p = t.vec2("b", "[x, y] in metres")) w.b = *p;
      else t.missing("b", "second end point [x, y] in metres");
      if (!((w.b - w.a).norm() > 0)) t.bad("b", "an end point different from a = [" +
                                                fmt_double(w.a.x()) + ", " + fmt_double(w.a.y()) +
                                                "] (a wall segment of non-zero length)");
      if (auto m = t.str("material")) w.contact = material_ref(t, "material", *m)->contact;
      else if (!t.has("kn"))
        t.missing("kn", "normal stiffness in N/m per m, or material = \"name\" to copy a material's contact keys");
      read_contact(t, w.contact);
      check_contact(c, &et, t.path, w.contact);

      if (auto m = read_enum(t, "motion", motion_names)) w.motion = *m;
      const std::string mname = motion_names.name(w.motion);
      auto only_for = [&](const std::string& k, WallMotionKind kind) {
        if (t.has(k) && w.motion != kind)
          t.bad(k, "no '" + k + "' unless motion = \"" + motion_names.name(kind) + "\" (this wall is \"" +
                       mname + "\")");
      };
      // The initial motion's own keys. `pivot` and `servo` may also be given on a wall that a
      // stage later turns (walls.<name>.omega) or puts under servo control (walls.<name>.motion).
      only_for("velocity", WallMotionKind::translate);
      only_for("omega", WallMotionKind::rotate);

      if (w.motion == WallMotionKind::translate) {
        const toml::array* v = t.array("velocity");
        if (!v) t.missing("velocity", "[vx, vy] in m/s, or [[t_start, vx, vy], ...] for a schedule");
        if (v->size() == 2 && (*v)[0].is_number()) {
          w.velocity.push_back({0.0, *t.vec2("velocity", "[vx, vy] in m/s")});
        } else {
          const std::string expected = "[vx, vy] in m/s, or [[t_start, vx, vy], ...] with t_start >= 0 increasing";
          if (v->empty()) t.bad("velocity", expected);
          for (std::size_t k = 0; k < v->size(); ++k) {
            const toml::array* piece = (*v)[k].as_array();
            if (!piece || piece->size() != 3 || !(*piece)[0].is_number() || !(*piece)[1].is_number() ||
                !(*piece)[2].is_number())
              t.bad("velocity", expected);
            VelocityPiece p;
            p.t_start = *(*piece)[0].value<double>();
            p.velocity = Vec2(*(*piece)[1].value<double>(), *(*piece)[2].value<double>());
            if (p.t_start < 0 || (!w.velocity.empty() && !(p.t_start > w.velocity.back().t_start)))
              t.bad("velocity", expected);
            w.velocity.push_back(p);
          }
        }
      }
      w.pivot = 0.5 * (w.a + w.b);  // default: the middle of the segment
      if (auto p = t.vec2("pivot", "[x, y] in metres")) w.pivot = *p;
      if (auto o = t.num("omega")) w.omega = *o;
      if (w.motion == WallMotionKind::servo || t.has("servo")) read_servo(t, w);
      s.walls.push_back(w);
    }
    // servo.between names walls that may come later in the file.
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
      const WallSpec& w = s.walls[i];
      if (w.servo.between.empty()) continue;
      const toml::table& et = *(*a)[i].as_table();
      Tbl t{c, *et.get("servo")->as_table(), "walls." + w.name + ".servo"};
      for (const auto& other : w.servo.between) {
        if (other == w.name) t.bad("between", "two walls other than this one");
        if (!find_named(s.walls, other))
          t.bad("between", "the names of two walls (" + join(names_of(s.walls)) + ")" +
                               hint(other, names_of(s.walls)));
      }
      if (w.servo.between[0] == w.servo.between[1]) t.bad("between", "two different walls");
    }
  }

  index_t wall_index_ref(const Tbl& t, const std::string& k, const std::string& name,
                         const toml::node* at) const {
    for (std::size_t w = 0; w < s.walls.size(); ++w)
      if (s.walls[w].name == name) return static_cast<index_t>(w);
    const auto all = names_of(s.walls);
    fail(c, at, "key '" + t.kp(k) + "' names wall '" + name + "': expected the name of a wall (" +
                    (all.empty() ? std::string("none is defined") : join(all)) + ")" + hint(name, all));
  }

  void read_neighbour() {
    const toml::table* nt = Tbl{c, root, ""}.table("neighbour");
    if (!nt) return;
    Tbl t{c, *nt, "neighbour"};
    t.check_keys({"method", "skin", "contacts"});
    if (auto m = read_enum(t, "method", neighbour_names)) s.neighbour = *m;
    if (auto v = t.num("skin")) {
      t.require("skin", *v >= 0, "a Verlet skin >= 0 in metres (0: 0.1 x the smallest radius)");
      s.skin = *v;
    }
    // Grain-wall contacts are always tested (every grain against every wall, see
    // world/neighbour_update.cpp); `listed` only restricts the grain-grain pairs, and may
    // list none (a single grain on walls).
    const toml::array* a = t.array("contacts");
    if (!a) return;
    if (s.neighbour != NeighbourKind::listed)
      t.bad("contacts", "no 'contacts' unless method = \"listed\"");
    for (std::size_t k = 0; k < a->size(); ++k) {
      const toml::node& e = (*a)[k];
      const toml::array* p = e.as_array();
      if (p && p->size() == 2 && (*p)[0].is_integer() && (*p)[1].is_string())
        fail(c, &e, "key 'neighbour.contacts' pair " + show(e) +
                        ": grain-wall contacts are always tested (every grain against every wall); "
                        "list grain pairs [i, j] only");
      if (!p || p->size() != 2 || !(*p)[0].is_integer() || !(*p)[1].is_integer())
        fail(c, &e, "key 'neighbour.contacts' pair " + show(e) + ": expected a pair [i, j] of grain indices");
      const long long i = *(*p)[0].value<long long>(), j = *(*p)[1].value<long long>();
      check_grain_index(t, "contacts", i, &e);
      check_grain_index(t, "contacts", j, &e);
      if (i == j) fail(c, &e, "key 'neighbour.contacts' pair " + show(e) + ": expected two different grains");
      s.listed_contacts.emplace_back(static_cast<index_t>(i), static_cast<index_t>(j));
    }
  }

  void read_time_step() {
    const toml::table* tt = Tbl{c, root, ""}.table("time_step");
    if (!tt) return;
    Tbl t{c, *tt, "time_step"};
    t.check_keys({"dt", "eps", "force"});
    if (t.has("dt") && t.has("eps")) t.bad("eps", "only one of dt and eps");
    if (auto v = t.num("dt")) {
      t.require("dt", *v > 0, "a positive time step in seconds");
      s.time_step.dt = *v;
    }
    if (auto v = t.num("eps")) {
      t.require("eps", *v > 0, "a positive fraction eps, dt = eps sqrt(m_min / kn)");
      s.time_step.eps = *v;
    }
    if (auto b = t.boolean("force")) s.time_step.force = *b;
  }

  void read_output() {
    const toml::table* ot = Tbl{c, root, ""}.table("output");
    if (!ot) return;
    Tbl t{c, *ot, "output"};
    t.check_keys({"file", "every", "snapshot_every", "checkpoint_every"});
    if (auto f = t.str("file")) {
      t.require("file", !f->empty(), "the path of the output file");
      s.output.file = *f;
    }
    auto interval = [&](const std::string& k, double& out, const std::string& zero) {
      if (auto v = t.num(k)) {
        t.require(k, *v >= 0, "an interval >= 0 in seconds (0: " + zero + ")");
        out = *v;
      }
    };
    interval("every", s.output.every, "every step");
    interval("snapshot_every", s.output.snapshot_every, "first and last only");
    interval("checkpoint_every", s.output.checkpoint_every, "none");
  }

  // --- stages ---------------------------------------------------------------------------

  void check_quantity(const Tbl& t, const std::string& k, const std::string& q) const {
    const std::string expected =
        "one of time, kinetic_energy, contacts, walls.<name>.angle|position_x|position_y|force_n|stress, "
        "grains.<i>.x|y|vx|vy";
    if (q == "time" || q == "kinetic_energy" || q == "contacts") return;
    const auto dot1 = q.find('.');
    const auto dot2 = dot1 == std::string::npos ? std::string::npos : q.find('.', dot1 + 1);
    if (dot2 == std::string::npos || q.find('.', dot2 + 1) != std::string::npos) {
      t.bad(k, expected + hint(q, {"time", "kinetic_energy", "contacts"}));
    }
    const std::string head = q.substr(0, dot1), mid = q.substr(dot1 + 1, dot2 - dot1 - 1),
                      tail = q.substr(dot2 + 1);
    if (head == "walls") {
      const std::vector<std::string> fields = {"angle", "position_x", "position_y", "force_n", "stress"};
      if (!find_named(s.walls, mid)) t.bad(k, "a wall name after 'walls.' (" + join(names_of(s.walls)) + ")" +
                                                  hint(mid, names_of(s.walls)));
      if (std::find(fields.begin(), fields.end(), tail) == fields.end())
        t.bad(k, "walls." + mid + ".<one of " + join(fields) + ">" + hint(tail, fields));
      return;
    }
    if (head == "grains") {
      const std::vector<std::string> fields = {"x", "y", "vx", "vy"};
      char* end = nullptr;
      const long long i = std::strtoll(mid.c_str(), &end, 10);
      if (mid.empty() || *end != '\0') t.bad(k, "a grain index after 'grains.', e.g. grains.0.y");
      if (i < 0 || (grain_count_known() && i >= grain_count()))
        t.bad(k, "a grain index from 0 to " + std::to_string(grain_count() - 1) + " after 'grains.'");
      if (std::find(fields.begin(), fields.end(), tail) == fields.end())
        t.bad(k, "grains." + mid + ".<one of " + join(fields) + ">" + hint(tail, fields));
      return;
    }
    t.bad(k, expected + hint(head, {"walls", "grains"}));
  }

  // Flattens a stage's `set` table: quoted dotted keys ("materials.sand.mu_s" = 0.5) and
  // nested tables (materials.sand.mu_s = 0.5 unquoted, which TOML turns into tables) both
  // give the same dotted path.
  void flatten_set(const toml::table& t, const std::string& prefix,
                   std::vector<std::pair<std::string, const toml::node*>>& out) const {
    for (auto&& [k, v] : t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (auto sub = v.as_table()) flatten_set(*sub, key, out);
      else out.emplace_back(key, &v);
    }
  }

  void read_stages() {
    Tbl top{c, root, ""};
    const toml::array* a = top.array("stages");
    const auto duration = top.num("duration");
    if (duration) top.require("duration", *duration >= 0, "a duration >= 0 in seconds");
    if (!a) {
      if (!duration)
        fail(c, &root, "no stage: give [[stages]] sections, or a top-level duration = <seconds> for one stage");
      StageSpec st;
      st.name = "main";
      st.end.duration = *duration;
      s.stages.push_back(st);
      return;
    }
    if (duration) top.bad("duration", "no top-level duration when [[stages]] are given (each stage has its own)");
    if (a->empty()) fail(c, a, "'stages' is empty: give at least one [[stages]]");
    const auto settable = settable_keys(s);
    // Values in force while the stages run, to check combinations (mu_k <= mu_s) as they change.
    std::vector<MaterialSpec> mats = s.materials;
    std::vector<WallSpec> walls = s.walls;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "stages");
      Tbl t{c, et, element_path("stages", et, i, true)};
      t.check_keys({"name", "duration", "until", "set", "ramp"});
      StageSpec st;
      if (auto n = t.str("name")) st.name = *n;
      else st.name = "stage" + std::to_string(i + 1);
      check_unique_name(t, "stage", st.name, names_of(s.stages));
      if (t.has("duration") == t.has("until"))
        fail(c, &et, "'" + t.path + "' needs exactly one of duration = <seconds> and until = { quantity = .., below|above = .. }");
      if (auto d = t.num("duration")) {
        t.require("duration", *d >= 0, "a duration >= 0 in seconds");
        st.end.duration = *d;
      }
      if (const toml::table* ut = t.table("until")) {
        Tbl u{c, *ut, t.path + ".until"};
        u.check_keys({"quantity", "below", "above", "max_duration"});
        if (auto q = u.str("quantity")) {
          check_quantity(u, "quantity", *q);
          st.end.quantity = *q;
        } else u.missing("quantity", "what to watch, e.g. \"kinetic_energy\" or \"walls.plate.angle\"");
        if (u.has("below") == u.has("above"))
          fail(c, ut, "'" + u.path + "' needs exactly one of below = <value> and above = <value>");
        if (auto v = u.num("below")) { st.end.compare = Compare::below; st.end.value = *v; }
        if (auto v = u.num("above")) { st.end.compare = Compare::above; st.end.value = *v; }
        if (auto v = u.num("max_duration")) {
          u.require("max_duration", *v >= 0, "a duration >= 0 in seconds (0: no limit)");
          st.end.max_duration = *v;
        }
      }
      if (const toml::table* set = t.table("set")) {
        std::vector<std::pair<std::string, const toml::node*>> items;
        flatten_set(*set, "", items);
        for (const auto& [key, node] : items) {
          const std::string kp = t.path + ".set";
          auto bad_key = [&](const std::string& why) {
            fail(c, node, "stage set key '" + key + "' in '" + kp + "': " + why);
          };
          if (std::find(settable.begin(), settable.end(), key) == settable.end()) {
            const std::string why = why_not_settable(key);
            if (!why.empty()) bad_key(why);
            const std::string h = closest_key(key, settable);
            bad_key("not a key a stage can set" + (h.empty() ? std::string(" (see docs/scenes.md, stages)") : " (did you mean '" + h + "'?)"));
          }
          for (const auto& ch : st.changes)
            if (ch.key() == key) bad_key("given twice");
          SettingChange ch(key, {});  // what the key names, read once (scene/setting_target.hpp)
          const bool vector = is_vector_key(ch.target);
          const bool motion = ch.target.scope == SettingScope::wall && ch.target.field == "motion";
          if (motion) {
            // Stored as the WallMotionKind code (0 fixed, 1 translate, 2 rotate, 3 servo), the
            // encoding world/build_world.cpp (apply_change) reads.
            const auto word = node->value<std::string>();
            const auto kind = word ? motion_names.find(*word) : std::nullopt;
            if (!kind)
              bad_key("value " + show(*node) + ": expected one of " + join(motion_names.words()) +
                      (word ? hint(*word, motion_names.words()) : std::string()));
            ch.values = {static_cast<double>(static_cast<int>(*kind))};
          } else if (vector) {
            const toml::array* arr = node->as_array();
            if (!arr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
              bad_key("value " + show(*node) + ": expected an array of two numbers [x, y]");
            ch.values = {*(*arr)[0].value<double>(), *(*arr)[1].value<double>()};
          } else {
            if (!node->is_number()) bad_key("value " + show(*node) + ": expected a number, not " + type_name(*node));
            ch.values = {*node->value<double>()};
          }
          const std::string range = check_change(ch, mats, walls);
          if (!range.empty()) bad_key("value " + show(*node) + ": expected " + range);
          st.changes.push_back(ch);
        }
        if (const toml::array* ra = t.array("ramp")) {
          for (std::size_t k = 0; k < ra->size(); ++k) {
            const auto word = (*ra)[k].value<std::string>();
            const std::string what = "'" + t.path + ".ramp[" + std::to_string(k) + "]' = " + show((*ra)[k]);
            if (!word) fail(c, &(*ra)[k], what + ": expected the name of a gravity key of this stage's set");
            SettingChange* hit = nullptr;
            for (auto& ch : st.changes) if (ch.key() == *word) hit = &ch;
            std::vector<std::string> own;
            for (const auto& ch : st.changes) own.push_back(ch.key());
            if (!hit) fail(c, &(*ra)[k], what + ": expected a key of this stage's set (" + join(own) + ")" + hint(*word, own));
            const bool grav = hit->target.scope == SettingScope::gravity ||
                              (hit->target.scope == SettingScope::group && hit->target.field == "gravity");
            if (!grav) fail(c, &(*ra)[k], what + ": only gravity keys ramp (gravity, groups.<name>.gravity)");
            if (!(st.end.duration > 0))
              fail(c, &(*ra)[k], what + ": a ramp needs the stage's duration = <seconds> > 0 (it ramps over it)");
            hit->ramp = true;
          }
        }
        // Combinations after this stage's changes.
        for (const auto& m : mats)
          check_contact(c, set, "after the set of stage '" + st.name + "', materials." + m.name, m.contact);
        for (const auto& w : walls) {
          check_contact(c, set, "after the set of stage '" + st.name + "', walls." + w.name, w.contact);
          if (w.motion == WallMotionKind::servo && !(w.servo.direction.norm() > 0))
            fail(c, set, "after the set of stage '" + st.name + "', walls." + w.name +
                             ": motion = \"servo\" needs a servo direction: give [walls.servo] in the wall's table "
                             "or set walls." + w.name + ".servo.direction");
        }
      }
      if (t.has("ramp") && !t.table("set")) t.bad("ramp", "no ramp without a set = { ... } of this stage (it ramps keys of it)");
      s.stages.push_back(st);
    }
  }

  // The keys whose value is a vector [x, y].
  static bool is_vector_key(const SettingTarget& t) {
    return t.scope == SettingScope::gravity || (t.scope == SettingScope::group && t.field == "gravity") ||
           (t.scope == SettingScope::wall && (t.field == "velocity" || t.field == "servo.direction"));
  }

  // Why a well-formed key cannot be set by a stage, or "".
  std::string why_not_settable(const std::string& key) const {
    if (key.compare(0, 10, "materials.") == 0 && key.size() > 8 && key.compare(key.size() - 8, 8, ".density") == 0)
      return "the density cannot change during a run (it sets the grains' masses)";
    return "";
  }

  // Range of a stage change, applied to the running copies; returns what was expected or "".
  std::string check_change(SettingChange& ch, std::vector<MaterialSpec>& mats,
                           std::vector<WallSpec>& walls) const {
    const SettingTarget& t = ch.target;
    const double v = ch.values[0];
    auto contact = [&](ContactParams& p) -> std::string {
      if (!t.row) return "";  // settable_keys lets no other key through
      if (!t.row->in_range(v)) return t.row->expected;
      // A stage's mu_s alone does not move mu_k (unlike in a table): the combination is
      // checked after all of the stage's changes, so lowering both in one stage is fine.
      t.row->ref(p) = v;
      return "";
    };
    if (t.scope == SettingScope::material) {
      for (auto& m : mats)
        if (m.name == t.name) return contact(m.contact);
      return "";
    }
    if (t.scope != SettingScope::wall) return "";
    for (auto& w : walls) {
      if (w.name != t.name) continue;
      const std::string& f = t.field;
      if (t.row) return contact(w.contact);
      if (f == "motion") w.motion = static_cast<WallMotionKind>(static_cast<int>(v));
      if (f == "servo.target_stress") return v >= 0 ? "" : "a compressive stress >= 0 in Pa";
      if (f == "servo.alpha") return v > 0 && v <= 1 ? "" : "a fraction in (0, 1]";
      if (f == "servo.max_speed") return v >= 0 ? "" : "a speed >= 0 in m/s";
      if (f == "servo.length") return v >= 0 ? "" : "a loaded length >= 0 in metres";
      if (f == "servo.direction") {
        const double n = std::hypot(ch.values[0], ch.values[1]);
        if (!(n > 0)) return "a non-zero direction [dx, dy]";
        ch.values = {ch.values[0] / n, ch.values[1] / n};  // stored normalised, like the wall's own
        w.servo.direction = Vec2(ch.values[0], ch.values[1]);
      }
      return "";
    }
    return "";
  }

  // --- probes ---------------------------------------------------------------------------

  void read_probes() {
    const toml::array* a = Tbl{c, root, ""}.array("probes");
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& et = element_table(c, *a, i, "probes");
      Tbl t{c, et, element_path("probes", et, i, true)};
      t.check_keys({"name", "kind", "grain", "grains", "wall", "every"});
      ProbeSpec p;
      if (auto k = read_enum(t, "kind", probe_names)) p.kind = *k;
      else t.missing("kind", "one of " + join(probe_names.words()));
      const std::string kname = probe_names.name(p.kind);
      if (auto n = t.str("name")) p.name = *n;
      else p.name = kname + "_" + std::to_string(i);
      check_unique_name(t, "probe", p.name, names_of(s.probes));
      if (t.has("grain") && t.has("grains")) t.bad("grains", "one of grain = i and grains = [i, j], not both");
      if (auto g = t.integer("grain")) {
        check_grain_index(t, "grain", *g);
        p.grains.push_back(static_cast<index_t>(*g));
      }
      if (const toml::array* ga = t.array("grains")) {
        for (std::size_t k = 0; k < ga->size(); ++k) {
          if (!(*ga)[k].is_integer()) t.bad("grains", "an array of grain indices [i, j]");
          const long long g = *(*ga)[k].value<long long>();
          check_grain_index(t, "grains", g, &(*ga)[k]);
          p.grains.push_back(static_cast<index_t>(g));
        }
      }
      if (auto w = t.str("wall")) {
        wall_index_ref(t, "wall", *w, t.get("wall"));
        p.wall = *w;
      }
      if (auto e = t.num("every")) {
        t.require("every", *e >= 0, "a recording interval >= 0 in seconds (0: output.every)");
        p.every = *e;
      }
      const std::string gk = t.has("grains") ? "grains" : "grain";
      switch (p.kind) {
        case ProbeKind::grain:
          if (p.grains.size() != 1) {
            if (p.grains.empty()) t.missing("grain", "the index of the grain to record");
            t.bad(gk, "one grain index for kind = \"grain\"");
          }
          if (!p.wall.empty()) t.bad("wall", "no wall for kind = \"grain\"");
          break;
        case ProbeKind::contact:
          if (p.wall.empty()) {
            if (p.grains.size() != 2 || p.grains[0] == p.grains[1]) {
              if (p.grains.empty())
                t.missing("grains", "[i, j] for a grain-grain contact, or grain = i and wall = \"name\"");
              t.bad(gk, "two different grain indices [i, j], or one grain with wall = \"name\"");
            }
          } else if (p.grains.size() != 1) {
            if (p.grains.empty()) t.missing("grain", "the grain touching wall '" + p.wall + "'");
            t.bad(gk, "one grain index with wall = \"" + p.wall + "\"");
          }
          break;
        case ProbeKind::wall:
          if (p.wall.empty()) t.missing("wall", "the name of the wall to record");
          if (!p.grains.empty()) t.bad(gk, "no grain for kind = \"wall\"");
          break;
        case ProbeKind::energy:
        case ProbeKind::contacts:
          if (!p.grains.empty()) t.bad(gk, "no grain for kind = \"" + kname + "\"");
          if (!p.wall.empty()) t.bad("wall", "no wall for kind = \"" + kname + "\"");
          break;
      }
      s.probes.push_back(p);
    }
  }
};

// ---------------------------------------------------------------------------------------
// Overrides: "dotted.key=value" applied to the TOML tree before it is read.

const std::vector<std::string> named_arrays = {"materials", "groups", "walls", "stages", "probes"};

void register_origin(Ctx& c, const toml::node& n, const std::string& text) {
  c.origin[&n] = text;
  if (auto t = n.as_table())
    for (auto&& [k, v] : *t) register_origin(c, v, text);
  if (auto a = n.as_array())
    for (auto& e : *a) register_origin(c, e, text);
}

// TOML allows nan and inf; no scene key has a use for them, and each would pass a range
// check written as a comparison (nan < 0 is false), so they are refused by key path here.
void reject_non_finite(const toml::node& n, const std::string& path, const Ctx& c) {
  if (auto f = n.as_floating_point()) {
    if (!std::isfinite(f->get()))
      fail(c, &n, "key '" + path + "' = " + show(n) + ": expected a finite number (nan and inf are not allowed)");
    return;
  }
  if (auto t = n.as_table())
    for (auto&& [k, v] : *t) reject_non_finite(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), c);
  if (auto a = n.as_array())
    for (std::size_t i = 0; i < a->size(); ++i) reject_non_finite((*a)[i], path + "[" + std::to_string(i) + "]", c);
}

void apply_override(toml::table& root, const std::string& text, Ctx& c) {
  auto oops = [&](const std::string& why) -> void {
    throw InputError(c.source + ": override '" + text + "': " + why);
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) oops("expected key=value, e.g. materials.sand.mu_s=0.4");
  const std::string key = trim(text.substr(0, eq)), val = trim(text.substr(eq + 1));
  if (key.empty()) oops("expected key=value, the key is empty");
  if (val.empty()) oops("expected key=value, the value is empty");

  // The value as TOML (0.5, "text", [1, 2], true); a bare word that is not TOML is a string.
  toml::table vt;
  try {
    vt = toml::parse("v = " + val + "\n", std::string_view{"--set"});
  } catch (const toml::parse_error&) {
    vt = toml::table{};
    vt.insert("v", val);
  }
  toml::node& value = *vt.get("v");

  // the key's parts, split by the one interpreter of setting keys (scene/setting_target.hpp)
  const std::vector<std::string> seg = parse_setting_target(key, c.source + ": override '" + text + "'").path;

  toml::table* cur = &root;
  std::string walked;
  auto step_name = [&](const std::string& part) { walked += (walked.empty() ? "" : ".") + part; };
  for (std::size_t i = 0; i < seg.size(); ++i) {
    std::string part = seg[i];
    // "list[3]" -> "list" and element 3.
    std::optional<std::size_t> idx;
    if (const auto lb = part.find('['); lb != std::string::npos) {
      if (part.back() != ']' || lb == 0) oops("bad index in '" + part + "', expected name[index]");
      const std::string num = part.substr(lb + 1, part.size() - lb - 2);
      char* end = nullptr;
      const long long v = std::strtoll(num.c_str(), &end, 10);
      if (num.empty() || *end != '\0' || v < 0) oops("bad index in '" + part + "', expected name[index]");
      idx = static_cast<std::size_t>(v);
      part = part.substr(0, lb);
    }
    const bool last = i + 1 == seg.size();
    // A stage's set table: the rest of the path is one (dotted) key.
    const bool in_set = i >= 2 && seg[i - 1] == "set" &&
                        ((i == 3 && seg[0] == "stages") || (i == 2 && seg[0].compare(0, 7, "stages[") == 0));
    if (in_set) {
      std::string rest = seg[i];
      for (std::size_t k = i + 1; k < seg.size(); ++k) rest += "." + seg[k];
      auto [it, ins] = cur->insert_or_assign(rest, std::move(value));
      (void)ins;
      register_origin(c, it->second, text);
      return;
    }
    if (last && !idx) {
      if (cur == &root && std::find(named_arrays.begin(), named_arrays.end(), part) != named_arrays.end())
        oops("cannot replace all '" + part + "' at once; set one field, e.g. " + part + ".<name>.<key>=...");
      auto [it, ins] = cur->insert_or_assign(part, std::move(value));
      (void)ins;
      register_origin(c, it->second, text);
      // dt and eps exclude each other: the one given on the command line wins.
      if (walked == "time_step" && (part == "dt" || part == "eps")) cur->erase(part == "dt" ? "eps" : "dt");
      return;
    }
    toml::node* n = cur->get(part);
    step_name(seg[i]);
    if (idx) {
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) oops("'" + part + "' is not an array in the scene");
      if (*idx >= arr->size())
        oops("index " + std::to_string(*idx) + " is past the end of '" + part + "' (" +
             std::to_string(arr->size()) + " elements)");
      if (last) {
        auto it = arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*idx), std::move(value));
        register_origin(c, *it, text);
        return;
      }
      cur = (*arr)[*idx].as_table();
      if (!cur) oops("'" + walked + "' is not a table");
      continue;
    }
    if (cur == &root && std::find(named_arrays.begin(), named_arrays.end(), part) != named_arrays.end()) {
      // materials.<name>...: find the element by name.
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) oops("the scene has no [[" + part + "]]");
      const std::string& name = seg[i + 1];
      std::vector<std::string> names;
      toml::table* found = nullptr;
      for (auto& e : *arr) {
        if (auto et = e.as_table())
          if (auto nn = et->get("name"))
            if (auto sv = nn->value<std::string>()) {
              names.push_back(*sv);
              if (*sv == name) found = et;
            }
      }
      if (!found)
        oops("no " + part + " entry named '" + name + "'" +
             (names.empty() ? std::string() : " (names: " + join(names) + ")") + hint(name, names));
      ++i;
      step_name(name);
      if (i + 1 == seg.size()) oops("cannot replace a whole entry; set one field, e.g. " + key + ".<key>=...");
      cur = found;
      continue;
    }
    if (!n) {
      cur->insert(part, toml::table{});
      n = cur->get(part);
      c.origin[n] = text;  // so that a misspelt table name points at the override
    }
    cur = n->as_table();
    if (!cur) oops("'" + walked + "' is " + type_name(*n) + ", not a table");
  }
}

// ---------------------------------------------------------------------------------------
// flat_parameters: every leaf as text.

void flatten(const toml::node& n, const std::string& path, std::map<std::string, std::string>& out,
             bool root_level) {
  if (auto t = n.as_table()) {
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      const bool named = root_level && std::find(named_arrays.begin(), named_arrays.end(), key) != named_arrays.end();
      const std::string p = path.empty() ? key : path + "." + key;
      const toml::array* a = v.as_array();
      if (a && !a->empty() && a->is_array_of_tables()) {
        for (std::size_t i = 0; i < a->size(); ++i)
          flatten((*a)[i], element_path(p, *(*a)[i].as_table(), i, named), out, false);
      } else {
        flatten(v, p, out, false);
      }
    }
    return;
  }
  out[path] = show(n, false);
}

}  // namespace

// -----------------------------------------------------------------------------------------

TangentialLawKind tangential_law_from_name(const std::string& name) {
  if (auto e = tangential_names.find(name)) return *e;
  throw InputError("unknown tangential law '" + name + "': expected one of " + join(tangential_names.words()) +
                   hint(name, tangential_names.words()));
}
RollingLawKind rolling_law_from_name(const std::string& name) {
  if (auto e = rolling_names.find(name)) return *e;
  throw InputError("unknown rolling law '" + name + "': expected one of " + join(rolling_names.words()) +
                   hint(name, rolling_names.words()));
}
std::string to_string(NeighbourKind k) { return neighbour_names.name(k); }
std::string to_string(WallMotionKind k) { return motion_names.name(k); }
std::string to_string(ProbeKind k) { return probe_names.name(k); }

std::vector<std::string> settable_keys(const Scene& scene) {
  std::vector<std::string> out = {"gravity"};
  for (const auto& g : scene.groups) out.push_back("groups." + g.name + ".gravity");
  for (const auto& m : scene.materials)
    for (const auto& k : contact_param_keys()) out.push_back("materials." + m.name + "." + k);
  for (const auto& w : scene.walls) {
    for (const auto& k : contact_param_keys()) out.push_back("walls." + w.name + "." + k);
    // omega turns the wall about its pivot and velocity translates it, whatever its motion
    // was (world/build_world.cpp, apply_change); motion switches between the four kinds.
    for (const char* f : {"motion", "omega", "velocity"}) out.push_back("walls." + w.name + "." + f);
    for (const char* f : {"target_stress", "alpha", "max_speed", "length", "direction"})
      out.push_back("walls." + w.name + ".servo." + f);
  }
  return out;
}

Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  Ctx c;
  c.source = source_name;
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view{source_name});
  } catch (const toml::parse_error& e) {
    throw InputError(source_name + ": TOML syntax error at line " + std::to_string(e.source().begin.line) +
                     ", column " + std::to_string(e.source().begin.column) + ": " +
                     std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(root, o, c);
  reject_non_finite(root, "", c);

  Scene s;
  s.source_file = source_name;
  Reader r{c, s, root};
  r.read_top();
  r.read_model();
  r.read_materials();
  r.read_interactions();
  r.read_groups();
  r.read_grains();
  r.read_bonds();
  r.read_walls();
  r.read_neighbour();
  r.read_time_step();
  r.read_output();
  r.read_stages();
  r.read_probes();
  // Stages may set gravity; the scene's starting gravity stays the top-level key (or zero).
  flatten(root, "", s.flat_parameters, true);
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("cannot open scene file '" + path + "': no such file");
  if (fs::is_directory(path, ec)) throw InputError("cannot open scene file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open scene file '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path, overrides);
}

}  // namespace dem2d
