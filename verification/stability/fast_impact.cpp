// Stability study, section 4: a disk thrown at a wall fast enough to overlap past
// max_overlap_fraction, and just below it.
#include "verification/stability/stability_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

using namespace stability_detail;

// 4. Impacts that overlap past the set fraction of a radius.
StabilitySection stability_fast_impact() {
  StabilitySection sec;
  sec.title = "4. Impacts fast enough to overlap past max_overlap_fraction";
  const double m = disk_mass(radius);
  const double tau = std::sqrt(m / kn0);  // undamped overlap amplitude per unit speed
  sec.setup = fmt::format(
      "A disk of radius 1 mm thrown at a fixed vertical wall (no gravity), kn = 1.2e7, no damping, tangential law "
      "none, dt = 0.02 sqrt(m/kn) = {:.3g} s. The undamped maximum overlap is v0 sqrt(m/kn) (m* = m for a wall), "
      "so a speed v0 = f r / sqrt(m/kn) should reach f r; the engine stops a run when an overlap exceeds "
      "max_overlap_fraction = 0.5 of the radius. f = 0.3 and 0.48 (just below) must complete, f = 0.6 must be "
      "caught.",
      eps0 * tau);
  for (double f : {0.3, 0.48, 0.6}) {
    const double v0 = f * radius / tau;
    const ContactParams c = params(kn0, 0.0, ks0, 0.0);
    Scene s = base_scene(c, rho);
    s.tangential = TangentialLawKind::none;
    s.neighbour = NeighbourKind::all_pairs;
    s.time_step.eps = eps0;
    const double gap = 1e-6;
    s.grains.inline_grains = {grain(0, 0, radius, v0)};
    s.walls.push_back(wall("w", Vec2(radius + gap, -1), Vec2(radius + gap, 1), c));
    const double tc = pi * tau;
    s.stages = {stage("impact", gap / v0 + 1.5 * tc)};
    double dmax = 0, v_end = 0;
    const Run r = run_scene(s, [&](const World& w) {
      if (!w.cw.delta.empty()) dmax = std::max(dmax, w.cw.delta[0]);
      v_end = vel_x(w, 0);
    });
    StabilityRow row;
    row.case_name = "disk thrown at a wall";
    row.setting = fmt::format("v0 = {:.3g} m/s (f = {:g}), zeta = 0", v0, f);
    fill_run(row, r);
    if (f < 0.5) {
      row.measured = "max overlap / r";
      row.value = dmax / radius;
      row.reference = v0 * tau / radius;
      row.error = rel(dmax, v0 * tau);
      row.reference_text = fmt::format("v0 sqrt(m/kn)/r; rebound e = {:.6f} (expected 1)", -v_end / v0);
      // The sampled maximum misses the peak by at most (w dt)^2/8 = 5e-5 relative, and the
      // leapfrog's modified frequency shifts the amplitude by ~(w dt)^2/24: 2e-4 covers both.
      row.outcome = r.caught ? "caught (unexpected)" : "completes";
      row.as_expected = !r.caught && row.error < 2e-4;
    } else {
      row.measured = "run outcome";
      row.value_text = r.caught ? fmt::format("InstabilityError at step {}, grain {}", r.err_step, r.err_grain)
                                : fmt::format("completed, max overlap {:.3g} r", dmax / radius);
      row.reference_text = fmt::format("overlap would reach {:g} r > 0.5 r: caught", f);
      row.outcome = r.caught ? "caught" : "NOT caught";
      row.as_expected = r.caught;
    }
    sec.rows.push_back(row);
  }
  sec.finding =
      "Below the limit the peak overlap matches the undamped formula to the sampling error and the disk rebounds "
      "with e = 1; above it the run stops at the step where the overlap first exceeds half the radius, with a "
      "message that names the likely causes (impact too fast for the stiffness, wall too fast, dt too large).";
  return sec;
}

}  // namespace dem2d::verify
