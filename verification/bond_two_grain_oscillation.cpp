// bond_two_grain_oscillation: two free grains joined by one bond of the flexible chain
// (thesis 5.5.2, Fig. 5.10, Table 5.2 stiffnesses, dashpots off), each of the pair's three
// modes started alone with zero momentum and zero angular momentum:
//   axial    grains moving apart along the bond:     w^2 = 2 K_Cn / m          (m* = m/2)
//   shear    vy = +-v, both spinning at 2 v / r:      w^2 = 6 K_Cs / m          (translation and
//            rotation of both grains load the shear spring, as the tangential contact's mode)
//   bending  spins +-w0:                              w^2 = 2 K_Cr / I,  I = m r^2 / 2
// The bonded pair starts touching (d0 = 2 r) and is pressed half of each axial period: the
// frequency holds only if the ordinary contact law stays out of the bonded pair.
#include "verification/case_support.hpp"
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

constexpr double rho = 2600, r = 0.5e-3;

// Mean period from the upward zero crossings of q(t), interpolated between steps.
struct Crossings {
  double prev_t = 0, prev_q = 0, first = -1, last = -1;
  int n = 0;
  bool started = false;
  void add(double t, double q) {
    if (started && prev_q < 0 && q >= 0) {
      const double tc = prev_t + (t - prev_t) * (-prev_q) / (q - prev_q);
      if (first < 0) first = tc;
      last = tc;
      ++n;
    }
    prev_t = t; prev_q = q; started = true;
  }
  double period() const { return n >= 2 ? (last - first) / double(n - 1) : std::nan(""); }
};

struct Mode { const char* name; double w; };

Result run_mode(int mode, double dt_factor, const ScenePatchPtr& patch) {
  const double m = rho * pi * r * r, I = 0.5 * m * r * r;
  BondParams bp;  // Table 5.2
  bp.nu_n = bp.nu_s = 0;
  const Mode modes[] = {{"axial", std::sqrt(2 * bp.kn / m)}, {"shear", std::sqrt(6 * bp.ks / m)},
                        {"bending", std::sqrt(2 * bp.kr / I)}};
  const Mode md = modes[mode];
  Scene s = base_scene(table_3_3(), rho);
  s.neighbour = NeighbourKind::all_pairs;
  s.bonds.params = bp;
  s.bonds.list = {{0, 1}};
  const double w_fast = std::max({modes[0].w, modes[1].w, modes[2].w});
  s.time_step.dt = dt_factor * (2 * pi / w_fast) / 200.0;  // 200 steps per period of the fastest mode
  const double v = 1e-4;  // amplitudes near 1e-9 m and 1e-5 rad: linear to round-off
  GrainSpec a = grain(-r, 0, r), b = grain(r, 0, r);
  if (mode == 0) { a.vx = -v / 2; b.vx = v / 2; }
  if (mode == 1) { a.vy = v; b.vy = -v; a.omega = b.omega = 2 * v / r; }
  if (mode == 2) { a.omega = v / r; b.omega = -v / r; }
  s.grains.inline_grains = {a, b};
  const double T = 2 * pi / md.w;
  s.stages = {stage("oscillate", 20.5 * T)};
  Crossings cr;
  auto hook = [&](const World& w) {
    double q = 0;
    if (mode == 0) q = w.g.x[1] - w.g.x[0] - 2 * r;  // stretch
    if (mode == 1) q = w.bonds.ds[0];
    if (mode == 2) q = w.g.theta[0] - w.g.theta[1];
    cr.add(w.t, q);
  };
  const double wall = run_in_memory(s, hook, patch);
  return Result::compare(fmt::format("period_{}", md.name), s.time_step.dt, cr.period(), T, 1e-3, wall,
                         mode == 0 ? "2 pi sqrt(m / (2 K_Cn))"
                                   : mode == 1 ? "2 pi sqrt(m / (6 K_Cs))" : "2 pi sqrt(I / (2 K_Cr))");
}

std::vector<Result> run_case(const Options& opt) {
  // Tolerance: the leapfrog's period error is (w dt)^2 / 24, 4e-5 at 200 steps per period;
  // 1e-3 leaves room for the ladder's coarsest step (4x: 7e-4).
  return {run_mode(0, opt.dt_factor, opt.patch), run_mode(1, opt.dt_factor, opt.patch), run_mode(2, opt.dt_factor, opt.patch)};
}

}  // namespace

Case case_bond_two_grain_oscillation() {
  return {"bond_two_grain_oscillation",
          "Two grains joined by one chain bond (Table 5.2 stiffnesses, no dashpots): the periods of the axial, "
          "shear and bending modes, each started alone.",
          "thesis 5.5.2, Fig. 5.10: w^2 = 2 K_Cn/m, 6 K_Cs/m (free rotation), 2 K_Cr/I",
          run_case};
}

}  // namespace dem2d::verify
