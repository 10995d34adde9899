// The retaining-wall tests (thesis 5.5-5.7, Fig. 5.7) on a prepared backfill: the sample of
// the isotropic compression (5 kPa, mu = 0) in the walls of its preparation, the top wall
// taken away; a smooth rigid wall on the left whose base is H_b above the floor (below it a
// fixed smooth segment), a fixed smooth far wall on the right, a fixed smooth floor, gravity
// on the backfill. The flexible chain (thesis Table 5.2: bonds of world/bonds.hpp) lies on top,
// as many grains of r_c = 0.5 mm as the width holds; friction on (Table 3.3, stick-slip and
// shifted-normal rolling resistance, as the oedometer study).
//   loading   g_c ramped from 0 to its target with the walls fixed (Fig. 5.11), then at rest
//             (the at-rest state, Figs. 5.12-5.14);
//   move      from the at-rest state, the wall translated at constant speed away from the
//             backfill (active) or into it (passive) (Figs. 5.15-5.19).
// Everything the report needs is recorded here; nothing is written to disk.
#pragma once
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "sample/isotropic_compression.hpp"
#include "world/world.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem2d::wall {

inline constexpr double chain_radius = 0.5e-3;  // r_c (thesis 5.5.2)
inline constexpr int n_layers = 5;              // thesis 5.6, Fig. 5.12

// q_u = pi r_c rho g_c / 2 (thesis eq. 5.12) [Pa]
double chain_load(double g_c, double rho = 2600.0, double r_c = chain_radius);

// Wall indices of the scene.
enum WallIndex { wall_moving = 0, wall_base = 1, wall_far = 2, wall_floor = 3 };

struct LoadSpec {
  double wall_base_height = 0.005;  // H_b [m] (thesis 5.5.1)
  double g_c = 15000.0;             // target chain gravity [m/s^2] (thesis 5.6: q_u = 30 kPa)
  double ramp_time = 0.3;           // [s] of g_c from 0 to its target (the thesis gives none)
  double gravity = 9.81;            // the backfill's own [m/s^2]
  double eps = 0.1;                 // dt = eps sqrt(m_min / kn) (thesis eq. 2.27)
  double record_every = 0.5e3;      // [Pa] of q_u between two rows of the ramp
  double unbalanced_tolerance = 1e-3;  // the rest at the target
  double max_rest_time = 2.0;       // [s]
};

// One row of the ramp. Stresses [Pa], compression positive.
struct LoadRow {
  double t, g_c, q_u;       // the chain's load q_u = 2.042 g_c (eq. 5.12)
  double sigma_h;           // moving wall: its normal force over H (thesis 5.7), mean since the last row
  double sigma_far;         // far wall, the same
  double k;                 // sigma_h / q_u
  double floor;             // floor force over the width
};

struct Layers {
  std::vector<double> pressure;  // n_layers values, bottom to top [Pa]
  double y0 = 0, y1 = 0;         // the layers span [y0, y1] [m]
};

// The at-rest state: the world (the move tests start from it) and what it shows.
struct AtRest {
  World world;
  double time = 0, unbalanced = 0;
  double sigma_h = 0, sigma_far = 0, k0 = 0, q_u = 0;
  Layers layers;                       // mean over the last observations of the rest
  std::vector<ContactRecord> contacts; // at the rest's end (force chains, Fig. 5.14b)
};

struct LoadResult {
  LoadSpec spec;
  std::size_t grains = 0, chain = 0;   // backfill grains, chain grains
  double dt = 0, d_mean = 0, density = 0;
  double xl = 0, xr = 0, yb = 0;       // the cell: wall line, far wall, floor [m]
  double h0 = 0;                       // H_0: the highest backfill grain's top above the floor, at rest
  double height = 0;                   // H = H_0 - H_b: the retained height [m]
  double solid_area = 0;               // V_S of the backfill [m^2 per m]
  std::vector<LoadRow> rows;
  AtRest rest;
  long long steps = 0;
  double wall_s = 0;
};

using Progress = std::function<void(const std::string&)>;

// The scene of the tests (walls, materials, groups, the chain), from the prepared sample.
Scene wall_scene(const sample::Prepared& smp, const LoadSpec& spec, std::size_t& chain_grains);

// patch: the study's reading and --set (study::Options::patch), here and in run_move.
LoadResult run_loading(const sample::Prepared& smp, const LoadSpec& spec, const ScenePatchPtr& patch,
                       const Progress& progress = nullptr);

struct MoveSpec {
  std::string name;       // "passive", "active_half_speed", ...
  bool passive = true;    // into the backfill (passive) or away from it (active)
  double speed = 5e-4;    // [m/s]
  double s_max = 0.05;    // end at S / H = s_max
  double record_every = 0.0005;  // rows every this much S / H
  std::vector<double> layer_at;  // S / H at which the layer profile is kept (Fig. 5.19)
};

struct MoveRow {
  double s, s_over_h;     // wall displacement [m], over H
  double sigma_h, k;      // mean over the steps since the previous row; K = sigma_h / q_u
  double h_max;           // the highest backfill grain's top above the floor [m]
  double e;               // void ratio, thesis 5.7b with H_T = (H_max + H_0) / 2
  double inertial;        // (speed / H) d_mean sqrt(rho / q_u)
  double kinetic;         // [J/m]
};

struct MoveResult {
  MoveSpec spec;
  std::vector<MoveRow> rows;
  std::vector<Layers> layers;     // at spec.layer_at (mean over +- record_every)
  Grains final;                   // rot_accum: rotation since the start of the move
  std::vector<Wall> walls;        // at the end
  std::vector<double> ux, uy;     // each grain's displacement since the start of the move [m]
  std::size_t backfill = 0;       // the first `backfill` grains are the backfill
  double reach = 0;               // farthest backfill grain moved by more than S/2 from the wall's start line [m]
  long long steps = 0;
  double wall_s = 0;
};

// Runs one move from the at-rest state of `load`.
MoveResult run_move(const sample::Prepared& smp, const LoadResult& load, const MoveSpec& spec,
                    const ScenePatchPtr& patch, const Progress& progress = nullptr);

// Lateral pressure on the moving wall in n_layers over [y0, y1] (thesis 5.6): its grain
// contacts' normal forces whose contact point lies in a layer, over the layer's thickness.
std::vector<double> wall_layer_pressures(const World& w, double y0, double y1);

}  // namespace dem2d::wall
