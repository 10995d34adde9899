// Stability study, section 5: damping ratios above 1, the overdamped collision and the step
// limit heavy damping sets.
#include "verification/stability/stability_support.hpp"
#include "world/time_step.hpp"
#include <cmath>
#include <fmt/format.h>
#include <vector>

namespace dem2d::verify {

using namespace stability_detail;

// 5. Damping ratios above 1.
StabilitySection stability_heavy_damping() {
  StabilitySection sec;
  sec.title = "5. Damping ratios above 1";
  const double m = disk_mass(radius), ms = 0.5 * m;
  const double w_pair = std::sqrt(kn0 / ms);
  sec.setup =
      "Head-on collision of two equal disks (radius 1 mm) at 0.1 m/s, kn = 1.2e7, nu_n = 2 zeta sqrt(kn m/2) for "
      "zeta = 1.5, 3, 10, clipped normal force, tangential law none, dt = 0.02 sqrt(m/kn) (and 0.005 for zeta = 10, "
      "to show the error is first order): restitution against the overdamped branch of the clipped formula. Then "
      "the step limit with heavy damping, w = sqrt(2 kn/m): the central-difference limit (2/w)(sqrt(1 + zeta^2) - "
      "zeta) is 0.0998/w for zeta = 10; the engine's scheme, whose dashpot uses the velocity of eq. 2.20, is "
      "stable only to (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta) = 0.0500/w (world/time_step.cpp), which the engine "
      "reports as dt_crit. Runs of the pressed pair of section 2 (a persistent contact under body forces m x 9.81 "
      "m/s^2) at 0.9 and 1.1 x the scheme's limit and at 1.5 x the central-difference step, and of the collision "
      "at 1.5 x the central-difference step (time_step.force = true where above dt_crit).";
  for (double zeta : {1.5, 3.0, 10.0}) {
    const ContactParams c = params(kn0, 2 * zeta * std::sqrt(kn0 * ms), ks0, 0.0);
    for (double eps : zeta == 10.0 ? std::vector<double>{0.02, 0.005} : std::vector<double>{0.02}) {
      const double dt = eps * std::sqrt(m / kn0);
      const Collision o = collide_pair(c, TangentialLawKind::none, dt, false);
      StabilityRow row =
          collision_row(fmt::format("zeta = {:g}, dt = {:g} sqrt(m/kn) = {:.3g} s", zeta, eps, dt), o);
      // First order in dt: the dashpot sees the eq. 2.20 velocity, whose error is O(dt), and
      // dominates the contact when zeta > 1, so the relative error of e is about zeta w dt
      // (w = sqrt(2 kn/m), w dt = 0.028 at eps = 0.02): bound zeta w dt.
      const double bound = zeta * std::sqrt(kn0 / ms) * dt;
      row.reference_text = fmt::format("clipped formula, overdamped; error < zeta w dt = {:.3g}", bound);
      row.outcome = o.run.caught ? "caught" : "completes";
      row.as_expected = !o.run.caught && row.error < bound;
      sec.rows.push_back(row);
    }
  }
  const double zeta = 10.0;
  const ContactParams c = params(kn0, 2 * zeta * std::sqrt(kn0 * ms), ks0, 0.0);
  const double lim_cd = critical_step_oscillator(w_pair, zeta);
  const double lim_scheme = scheme_limit_wdt(zeta) / w_pair;  // = the engine's dt_crit here
  const double a_eq = m * gravity / kn0;
  for (double dt : {0.9 * lim_scheme, 1.1 * lim_scheme, 1.5 * lim_cd}) {
    const Pressed o = pressed_pair(c, TangentialLawKind::none, dt, dt > lim_scheme, 20000);
    StabilityRow row;
    row.case_name = "pressed pair";
    row.setting = fmt::format("zeta = 10, dt = {:.3g} s = {:.3g} x scheme limit (dt_crit) = {:.3g} x central difference",
                              dt, dt / lim_scheme, dt / lim_cd);
    row.measured = "final overlap [m]; max overlap";
    row.value = o.final_overlap;
    row.reference = a_eq;
    row.error = rel(o.final_overlap, a_eq);
    row.value_text = o.run.caught ? fmt::format("InstabilityError at step {}, grain {}", o.run.err_step, o.run.err_grain)
                                  : fmt::format("{:.6g}; max {:.3g}", o.final_overlap, o.max_overlap);
    const bool expect_stable = dt < lim_scheme;
    row.reference_text = expect_stable ? "m a/kn (settles)" : "m a/kn; unstable: caught, or bounded?";
    fill_run(row, o.run);
    const bool settled = row.error < 1e-6;  // round-off only (see section 2)
    row.outcome = o.run.caught ? "caught" : settled ? "stable, settles" : "runs, chatters (not caught)";
    row.as_expected = expect_stable ? (!o.run.caught && settled) : !settled;
    sec.rows.push_back(row);
  }
  {
    const Collision o = collide_pair(c, TangentialLawKind::none, 1.5 * lim_cd, true);
    StabilityRow row = collision_row(
        fmt::format("zeta = 10, dt = {:.3g} s = {:.3g} x scheme limit (dt_crit) = 1.5 x central difference",
                    1.5 * lim_cd, 1.5 * lim_cd / lim_scheme),
        o);
    row.reference_text = "clipped formula; unstable: caught, or bounded?";
    row.outcome = o.run.caught ? "caught" : fmt::format("completes, e off by {:.0f} %", 100 * row.error);
    row.as_expected = true;  // the question is what happens; either answer is reported
    sec.rows.push_back(row);
  }
  {
    const StabilityRow& coll = sec.rows.back();
    sec.finding = fmt::format(
        "Overdamped collisions complete and follow the overdamped branch of the clipped formula with an error of "
        "first order in dt, about zeta w dt. Heavy damping lowers the step limit as derived: the engine's limit, "
        "which world/time_step.cpp reports as dt_crit, is half the central-difference one for zeta >= 1 (0.91 x at "
        "the thesis zeta). Above it (time_step.force) a persistent contact chatters around its equilibrium, kept "
        "bounded by the clip (the force cannot pull); the rows say whether the energy guard stops it. A single "
        "collision far above (1.5 x the central-difference step) completes with e = {:.3g} instead of {:.3g}: it "
        "lasts fewer steps than two checks of the guard, so its energy gain is not reported. With the default eps "
        "= 0.02 the scheme is stable up to zeta ~ 17 (disk-disk).",
        coll.value, coll.reference);
  }
  return sec;
}

}  // namespace dem2d::verify
