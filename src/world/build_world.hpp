// Builds a World from a Scene: materials to the pair-parameter table, groups to per-grain
// constraints and body forces, walls, neighbour strategy, time step.
#pragma once
#include "scene/scene.hpp"
#include "world/time_step.hpp"
#include "world/world.hpp"

namespace dem2d {

struct BuildReport {
  TimeStepInfo time_step;
  std::string neighbour;  // which strategy was chosen
};

World build_world(const Scene& s, BuildReport* report = nullptr);

// A pair of materials takes its [[interactions]] entry, else mix_contact of the two materials
// (contact/contact_param_table.hpp).

// Applies one stage setting change to a live world (keys as in docs/scenes.md).
void apply_change(World& w, const Scene& s, const SettingChange& c);

// Reads grains (x, y, r, and velocities if present) from an HDF5 sample or output file.
void read_grains_snapshot(const std::string& file, int index, std::vector<GrainSpec>& out,
                          const std::string& group);

}  // namespace dem2d
