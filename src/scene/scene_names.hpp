// The words a scene file uses for the enumerations (laws, neighbour search, wall motion, probe
// kinds, the same words as docs/scenes.md), and the reading of a key that holds one. Private to
// the scene reader.
#pragma once
#include "scene/toml_table.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dem2d::scene_detail {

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

extern const Names<TangentialLawKind> tangential_names;
extern const Names<RollingLawKind> rolling_names;
extern const Names<RollingLeverKind> lever_names;
extern const Names<NeighbourKind> neighbour_names;
extern const Names<WallMotionKind> motion_names;
extern const Names<ProbeKind> probe_names;

template <class E>
std::optional<E> read_enum(const Tbl& t, const std::string& k, const Names<E>& names) {
  const auto s = t.str(k);
  if (!s) return std::nullopt;
  if (auto e = names.find(*s)) return e;
  t.bad(k, "one of " + join(names.words()) + hint(*s, names.words()));
}

}  // namespace dem2d::scene_detail
