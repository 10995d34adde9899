// Scene file: the [[probes]] tables (what each kind records: a grain, a contact, a wall, the
// energy, the contact count).
#include "scene/scene_reader.hpp"
#include "scene/scene_names.hpp"

#include <string>

namespace dem2d::scene_detail {

void Reader::read_probes() {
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

}  // namespace dem2d::scene_detail
