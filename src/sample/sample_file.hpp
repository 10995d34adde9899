// A prepared sample on disk: one HDF5 file laid out like a run output's snapshot, so that a
// scene reads it with `grains.file` (world/build_world.hpp read_grains_snapshot) and
// `dem2d plot` draws it like any run output, plus the recipe that remakes it.
//
//   /                      program, version, git_commit, file_kind = "sample", n_grains
//   /snapshots/000000/     x y r vx vy omega theta rot_accum fx fy torque group fn_sum,
//                          contacts/{i,j,fn,ft,nx,ny,px,py,delta,slip}, wall_a, wall_b (4 x 2)
//                          (as run/simulation.cpp write_snapshot), attributes time, step
//   /sample/walls          4 x 4: ax ay bx by of left, right, bottom, top
//   /sample/wall_force     4 x 2: the load each wall received at the final state [N/m]
//   /sample/diameters      drawn diameters, grain order [m]
//   /sample (attributes)   every recipe field under its recipe-file key (recipe_keys()),
//                          and the results: porosity, void_ratio, coordination,
//                          coordination_mech, ks_distance, sim_time, wall_s, steps, dt,
//                          unbalanced, rattlers, wall_stress (4), wall_max_speed (4),
//                          servo_alpha, box (xmin xmax ymin ymax)
// and an XDMF file beside it (same stem) for ParaView.
#pragma once
#include "sample/isotropic_compression.hpp"
#include <string>
#include <vector>

namespace dem2d::sample {

void save_sample(const std::string& path, const Prepared& p);
// Reads back what save_sample wrote (bit for bit). Throws InputError naming the file and
// what is missing when it is not a sample file.
Prepared load_sample(const std::string& path);

// The recipe keys, as in a recipe TOML file and as /sample attributes.
const std::vector<std::string>& recipe_keys();
// A recipe TOML file: flat `key = value` lines with the keys of recipe_keys(), over the
// defaults of `base`. An unknown key is an error naming the closest valid one.
Recipe read_recipe_toml(const std::string& path, const Recipe& base = Recipe{});
// The same from text (source names the file in messages).
Recipe parse_recipe_toml(const std::string& text, const std::string& source,
                         const Recipe& base = Recipe{});
// True when a and b agree in every recipe key (the fields a sample file stores): the same
// recipe remakes the same sample bit for bit.
bool same_recipe(const Recipe& a, const Recipe& b);
// Reads the recipe stored in a sample file's /sample attributes.
Recipe read_recipe_attributes(const std::string& path);

}  // namespace dem2d::sample
