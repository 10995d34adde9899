// The simulated world: grains, walls, the pair lists with their per-contact arrays, and the
// clock. Plain data; the step (world/step.hpp) and the builder (world/build_world.hpp) act
// on it. Per-contact arrays are flat and aligned with the sorted pair lists, so the same input
// gives the same bits (docs/architecture.md).
#pragma once
#include "contact/contact_params.hpp"
#include "contact/law_kinds.hpp"
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "core/parallel.hpp"
#include "core/reuse.hpp"
#include "neighbour/cell_grid.hpp"
#include "neighbour/pair_list.hpp"
#include "scene/scene.hpp"  // NeighbourKind
#include "walls/wall.hpp"
#include "world/bonds.hpp"
#include <cstdint>
#include <vector>

namespace dem2d {

// What the pair loop reads of a grain, packed in one cache line: the loop visits grains in
// pair order, so one line per grain instead of six arrays (hot data apart from cold).
// Two records of four doubles, so the pair loop reads simd_width grains with wide loads and a
// transpose (core/simd.hpp, gather4).
struct alignas(64) HotGrain {
  double x, y, r, vx;       // position, radius, velocity at the integer step (eq. 2.20)
  double vy, w, pad0, pad1;
};

// What the gather reads of a grain pair: the contact force on i (on j it is the opposite),
// the tangential force Ft, and a fourth field q. One record per pair, read by both grains:
// the gather multiplies it by (1, 1, r_i, 1) for i and (-1, -1, r_j, s) for j, which gives
// exactly the products and sums of a record per side (each grain's torque is its own radius
// times Ft, eq. 2.14) from half the memory.
//   Without rolling resistance q is the normal force Fn (s = 1; the gather ignores its sum).
//   With rolling resistance q is the rolling torque on i, M_i, and s = -1, so the sum of the
//   last field is the grain's rolling torque (on j it is -M_i for a couple; with each grain's
//   own lever the j side reads its own torque from PairArrays::mj). Fn is then kept in
//   PairArrays::fn for the measurements.
struct PairForce {
  double fx, fy, ft, q;
};

// Which per-pair arrays a model keeps (the rest stay empty and cost nothing).
struct PairLayout {
  bool ds = false;     // tangential spring history (visco-elastic, stick-slip)
  bool fn = false;     // Fn apart from the record (models with rolling resistance)
  bool theta = false;  // rolling spring history (shifted-normal law)
  bool mj = false;     // torque on j apart from the record (shifted-normal law, own lever)
};

// What the step keeps of each grain pair, aligned with World::pairs, and nothing more: the
// force record the gather reads, the spring histories, the slip flag. The normal and the
// overlap are not stored: World::pair_state recomputes them from the packed grains
// (contact_geometry, the kernel's own operations), so a measurement sees the bits the laws saw.
struct PairArrays {
  std::vector<PairForce> force;
  std::vector<double> ds;                     // tangential spring history (empty if none)
  std::vector<double> fn;                     // rolling models only: the normal force
  std::vector<double> theta;                  // rolling spring history (empty if none)
  std::vector<double> mj;                     // own lever only: rolling torque on j
  // 1 when slipping. An int, not a byte: a byte store may alias anything, so in the pair
  // loop it made the compiler reload every captured pointer after it.
  std::vector<std::int32_t> slip;
  std::vector<std::int32_t> param;            // index into World::pair_params
  // force[p].q is M_i, not Fn, exactly when Fn has its own array (PairLayout::fn)
  bool rolling() const { return !fn.empty(); }
  double normal_force(std::size_t p) const { return rolling() ? fn[p] : force[p].q; }
  double torque_i(std::size_t p) const { return rolling() ? force[p].q : 0.0; }
  double torque_j(std::size_t p) const { return rolling() ? (mj.empty() ? -force[p].q : mj[p]) : 0.0; }
  // The storage is kept and grows with headroom (core/reuse.hpp): the pair count creeps up
  // from one rebuild to the next. Everything is zeroed; a rebuild then carries the spring
  // histories over (neighbour_update.cpp).
  void resize(std::size_t n, const PairLayout& l) {
    assign_reusing(force, n, PairForce{0, 0, 0, 0});
    assign_reusing(param, n, std::int32_t{0});
    assign_reusing(ds, l.ds ? n : 0, 0.0);
    assign_reusing(fn, l.fn ? n : 0, 0.0);
    assign_reusing(theta, l.theta ? n : 0, 0.0);
    assign_reusing(mj, l.mj ? n : 0, 0.0);
    assign_reusing(slip, n, std::int32_t{0});
  }
};

// Grain-wall contacts (few): every result kept, aligned with World::wgrain / wwall.
struct ContactArrays {
  std::vector<double> fn, ft, delta, nx, ny;  // force magnitudes, overlap, normal
  std::vector<double> fx, fy, ti;             // force on the grain, its torque
  std::vector<double> troll;                  // rolling torque on the grain (rolling models)
  std::vector<double> ds;                     // tangential spring history (empty if none)
  std::vector<double> theta;                  // rolling spring history (empty if none)
  std::vector<std::int32_t> slip;             // 1 when slipping
  void resize(std::size_t n, const PairLayout& l) {
    for (auto* v : {&fn, &ft, &delta, &nx, &ny, &fx, &fy, &ti}) assign_reusing(*v, n, 0.0);
    assign_reusing(troll, l.fn ? n : 0, 0.0);
    assign_reusing(ds, l.ds ? n : 0, 0.0);
    assign_reusing(theta, l.theta ? n : 0, 0.0);
    assign_reusing(slip, n, std::int32_t{0});
  }
};

// The scratch of a neighbour rebuild (cold), kept from one rebuild to the next so that it
// writes into pages the process already has (core/reuse.hpp).
struct RebuildScratch {
  std::vector<std::uint64_t> old_keys, keys;  // pair keys of the old and the new list
  std::vector<double> old_ds, old_wds;        // the old lists' tangential spring history (grain, wall)
  std::vector<double> old_theta, old_wtheta;  // the old lists' rolling spring history (grain, wall)
};

// A grain pair as the last contact stage saw it (cold: for measurements and checks).
struct PairState {
  double delta = 0, nx = 0, ny = 0;   // overlap (0 when apart), normal from i towards j (also when apart)
  double fn = 0, ft = 0, torque = 0;  // forces, rolling torque on i
  double torque_j = 0;                // rolling torque on j (-torque unless each grain has its own lever)
  bool slipping = false;
};

struct World {
  // grains and what they are made of
  Grains g;
  std::vector<index_t> material;          // per grain
  int n_materials = 1;
  std::vector<ContactParams> pair_params;  // [ma * n_materials + mb]
  std::vector<double> body_ax, body_ay;   // per-grain body acceleration; empty: no body force
  std::vector<double> ax, ay, alpha;      // accelerations of the last step (thesis eq. 2.20)
  std::vector<HotGrain> hot;              // packed copy for the pair loop, rewritten each step
  std::vector<Wall> walls;
  Bonds bonds;                            // bonded pairs (world/bonds.hpp); empty: no bond stage
  // Raised by whatever changes body_ax / body_ay during a run (a stage setting, a ramp): the
  // body forces then do work the potential energy does not account for (the energy guard).
  std::uint64_t body_force_version = 0;

  // neighbours
  NeighbourKind method = NeighbourKind::all_pairs;
  double skin = 0.0;
  PairList pairs;                 // grain-grain candidates, sorted
  GrainPairIndex by_grain;        // gather index of `pairs`
  PairArrays cg;                  // aligned with pairs
  bool pairs_evaluated = false;   // cg and hot hold the last contact stage (not since a rebuild)
  std::vector<index_t> wgrain, wwall;  // grain-wall candidates, sorted by (grain, wall)
  std::vector<std::uint32_t> wall_offset;  // grain k's wall candidates: [wall_offset[k], wall_offset[k + 1])
  ContactArrays cw;               // aligned with wgrain/wwall
  std::vector<double> wpx, wpy;   // contact points on walls
  std::vector<double> x_ref, y_ref;   // positions at the last rebuild (skin criterion)
  std::vector<Vec2> wall_a_ref, wall_b_ref;
  CellGrid grid;
  RebuildScratch rebuild_scratch;
  long long rebuilds = 0;
  TeamRanges team;                // the threads' grains in every stage of a step (core/parallel.hpp)

  // clock and checks
  double t = 0.0;
  long long step = 0;
  double dt = 0.0;
  double max_overlap_fraction = 0.5;
  Vec2 gravity = Vec2::Zero();

  // energy bookkeeping: the work of the walls is integrated, the dissipated work follows
  // from the balance.
  double work_walls = 0.0;

  // models in use (the step is instantiated for them once, world/model_dispatch.hpp)
  TangentialLawKind tangential = TangentialLawKind::visco_elastic;
  RollingLawKind rolling = RollingLawKind::none;
  RollingLeverKind rolling_lever = RollingLeverKind::harmonic;
  bool clip_normal = true;

  std::size_t n_grains() const { return g.size(); }
  const ContactParams& params(index_t a, index_t b) const {
    return pair_params[std::size_t(material[a]) * n_materials + material[b]];
  }
  bool has_history() const { return tangential == TangentialLawKind::visco_elastic ||
                                     tangential == TangentialLawKind::stick_slip; }
  bool has_rolling() const { return rolling != RollingLawKind::none; }
  bool has_rolling_history() const { return rolling == RollingLawKind::shifted_normal; }
  PairLayout pair_layout() const {
    return {has_history(), has_rolling(), has_rolling_history(),
            has_rolling_history() && rolling_lever == RollingLeverKind::own};
  }

  // Cold views for measurements, probes and snapshots.
  std::vector<ContactRecord> contact_records(bool include_walls = true) const;
  PairState pair_state(std::size_t p) const;  // grain pair p (zeros before any contact stage)
  PairState wall_state(std::size_t q) const;  // grain-wall pair q
  std::size_t count_contacts() const;       // grain-grain pairs with overlap > 0
  std::size_t count_wall_contacts() const;
  double kinetic_energy() const;            // at observer time (see world.cpp)
  double elastic_energy() const;
  double potential_energy() const;          // of the body forces: -sum m b.x
};

}  // namespace dem2d
