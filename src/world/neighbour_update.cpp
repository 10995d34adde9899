#include "world/neighbour_update.hpp"
#include "neighbour/all_pairs.hpp"
#include "world/bond_stage.hpp"
#include <algorithm>
#include <cmath>

namespace dem2d {

bool needs_rebuild(const World& w, double d2max) {
  if (w.method == NeighbourKind::listed) return false;
  const double dg = std::sqrt(d2max);
  if (2.0 * dg >= w.skin) return true;  // two grains approaching each other
  double dw = 0.0;
  for (std::size_t k = 0; k < w.walls.size(); ++k)
    dw = std::max({dw, (w.walls[k].a - w.wall_a_ref[k]).norm(), (w.walls[k].b - w.wall_b_ref[k]).norm()});
  return dg + dw >= w.skin;
}

namespace {

// Moves history from the old aligned arrays to the new ones by key (both sorted).
void carry_history(const std::vector<std::uint64_t>& old_keys, const std::vector<double>& old_ds,
                   const std::vector<std::uint64_t>& new_keys, std::vector<double>& new_ds) {
  std::size_t a = 0;
  for (std::size_t b = 0; b < new_keys.size(); ++b) {
    while (a < old_keys.size() && old_keys[a] < new_keys[b]) ++a;
    new_ds[b] = (a < old_keys.size() && old_keys[a] == new_keys[b]) ? old_ds[a] : 0.0;
  }
}

}  // namespace

void index_pairs(World& w) {
  w.by_grain.build(w.pairs, w.n_grains());
  w.cg.param.resize(w.pairs.size());
  for (std::size_t p = 0; p < w.pairs.size(); ++p)
    w.cg.param[p] = w.material[w.pairs.i[p]] * w.n_materials + w.material[w.pairs.j[p]];
}

void index_walls(World& w) {
  const std::size_t n = w.n_grains();
  w.wall_offset.assign(n + 1, 0);
  for (index_t k : w.wgrain) ++w.wall_offset[std::size_t(k) + 1];
  for (std::size_t k = 0; k < n; ++k) w.wall_offset[k + 1] += w.wall_offset[k];
}

void rebuild_pairs(World& w) {
  const PairLayout layout = w.pair_layout();
  const bool hist = layout.ds || layout.theta;  // some spring history to carry over
  const std::size_t n = w.n_grains();
  RebuildScratch& sc = w.rebuild_scratch;
  // the old list's keys and history (swapped out, not copied: each vector and its scratch
  // trade buffers, so both keep their storage)
  auto keys_of = [](std::vector<std::uint64_t>& keys, const auto& a, const auto& b) {
    resize_reusing(keys, a.size());
    for (std::size_t p = 0; p < a.size(); ++p) keys[p] = pair_key(a[p], b[p]);
  };
  // grain-grain (the old list matters only for its history)
  if (hist) {
    keys_of(sc.old_keys, w.pairs.i, w.pairs.j);
    sc.old_ds.swap(w.cg.ds);
    sc.old_theta.swap(w.cg.theta);
  }
  if (w.method == NeighbourKind::all_pairs) find_pairs_all(w.g, w.skin, w.pairs);
  else if (w.method == NeighbourKind::cell_grid) w.grid.find_pairs(w.g, w.skin, w.pairs);
  // listed: the scene's pairs stay as they are
  drop_bonded_pairs(w.bonds, w.pairs);  // a bond replaces the contact law (world/bonds.hpp)
  w.cg.resize(w.pairs.size(), layout);
  w.pairs_evaluated = false;
  if (hist) {
    keys_of(sc.keys, w.pairs.i, w.pairs.j);
    if (layout.ds) carry_history(sc.old_keys, sc.old_ds, sc.keys, w.cg.ds);
    if (layout.theta) carry_history(sc.old_keys, sc.old_theta, sc.keys, w.cg.theta);
  }
  index_pairs(w);

  // grain-wall: every grain within reach of a segment (the same scratch, now free)
  if (hist) {
    keys_of(sc.old_keys, w.wgrain, w.wwall);
    sc.old_wds.swap(w.cw.ds);
    sc.old_wtheta.swap(w.cw.theta);
  }
  w.wgrain.clear(); w.wwall.clear();
  const double reach_extra = (w.method == NeighbourKind::listed) ? 1e300 : w.skin;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 c(w.g.x[k], w.g.y[k]);
    for (std::size_t q = 0; q < w.walls.size(); ++q) {
      const Vec2 p = closest_on_segment(w.walls[q].a, w.walls[q].b, c);
      const double reach = w.g.r[k] + reach_extra;
      if ((p - c).squaredNorm() < reach * reach) {
        w.wgrain.push_back(index_t(k));
        w.wwall.push_back(index_t(q));
      }
    }
  }
  w.cw.resize(w.wgrain.size(), layout);
  index_walls(w);
  assign_reusing(w.wpx, w.wgrain.size(), 0.0); assign_reusing(w.wpy, w.wgrain.size(), 0.0);
  if (hist) {
    keys_of(sc.keys, w.wgrain, w.wwall);
    if (layout.ds) carry_history(sc.old_keys, sc.old_wds, sc.keys, w.cw.ds);
    if (layout.theta) carry_history(sc.old_keys, sc.old_wtheta, sc.keys, w.cw.theta);
  }
  w.x_ref = w.g.x; w.y_ref = w.g.y;
  w.wall_a_ref.resize(w.walls.size()); w.wall_b_ref.resize(w.walls.size());
  for (std::size_t q = 0; q < w.walls.size(); ++q) { w.wall_a_ref[q] = w.walls[q].a; w.wall_b_ref[q] = w.walls[q].b; }
  ++w.rebuilds;
}

}  // namespace dem2d
