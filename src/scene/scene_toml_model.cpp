// Scene file: the top-level keys (title, gravity, max_overlap_fraction) and the [model],
// [neighbour] and [time_step] tables.
#include "scene/scene_reader.hpp"
#include "scene/scene_names.hpp"

#include <string>

namespace dem2d::scene_detail {

void Reader::read_top() {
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

void Reader::read_model() {
  const toml::table* mt = Tbl{c, root, ""}.table("model");
  if (!mt) return;
  Tbl t{c, *mt, "model"};
  t.check_keys({"tangential", "rolling", "rolling_lever", "clip_normal"});
  if (auto e = read_enum(t, "tangential", tangential_names)) s.tangential = *e;
  if (auto e = read_enum(t, "rolling", rolling_names)) s.rolling = *e;
  if (auto e = read_enum(t, "rolling_lever", lever_names)) s.rolling_lever = *e;
  if (auto b = t.boolean("clip_normal")) s.clip_normal = *b;
}

void Reader::read_neighbour() {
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

void Reader::read_time_step() {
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

}  // namespace dem2d::scene_detail
