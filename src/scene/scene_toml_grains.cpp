// Scene file: the [[groups]], the [grains] (an inline list and/or a sample file) and the [bonds]
// tables, and the grain indices other parts name.
#include "scene/scene_reader.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace dem2d::scene_detail {

void Reader::check_grain_index(const Tbl& t, const std::string& k, long long i,
                               const toml::node* at) const {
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

void Reader::read_groups() {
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

std::string Reader::group_ref(const Tbl& t, const std::string& k, const std::string& name) const {
  if (find_named(s.groups, name)) return name;
  const auto all = names_of(s.groups);
  t.bad(k, "the name of a group (" + (all.empty() ? std::string("none is defined") : join(all)) +
               ")" + hint(name, all));
}

std::string Reader::default_group(const Tbl& t) const {
  if (s.groups.empty())
    fail(c, &t.t, "'" + t.path + "': there is no group for the grains: define [[materials]] (and [[groups]])");
  return s.groups.front().name;
}

void Reader::read_grains() {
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
void Reader::read_bonds() {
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

}  // namespace dem2d::scene_detail
