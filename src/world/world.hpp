// The simulated world: grains, walls, the pair lists with their per-contact arrays, and the
// clock. Plain data; the step (world/step.hpp) and the builder (world/build_world.hpp) act
// on it. Per-contact arrays are aligned with the sorted pair lists (brief, point 4).
#pragma once
#include "contact/contact_params.hpp"
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "core/parallel.hpp"
#include "core/reuse.hpp"
#include "neighbour/cell_grid.hpp"
#include "neighbour/pair_list.hpp"
#include "scene/scene.hpp"
#include "walls/wall.hpp"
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
// the tangential force Ft, and the normal force Fn (zeros where the grains are apart). One
// record per pair, read by both grains: the gather multiplies it by (1, 1, r_i, 1) for i and
// (-1, -1, r_j, 1) for j, which gives exactly the products and sums of a record per side (each
// grain's torque is its own radius times Ft, eq. 2.14) from half the memory. With rolling
// resistance the gather turns the last field into 1 where Fn > 0 before it sums, so the same
// sum counts each grain's loaded contacts z for the limiter, and the rolling pass reads Fn
// here too (no array of its own: 8 bytes a pair less to write and to read back).
struct PairForce {
  double fx, fy, ft, fn;
};

// What the rolling pass (stage 5) reads of a grain, written by the gather (stage 4) as one
// record of four doubles (two grains per cache line): radius, the spin predicted at the end of
// the step under every other torque, the number of loaded contacts z, and 1/I. The rolling
// laws act on the predicted relative spin only (rolling_params.hpp, stop_limit), so the spin
// at the integer step is not copied here.
struct alignas(32) RollGrain {
  double r, spin_pred, contacts, inv_i;
};

// What the step keeps of each grain pair, aligned with World::pairs, and nothing more: the
// force record the gather reads, the tangential spring history, the slip flag, and for
// rolling models the overlap the rolling pass reads and the torque it writes. The normal is
// not stored, nor the overlap without rolling: World::pair_state recomputes them from the
// packed grains (contact_geometry, the kernel's own operations), so a measurement sees the
// bits the laws saw.
struct PairArrays {
  std::vector<PairForce> force;
  std::vector<double> ds;                     // tangential spring history (empty if none)
  std::vector<double> delta;                  // rolling models only: read by the rolling pass
  std::vector<double> troll;                  // rolling models only: torque on i (on j: -troll)
  // 1 when slipping. An int, not a byte: a byte store may alias anything, so in the pair
  // loop it made the compiler reload every captured pointer after it.
  std::vector<std::int32_t> slip;
  std::vector<std::int32_t> param;            // index into World::pair_params
  double normal_force(std::size_t p) const { return force[p].fn; }
  // The storage is kept and grows with headroom (core/reuse.hpp): the pair count creeps up
  // from one rebuild to the next. Everything is zeroed; a rebuild then carries the spring
  // history over into `ds` (neighbour_update.cpp).
  void resize(std::size_t n, bool history, bool rolling) {
    assign_reusing(force, n, PairForce{0, 0, 0, 0});
    for (auto* v : {&delta, &troll}) assign_reusing(*v, rolling ? n : 0, 0.0);
    assign_reusing(param, n, std::int32_t{0});
    assign_reusing(ds, history ? n : 0, 0.0);
    assign_reusing(slip, n, std::int32_t{0});
  }
};

// Grain-wall contacts (few): every result kept, aligned with World::wgrain / wwall.
struct ContactArrays {
  std::vector<double> fn, ft, delta, nx, ny;  // force magnitudes, overlap, normal
  std::vector<double> fx, fy, ti;             // force on the grain, its torque
  std::vector<double> troll;                  // rolling torque on the grain
  std::vector<double> ds;                     // tangential spring history (empty if none)
  std::vector<std::int32_t> slip;             // 1 when slipping
  void resize(std::size_t n, bool history, bool rolling) {
    for (auto* v : {&fn, &ft, &delta, &nx, &ny, &fx, &fy, &ti}) assign_reusing(*v, n, 0.0);
    assign_reusing(troll, rolling ? n : 0, 0.0);
    assign_reusing(ds, history ? n : 0, 0.0);
    assign_reusing(slip, n, std::int32_t{0});
  }
};

// The scratch of a neighbour rebuild (cold), kept from one rebuild to the next so that it
// writes into pages the process already has (core/reuse.hpp).
struct RebuildScratch {
  std::vector<std::uint64_t> old_keys, keys;  // pair keys of the old and the new list
  std::vector<double> old_ds, old_wds;        // the old lists' spring history (grain, wall)
};

// A grain pair as the last contact stage saw it (cold: for measurements and checks).
struct PairState {
  double delta = 0, nx = 0, ny = 0;   // overlap (0 when apart), normal from i towards j (also when apart)
  double fn = 0, ft = 0, torque = 0;  // forces, rolling torque on i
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
  std::vector<RollGrain> roll;           // what the rolling pass reads of a grain (stage 4 writes it)
  std::vector<Wall> walls;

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

  // energy bookkeeping (issue 2 probes): work of walls and body forces is integrated,
  // the dissipated work follows from the balance.
  double work_walls = 0.0;

  // models in use (the step is instantiated for them once, world/model_dispatch.hpp)
  TangentialLawKind tangential = TangentialLawKind::visco_elastic;
  RollingLawKind rolling = RollingLawKind::none;
  bool clip_normal = true;

  std::size_t n_grains() const { return g.size(); }
  const ContactParams& params(index_t a, index_t b) const {
    return pair_params[std::size_t(material[a]) * n_materials + material[b]];
  }
  bool has_history() const { return tangential == TangentialLawKind::visco_elastic ||
                                     tangential == TangentialLawKind::stick_slip; }
  bool has_rolling() const { return rolling != RollingLawKind::none; }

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
