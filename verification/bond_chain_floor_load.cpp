// bond_chain_floor_load: the flexible loading chain laid on a flat floor (thesis 5.5.2):
// n grains of radius r_c = 0.5 mm, bonded in a row (Table 5.2), under their own gravity g_c
// ramped from 0, on a fixed floor with the grains' contact law (Table 3.3). At rest the chain
// presses the floor with q_u = n pi r_c^2 rho g_c / (n 2 r_c) = pi r_c rho g_c / 2 (eq. 5.11-
// 5.12; 2.042 g_c for r_c = 0.5 mm, rho = 2600, eq. 5.13 rounds it to 2.041), and, the floor
// being flat, every grain carries its own weight: the bonds pass no vertical load along it.
#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

constexpr double rho = 2600, rc = 0.5e-3;

std::vector<Result> run_case(const Options& opt) {
  const int n = 40;
  const double gc = 15000;  // the at-rest load of the wall study: q_u = 30 kPa
  Scene s = base_scene(table_3_3(), rho);
  s.groups[0].name = "chain";
  s.neighbour = NeighbourKind::all_pairs;
  ChainSpec ch;
  ch.group = "chain";
  ch.n = n;
  ch.r = rc;
  ch.spacing = 2 * rc;
  ch.start = Vec2(rc, rc);
  s.bonds.chains = {ch};
  s.bonds.params = BondParams{};
  s.walls = {wall("floor", Vec2(-0.01, 0), Vec2(0.05, 0), table_3_3())};
  s.time_step.eps = 0.1 * opt.dt_factor;
  StageSpec ramp = stage("load", 0.02), hold = stage("hold", 0.01);
  ramp.changes = {SettingChange("groups.chain.gravity", {0.0, -gc}, true)};
  s.stages = {ramp, hold};
  double sum = 0, worst = 0;
  long long k = 0;
  const double m = rho * pi * rc * rc;
  double dt = 0;
  auto hook = [&](const World& w) {
    dt = w.dt;
    if (w.t < 0.02 + 0.005) return;  // the second half of the hold
    sum += w.walls[0].force.y();
    ++k;
    // each grain's floor force against its own weight
    for (std::size_t q = 0; q < w.wgrain.size(); ++q)
      worst = std::max(worst, std::abs(w.cw.fn[q] - m * gc) / (m * gc));
  };
  const double wall_s = run_in_memory(s, hook, opt.patch);
  // the wall's load is what the grains put on it, downward: -force.y over the chain's length
  const double q = -(sum / double(k)) / (n * 2 * rc);
  return {Result::compare("q_u_over_g_c", dt, q / gc, pi * rc * rho / 2, 1e-4, wall_s,
                          "eq. 5.12: pi r_c rho / 2 [kg/m^2]"),
          Result::compare("grain_floor_force_spread", dt, worst, 0.0, 1e-3, wall_s,
                          "max |Fn - m g_c| / (m g_c) over the grains", true)};
}

}  // namespace

Case case_bond_chain_floor_load() {
  return {"bond_chain_floor_load",
          "The flexible chain (40 grains of r_c = 0.5 mm, Table 5.2 bonds) on a flat floor under a ramped g_c: the "
          "uniform load q_u it puts on the floor, and the share of each grain.",
          "thesis eq. 5.11-5.13: q_u = pi r_c rho g_c / 2 = 2.042 g_c", run_case, {2, 1, 0.5}};
}

}  // namespace dem2d::verify
