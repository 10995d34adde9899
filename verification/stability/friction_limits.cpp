// Stability study, section 6: the friction limits mu = 0 (no tangential force, no spin, for every
// law) and mu_s = mu_k (stick-slip gives the visco-elastic bits).
#include "verification/stability/stability_support.hpp"
#include "world/build_world.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

using namespace stability_detail;

// 6. mu = 0 and mu_s = mu_k.
namespace {

// 30 disks (radius 0.5-0.95 mm) in a box, sliding and colliding under 100 g.
Scene friction_pile(TangentialLawKind law, double mu_s, double mu_k) {
  ContactParams c = table_3_3();
  c.tangential.mu_s = mu_s;
  c.tangential.mu_k = mu_k;
  Scene s = base_scene(c, rho);
  s.tangential = law;
  s.neighbour = NeighbourKind::all_pairs;
  s.gravity = Vec2(0, -100 * gravity);
  const int n = 30, cols = 6;
  const double d = 2.0e-3;
  for (int k = 0; k < n; ++k) {
    const int i = k % cols, j = k / cols;
    const double r = 0.5e-3 + 0.45e-3 * std::fmod(0.618034 * k, 1.0);  // deterministic polydispersity
    s.grains.inline_grains.push_back(grain(d * (i + 0.5) + 0.02e-3 * (j % 2), d * (j + 0.5), r, 0.1 * std::sin(1.7 * k),
                                           -0.05));
  }
  const double W = d * cols;
  s.walls.push_back(wall("bottom", Vec2(-1e-3, 0), Vec2(W + 1e-3, 0), c));
  s.walls.push_back(wall("left", Vec2(0, 0), Vec2(0, 3 * W), c));
  s.walls.push_back(wall("right", Vec2(W, 0), Vec2(W, 3 * W), c));
  s.stages = {stage("slide", 0.0)};
  return s;
}

struct PileRun {
  Run run;
  Grains last;  // the state at the end
  double max_ft = 0, max_spin = 0;
  long long contact_steps = 0, slip_steps = 0;
};

PileRun run_pile(Scene s, long long steps) {
  {
    const World w = build_world(s);
    s.stages[0].end.duration = double(steps) * w.dt;
  }
  PileRun o;
  o.run = run_scene(s, [&](const World& w) {
    for (std::size_t p = 0; p < w.pairs.size(); ++p)
      if (w.cg.normal_force(p) > 0) {
        ++o.contact_steps;
        o.slip_steps += w.cg.slip[p];
        o.max_ft = std::max(o.max_ft, std::fabs(w.cg.force[p].ft));
      }
    for (std::size_t p = 0; p < w.wgrain.size(); ++p)
      if (w.cw.fn[p] > 0) {
        ++o.contact_steps;
        o.slip_steps += w.cw.slip[p];
        o.max_ft = std::max(o.max_ft, std::fabs(w.cw.ft[p]));
      }
    for (std::size_t k = 0; k < w.n_grains(); ++k) o.max_spin = std::max(o.max_spin, std::fabs(w.g.omega[k]));
    o.last = w.g;
  });
  return o;
}

bool same_state(const Grains& a, const Grains& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.vx, b.vx) && same_bits(a.vy, b.vy) &&
         same_bits(a.omega, b.omega) && same_bits(a.theta, b.theta);
}

const char* law_name(TangentialLawKind k) {
  switch (k) {
    case TangentialLawKind::none: return "none";
    case TangentialLawKind::coulomb: return "coulomb";
    case TangentialLawKind::visco_plastic: return "visco_plastic";
    case TangentialLawKind::visco_elastic: return "visco_elastic";
    case TangentialLawKind::stick_slip: return "stick_slip";
  }
  return "?";
}

}  // namespace

StabilitySection stability_friction_limits(long long steps) {
  StabilitySection sec;
  sec.title = "6. Friction limits: mu = 0, and mu_s = mu_k";
  sec.setup = fmt::format(
      "30 disks (radius 0.5 to 0.95 mm) in a box 12 mm wide, thrown down at 0.05 m/s with lateral velocities up "
      "to 0.1 m/s under 100 x 9.81 m/s^2, so that they collide, slide on the floor and on each other; no initial "
      "spin; Table 3.3 parameters except the friction coefficients; dt = 0.02 sqrt(m_min/kn), {} steps. "
      "(a) mu_s = mu_k = 0 with each tangential law: the tangential force of every contact at every step must be "
      "exactly 0, so no grain ever spins. (b) mu_s = mu_k = 0.5: the stick-slip law must reduce to the "
      "visco-elastic one exactly (its drop to (2 mu_k - mu_s) Fn = mu Fn is the visco-elastic cap): the two runs "
      "must end with the same bits. A control run with mu_k = 0.4 must differ.",
      steps);
  for (TangentialLawKind law : {TangentialLawKind::coulomb, TangentialLawKind::visco_plastic,
                                TangentialLawKind::visco_elastic, TangentialLawKind::stick_slip}) {
    const PileRun o = run_pile(friction_pile(law, 0.0, 0.0), steps);
    StabilityRow row;
    row.case_name = "pile, frictionless";
    row.setting = fmt::format("{}, mu_s = mu_k = 0", law_name(law));
    row.measured = "max abs(Ft) over all contacts and steps [N]";
    row.value = o.max_ft;
    row.reference = 0.0;
    row.error = o.max_ft;
    row.value_text = fmt::format("{:g} ({} contact-steps); max abs(omega) = {:g}", o.max_ft, o.contact_steps, o.max_spin);
    row.reference_text = "exactly 0; no spin";
    fill_run(row, o.run);
    row.outcome = o.run.caught ? "caught" : (o.max_ft == 0 && o.max_spin == 0) ? "stable, Ft = 0 exactly" : "Ft != 0";
    row.as_expected = !o.run.caught && o.max_ft == 0.0 && o.max_spin == 0.0 && o.contact_steps > 1000;
    sec.rows.push_back(row);
  }
  for (double mu_k : {0.5, 0.4}) {
    const PileRun a = run_pile(friction_pile(TangentialLawKind::stick_slip, 0.5, mu_k), steps);
    const PileRun b = run_pile(friction_pile(TangentialLawKind::visco_elastic, 0.5, mu_k), steps);
    const bool same = same_state(a.last, b.last);
    StabilityRow row;
    row.case_name = "pile, stick-slip vs visco-elastic";
    row.setting = fmt::format("mu_s = 0.5, mu_k = {:g}", mu_k);
    row.measured = "final x, y, v, omega, theta (memcmp)";
    row.value_text = fmt::format("{}; slip contact-steps {} / {}", same ? "identical bits" : "bits differ", a.slip_steps,
                                 b.slip_steps);
    row.reference_text = mu_k == 0.5 ? "identical bits" : "differ (control)";
    row.wall_s = a.run.wall_s + b.run.wall_s;
    row.cpu_s = a.run.cpu_s + b.run.cpu_s;
    row.steps = a.run.steps + b.run.steps;
    row.dt = a.run.dt;
    row.outcome = (a.run.caught || b.run.caught) ? "caught" : same ? "same bits" : "bits differ";
    // meaningful only if contacts slipped (the cap was reached)
    row.as_expected = !a.run.caught && !b.run.caught && a.slip_steps > 0 && (mu_k == 0.5 ? same : !same);
    sec.rows.push_back(row);
  }
  sec.finding =
      "Without friction every law gives a tangential force of exactly zero (not merely small), so the grains never "
      "spin; with mu_s = mu_k the stick-slip law is the visco-elastic law to the last bit, slips included.";
  return sec;
}

}  // namespace dem2d::verify
