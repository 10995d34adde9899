// Stability study, section 1: stiffness 10x, 100x and 1000x the thesis value with the step that
// follows it (thesis eq. 2.27); head-on collisions and a disk at rest on a plane.
#include "verification/stability/stability_support.hpp"
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace dem2d::verify {

using namespace stability_detail;

// 1. Stiffness 10x, 100x, 1000x the thesis value at the matching step.
StabilitySection stability_stiffness(const std::vector<double>& factors) {
  StabilitySection sec;
  sec.title = "1. Stiffness 10x, 100x, 1000x the thesis value";
  const double m = disk_mass(radius);
  const double zeta_pair = nu_n0 / (2 * std::sqrt(kn0 * 0.5 * m));
  const double zeta_wall = nu_n0 / (2 * std::sqrt(kn0 * m));
  sec.setup = fmt::format(
      "Disks of radius 1 mm (rho = 2600 kg/m^3, m = {:.4g} kg per m). kn = f x 1.2e7 and ks = f x 9.6e6 for f = 1 "
      "(thesis Table 3.2), 10, 100, 1000; the damping coefficients are scaled by sqrt(f) so the damping ratio stays "
      "the thesis one (zeta = {:.4f} disk-disk, {:.4f} disk-wall) and only the stiffness changes. The step follows "
      "the stiffness: dt = eps sqrt(m/kn) with eps = 0.02 (thesis eq. 2.27). Model: clipped linear spring-dashpot, "
      "visco-elastic friction (no tangential load arises in these head-on tests). (a) Head-on collision of two "
      "equal disks at 0.1 m/s: restitution against the clipped formula. (b) A disk released at rest just touching "
      "a horizontal wall under gravity 9.81 m/s^2, run for a fixed physical time of 20 ms: final overlap against "
      "mg/kn, and the cost of that fixed time.",
      m, zeta_pair, zeta_wall);
  double e_err_1 = std::numeric_limits<double>::quiet_NaN();
  long long steps_1 = 0;
  double cpu_1 = 0;
  for (double f : factors) {
    const double kn = kn0 * f, ks = ks0 * f, sf = std::sqrt(f);
    const ContactParams c = params(kn, nu_n0 * sf, ks, nu_s0 * sf);
    const double dt = eps0 * std::sqrt(m / kn);
    {  // (a) collision
      // the gap scales with sqrt(m/kn) too, so that the contact starts at the same phase of a
      // step: in units of sqrt(m/kn) the runs are then the same problem
      const Collision o = collide_pair(c, TangentialLawKind::visco_elastic, dt, false, 1e-6 / sf);
      StabilityRow row = collision_row(fmt::format("kn = {:.1e} ({:g}x), dt = {:.3g} s", kn, f, dt), o);
      row.reference_text = "clipped formula (S-P 2007 eq. 21)";
      if (std::isnan(e_err_1)) e_err_1 = row.error;
      // Expected: stable, and the same error at every stiffness (the problem in units of
      // sqrt(m/kn) is the same, dt and gap included; only the round-off of positions ~ r
      // against overlaps ~ 1/sqrt(kn) differs, ~1e-11 relative at 1000x, so 1e-6 is a safe
      // bound); the error itself is first order in dt, about C dt/t_c with dt/t_c = 1/111
      // here (normal_collision_restitution measures C <= 4): below 0.036.
      const bool same = std::fabs(row.error - e_err_1) <= 1e-6;
      row.outcome = o.run.caught ? "caught" : same ? "stable, error as at 1x" : "stable, error differs from 1x";
      row.as_expected = !o.run.caught && same && row.error < 0.036;
      sec.rows.push_back(row);
    }
    {  // (b) rest on a plane, fixed physical time
      Scene s = base_scene(c, rho);
      s.tangential = TangentialLawKind::visco_elastic;
      s.gravity = Vec2(0, -gravity);
      s.neighbour = NeighbourKind::all_pairs;
      s.time_step.dt = dt;
      s.grains.inline_grains = {grain(0, radius, radius, 0, 0.5 * gravity * dt)};
      s.walls.push_back(wall("floor", Vec2(-1, 0), Vec2(1, 0), c));
      const double T = 0.02;
      s.stages = {stage("settle", T)};
      double overlap = 0;
      const Run r = run_scene(s, [&](const World& w) { overlap = w.cw.delta.empty() ? 0.0 : w.cw.delta[0]; });
      const double ref = m * gravity / kn;
      StabilityRow row;
      row.case_name = "disk at rest on a plane";
      row.setting = fmt::format("kn = {:.1e} ({:g}x), dt = {:.3g} s, 20 ms", kn, f, dt);
      row.measured = "final overlap [m]";
      row.value = overlap;
      row.reference = ref;
      row.error = rel(overlap, ref);
      // The overlap is r - y with y ~ 1 mm: its round-off is ~ ulp(1 mm) = 2.2e-19 m, a
      // relative floor of 2.2e-19/(mg/kn) that grows with the stiffness (3e-8 at 1000x).
      // The transient has decayed by exp(-zeta w T) < e^-50 at every stiffness.
      const double floor = std::ldexp(1.0, -52) * radius / ref;
      row.reference_text = fmt::format("mg/kn (round-off floor {:.1e})", floor);
      fill_run(row, r);
      if (steps_1 == 0) { steps_1 = r.steps; cpu_1 = r.cpu_s; }
      const double step_ratio = double(r.steps) / double(steps_1);
      row.outcome = r.caught ? "caught"
                             : fmt::format("stable; steps x{:.3g}, CPU x{:.3g} of 1x ({:.0f} ns/step)", step_ratio,
                                           cpu_1 > 0 ? r.cpu_s / cpu_1 : 0.0, 1e9 * r.cpu_s / double(r.steps));
      // Expected: settles to mg/kn within 100 x the round-off floor; steps grow as sqrt(f)
      row.as_expected = !r.caught && row.error <= std::max(100 * floor, 1e-12) &&
                        std::fabs(step_ratio / std::sqrt(f) - 1.0) < 1e-3;
      sec.rows.push_back(row);
    }
  }
  sec.finding =
      "Stiffer contacts are as stable and as accurate as the thesis ones when the step follows eq. 2.27: the "
      "restitution error is the same at every stiffness (the problem is the same in units of sqrt(m/kn)), and the "
      "equilibrium overlap is reached to within the round-off of the position, whose relative size grows with the "
      "stiffness (the overlap shrinks as 1/kn while the position keeps its 16 digits). The price is the step count "
      "for a given physical time, which grows as sqrt(kn): 1000x the stiffness costs about 32x the steps.";
  return sec;
}

}  // namespace dem2d::verify
