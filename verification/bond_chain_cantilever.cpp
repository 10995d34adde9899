// bond_chain_cantilever: a straight chain of N + 1 bonded grains along x (thesis 5.5.2,
// Table 5.2), grain 0 clamped (translation and rotation locked), bent by a transverse load P
// on its last grain, or by its own weight. The load is ramped over many periods of the first
// bending mode, then held; the tip deflection is averaged over the hold.
// Reference, the discrete beam: bond k (grains k, k+1, bond point c_k = x_k + r) carries the
// shear V_k = sum_{m>k} F_m and the moment M_k = sum_{m>k} F_m (x_m - c_k) of the loads F_m
// beyond it. Its shear spring holds V_k, delta_s = V_k / K_Cs, and its bending spring M_k,
// phi_{k+1} = phi_k - M_k / K_Cr; the centres then follow y_{k+1} - y_k = r (phi_k + phi_{k+1})
// - V_k / K_Cs (delta_s = y_k - y_{k+1} + r (phi_k + phi_{k+1}), world/bond_stage.cpp).
// With K_Cr L = EI the continuous cantilever P l^3 / (3 EI) is its limit for long chains.
#include "verification/case_support.hpp"
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

constexpr double rho = 2600, r = 0.5e-3;

// Tip deflection of the discrete beam, loads F[m] (downward positive) on grains 1..N.
double discrete_tip(const BondParams& p, const std::vector<double>& F) {
  const std::size_t N = F.size() - 1;
  const double L = 2 * r;
  double phi = 0, y = 0;
  for (std::size_t k = 0; k < N; ++k) {
    double V = 0, M = 0;
    for (std::size_t m = k + 1; m <= N; ++m) {
      V += F[m];
      M += F[m] * (double(m) * L - (double(k) * L + r));
    }
    const double phi_next = phi - M / p.kr;
    y += r * (phi + phi_next) - V / p.ks;
    phi = phi_next;
  }
  return y;  // negative: downward
}

Result run_load(bool own_weight, double dt_factor, const ScenePatchPtr& patch) {
  const int N = 20;
  const double m = rho * pi * r * r;
  BondParams bp;  // Table 5.2, dashpots included
  Scene s = base_scene(table_3_3(), rho);
  s.neighbour = NeighbourKind::all_pairs;
  s.bonds.params = bp;
  GroupSpec clamp{"clamp", "m", true, true, true, std::nullopt, std::nullopt, std::nullopt};
  GroupSpec free{"free", "m", false, false, false, std::nullopt, std::nullopt, std::nullopt};
  GroupSpec tip = free;
  tip.name = "tip";
  s.groups = {clamp, free, tip};
  // loads of a tip deflection near 1 % of the length: geometric non-linearity near 1e-4
  const double P = 0.037, g = 2.0;
  std::vector<double> F(std::size_t(N) + 1, 0.0);
  for (int k = 0; k <= N; ++k) {
    GrainSpec gs = grain(2 * r * k, 0, r);
    gs.group = k == 0 ? "clamp" : (k == N && !own_weight) ? "tip" : "free";
    s.grains.inline_grains.push_back(gs);
    if (k > 0) {
      s.bonds.list.emplace_back(k - 1, k);
      F[std::size_t(k)] = own_weight ? m * g : (k == N ? P : 0.0);
    }
  }
  const double ref = discrete_tip(bp, F);
  // first bending mode of the continuous cantilever, (1.875)^2 sqrt(EI / (mu l^4))
  const double EI = bp.kr * 2 * r, mu = m / (2 * r), l = 2 * r * N;
  const double T1 = 2 * pi / (1.875 * 1.875 * std::sqrt(EI / (mu * l * l * l * l)));
  s.time_step.eps = 0.1 * dt_factor;
  StageSpec ramp = stage("load", 25 * T1), hold = stage("hold", 10 * T1);
  const std::string key = own_weight ? "groups.free.gravity" : "groups.tip.gravity";
  ramp.changes = {SettingChange(key, {0.0, own_weight ? -g : -P / m}, true)};
  s.stages = {ramp, hold};
  double sum = 0;
  long long n = 0;
  const double t_hold = 25 * T1;
  double dt = 0;
  auto hook = [&](const World& w) {
    dt = w.dt;
    if (w.t >= t_hold) { sum += w.g.y[std::size_t(N)]; ++n; }
  };
  const double wall = run_in_memory(s, hook, patch);
  // Tolerance 1e-3: the mean over the hold of what the ramp leaves ringing and the geometric
  // non-linearity at a 1 % deflection (1e-4); the two together were 1.4e-4 and 1.9e-4 at dt x 1.
  return Result::compare(own_weight ? "tip_deflection_own_weight" : "tip_deflection_end_load", dt,
                         n ? sum / double(n) : std::nan(""), ref, 1e-3, wall,
                         "discrete beam: shear V/K_Cs and bending M/K_Cr per bond");
}

std::vector<Result> run_case(const Options& opt) {
  return {run_load(false, opt.dt_factor, opt.patch), run_load(true, opt.dt_factor, opt.patch)};
}

}  // namespace

Case case_bond_chain_cantilever() {
  Case c{"bond_chain_cantilever",
         "A clamped straight chain of 21 bonded grains (Table 5.2) bent by an end load and by its own weight: the "
         "tip deflection against the discrete beam of shear and bending springs.",
         "thesis 5.5.2, Fig. 5.10; the discrete beam (statics of the bond springs), Euler-Bernoulli in the limit",
         run_case};
  c.sweep_factors = {2, 1, 0.5};
  return c;
}

}  // namespace dem2d::verify
