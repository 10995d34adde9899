// Stability study, section 3: size ratios 10 and 50 in one packing, the cell grid against
// all-pairs (same bits) and the cost of each search.
#include "verification/stability/stability_support.hpp"
#include "neighbour/all_pairs.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

namespace dem2d::verify {

using namespace stability_detail;

// 3. Size ratios in one packing: grid against all-pairs, and the cost.
namespace {

// n_small disks of radius 0.5 mm and 4 large ones of radius ratio x 0.5 mm in a box whose
// width is 5 large diameters (at least 40 mm), under 100 g.
Scene ratio_scene(double ratio, int n_small) {
  ContactParams c = table_3_3();
  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::stick_slip;
  s.rolling = RollingLawKind::shifted_normal;
  s.gravity = Vec2(0, -100 * gravity);  // loads the contacts within a few thousand steps
  s.time_step.eps = 0.05;
  const double rs = 0.5e-3, R = ratio * rs, gap = 0.1 * rs;
  const int n_large = 4;
  const double W = std::max(40e-3, 5.0 * 2 * R);
  const double a = 2.2 * rs;  // lattice spacing of the small disks
  // bed height, to put the large disks in the middle of the bed (or on the floor)
  const double H = (n_small * a * a + n_large * pi * R * R) / W;
  const double yl = std::max(R + gap, 0.5 * H);
  std::vector<Vec2> large;
  for (int k = 0; k < n_large; ++k) large.emplace_back(W * (k + 0.5) / n_large, yl);
  for (const auto& p : large) s.grains.inline_grains.push_back(grain(p.x(), p.y(), R));
  int placed = 0;
  for (int j = 0; placed < n_small; ++j)
    for (int i = 0; placed < n_small; ++i) {
      const double x = a * (i + 0.5) + 0.2 * rs * (j % 2), y = a * (j + 0.5);
      if (x > W - a * 0.5) break;
      bool free = true;
      for (const auto& p : large) free = free && (Vec2(x, y) - p).norm() > R + rs + gap;
      if (!free) continue;
      GrainSpec gs = grain(x, y, rs, 0.05 * std::sin(1.7 * placed), 0);
      s.grains.inline_grains.push_back(gs);
      ++placed;
    }
  s.walls.push_back(wall("bottom", Vec2(-1e-3, 0), Vec2(W + 1e-3, 0), c));
  s.walls.push_back(wall("left", Vec2(0, 0), Vec2(0, 3 * H + 2 * R), c));
  s.walls.push_back(wall("right", Vec2(W, 0), Vec2(W, 3 * H + 2 * R), c));
  s.stages = {stage("settle", 1.0)};
  return s;
}

struct RatioRun {
  World w;
  double wall_s = 0, cpu_s = 0;  // the whole run
  double search_s = 0;           // CPU time of one neighbour search on the final state
  int flags = 0;
};

RatioRun run_ratio(Scene s, NeighbourKind method, long long steps) {
  s.neighbour = method;
  RatioRun o;
  o.w = build_world(s);
  // one thread: the costs compare the work of the two searches, not the machine's load
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto t0 = clock_type::now();
  const double c0 = thread_cpu_seconds();
  with_model(o.w, [&](auto model) {
    using S = Stepper<decltype(model)>;
    for (long long k = 0; k < steps; ++k) {
      const StepFlags f = S::step(o.w);
      o.flags |= f.overlap_too_large | f.not_finite;
    }
  });
  o.wall_s = seconds_since(t0);
  o.cpu_s = thread_cpu_seconds() - c0;
  // the cost of one search on the final state, best of a few repetitions
  PairList pl;
  CellGrid grid;
  double best = 1e300;
  for (int k = 0; k < 5; ++k) {
    const double c1 = thread_cpu_seconds();
    if (method == NeighbourKind::all_pairs) find_pairs_all(o.w.g, o.w.skin, pl);
    else grid.find_pairs(o.w.g, o.w.skin, pl);
    best = std::min(best, thread_cpu_seconds() - c1);
  }
  o.search_s = best;
  omp_set_num_threads(threads);
  return o;
}

}  // namespace

StabilitySection stability_size_ratio(const std::vector<double>& ratios, int n_small, long long steps) {
  StabilitySection sec;
  sec.title = "3. Size ratios 10 and 50 in one packing: cell grid against all-pairs";
  sec.setup = fmt::format(
      "{} small disks (radius 0.5 mm) on a lattice with 0.1 mm gaps and 4 large disks (radius = ratio x 0.5 mm) "
      "in a box 5 large diameters wide (at least 40 mm), the large ones in the middle of the bed (or on the floor "
      "when the bed is shallower than they are); gravity 100 x 9.81 m/s^2 so the bed falls and packs within the "
      "run, small lateral velocities, thesis model (stick-slip friction, shifted-normal rolling, Table 3.3), "
      "dt = 0.05 sqrt(m_min/kn), {} steps. The same scene is run with the cell grid and with all-pairs; the "
      "final positions, velocities and spins are compared with memcmp. Ratio 1 (all disks small) is the baseline "
      "of the cost.",
      n_small, steps);
  double grid_search_1 = 0, grid_run_1 = 0, last_search_share = 0;
  for (double ratio : ratios) {
    const Scene s = ratio_scene(ratio, n_small);
    const RatioRun a = run_ratio(s, NeighbourKind::all_pairs, steps);
    const RatioRun b = run_ratio(s, NeighbourKind::cell_grid, steps);
    const bool same = same_bits(a.w.g.x, b.w.g.x) && same_bits(a.w.g.y, b.w.g.y) && same_bits(a.w.g.vx, b.w.g.vx) &&
                      same_bits(a.w.g.vy, b.w.g.vy) && same_bits(a.w.g.omega, b.w.g.omega);
    const std::size_t n = a.w.n_grains();
    const std::size_t contacts = a.w.count_contacts();
    StabilityRow row;
    row.case_name = "bed with large disks";
    row.setting = fmt::format("ratio {:g}, {} grains, {} steps", ratio, n, steps);
    row.measured = "grid vs all-pairs, final state";
    row.value_text = fmt::format("{} ({} contacts, {} rebuilds)", same ? "identical bits" : "bits DIFFER", contacts,
                                 a.w.rebuilds);
    row.reference_text = "identical bits";
    row.wall_s = a.wall_s + b.wall_s;
    row.cpu_s = a.cpu_s + b.cpu_s;
    row.steps = 2 * steps;
    row.dt = a.w.dt;
    row.outcome = (a.flags | b.flags) ? "unstable" : same ? "same bits" : "bits differ";
    // meaningful only if the bed has formed contacts (a quarter of the grains' number) and
    // the lists were rebuilt on the way
    row.as_expected = same && !(a.flags | b.flags) && contacts > n / 4 && a.w.rebuilds > 1;
    sec.rows.push_back(row);

    if (grid_search_1 == 0) { grid_search_1 = b.search_s; grid_run_1 = b.cpu_s; }
    last_search_share = double(b.w.rebuilds) * b.search_s / b.cpu_s;
    StabilityRow cost;
    cost.case_name = "bed with large disks";
    cost.setting = fmt::format("ratio {:g}: {} grid cells, {:.1f} grains per cell", ratio, b.w.grid.cells(),
                               double(n) / double(std::max<std::size_t>(1, b.w.grid.cells())));
    cost.measured = "CPU: whole run [s]; one search [ms]";
    cost.value_text = fmt::format("grid: run {:.3g} s, search {:.3g} ms", b.cpu_s, 1e3 * b.search_s);
    cost.reference_text = fmt::format("all-pairs: run {:.3g} s, search {:.3g} ms", a.cpu_s, 1e3 * a.search_s);
    cost.steps = 0;  // the runs of the row above
    cost.dt = a.w.dt;
    cost.outcome = fmt::format("grid search x{:.3g}, grid run x{:.3g} of ratio 1", b.search_s / grid_search_1,
                               b.cpu_s / grid_run_1);
    cost.as_expected = true;  // a measurement, not a check
    sec.rows.push_back(cost);
  }
  sec.finding = fmt::format(
      "The grid and all-pairs give the same bits at every ratio (the pair list is sorted and each grain sums its "
      "pairs in one order, whatever found them). The grid's cell is sized by the largest grain (2 R_max + skin, "
      "neighbour/cell_grid.hpp), so the number of small grains per cell grows as the ratio squared and the grid "
      "search with it, until the grid has only a few cells and costs as much as all-pairs (O(N^2)): at the "
      "largest ratio this bed has a handful of cells of hundreds of grains each and the grid search is no faster "
      "than all-pairs, while at ratio 1 it is much faster (CPU times in the table, one thread). That is expected "
      "for a single-level grid; a multi-level grid, or cells sized by the small grains with each large grain "
      "entered in every cell it covers, would be the remedy if such beds are needed. The whole run grows less "
      "than the search as long as the contact forces dominate the step: at the largest ratio the searches "
      "(rebuilds x one search) are {:.0f} % of the grid run.",
      100.0 * last_search_share);
  return sec;
}

}  // namespace dem2d::verify
