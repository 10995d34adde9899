// The words of the enumerations (scene_names.hpp), and the public parsing and naming of them
// (scene_toml.hpp).
#include "scene/scene_names.hpp"
#include "scene/scene_toml.hpp"

namespace dem2d {

namespace scene_detail {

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

}  // namespace scene_detail

using namespace scene_detail;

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

}  // namespace dem2d
