// Stability study, section 2: a step above the critical one, and just below it (a pile, the
// pressed pair with and without damping, the pair with friction turning on its spins).
#include "verification/stability/stability_support.hpp"
#include "world/build_world.hpp"
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace dem2d::verify {

using namespace stability_detail;

namespace {

// 100 disks of radius 1 mm on a square lattice (gaps 0.05 mm) in a box 20.5 mm wide, under
// gravity 9.81 m/s^2, small lateral velocities, Table 3.3 parameters.
Scene pile100(TangentialLawKind law) {
  const ContactParams c = table_3_3();
  Scene s = base_scene(c, rho);
  s.tangential = law;
  s.gravity = Vec2(0, -gravity);
  const int n = 100, cols = 10;
  const double d = 2.05e-3;
  for (int k = 0; k < n; ++k)
    s.grains.inline_grains.push_back(
        grain(d * (k % cols + 0.5) + 0.02e-3 * ((k / cols) % 2), d * (k / cols + 0.5), radius, 0.01 * std::sin(1.7 * k), 0));
  const double W = d * cols;
  s.walls = {wall("bottom", Vec2(-1e-3, 0), Vec2(W + 1e-3, 0), c), wall("left", Vec2(0, 0), Vec2(0, 3 * W), c),
             wall("right", Vec2(W, 0), Vec2(W, 3 * W), c)};
  s.stages = {stage("fall", 0.0)};
  return s;
}

struct PileOutcome {
  Run run;
  std::size_t contacts = 0;
  double kinetic = 0;
};
PileOutcome run_pile100(TangentialLawKind law, double factor, long long n_steps) {
  Scene s = pile100(law);
  BuildReport rep;
  build_world(s, &rep);
  const double dt = factor * rep.time_step.dt_critical;
  s.time_step.dt = dt;
  s.time_step.force = factor > 1.0;
  s.stages[0].end.duration = double(n_steps) * dt;
  PileOutcome o;
  o.run = run_scene(s, [&](const World& w) {
    if (w.step % 100 == 0 || w.step >= n_steps) {
      o.contacts = w.count_contacts() + w.count_wall_contacts();
      o.kinetic = w.kinetic_energy();
    }
  });
  return o;
}

}  // namespace

// 2. A step above the critical one, and just below it.
StabilitySection stability_step_above_critical() {
  StabilitySection sec;
  sec.title = "2. A step above the critical one (and just below)";
  const double m = disk_mass(radius);
  sec.setup =
      "Three scenes. (i) A pile: 100 disks of radius 1 mm dropped from a square lattice (gaps 0.05 mm) into a box "
      "20.5 mm wide under 9.81 m/s^2, Table 3.3 parameters. (ii) A pressed pair: two disks of radius 1 mm pushed "
      "against each other by opposite body forces m x 9.81 m/s^2 (each disk has its own group gravity pointing at "
      "the other), released at rest just touching: one persistent disk-disk contact, which is exactly the "
      "oscillator (m* = m/2) behind the engine's single-contact critical step dt_crit; Table 3.2 normal law "
      "(zeta = 0.0935) or undamped, tangential law none. (iii) The same pair with visco-elastic friction (ks = "
      "9.6e6, mu = 0.5, nu_s = 0), both centres held on the x axis (lock_y) and a spin of 1e-3 rad/s given to one "
      "disk: the tangential spring oscillates through the spins alone, w = sqrt(4 ks/m). dt is a multiple of the "
      "engine's dt_crit (world/time_step.cpp, printed at the start of a run), the limit of the engine's own scheme "
      "for the stiffest single-contact oscillator: the dashpot sees the velocity of eq. 2.20, which gives "
      "(2/w)(sqrt(1 + 4 zeta^2) - 2 zeta) for the normal law, 0.912 x the central-difference step (2/w)(sqrt(1 + "
      "zeta^2) - zeta) at zeta = 0.0935; the tangential spring accumulates that velocity, which gives "
      "(sqrt(2)/w)(sqrt(1 + 2 zeta^2) - sqrt(2) zeta) (both derived in world/time_step.cpp and checked against the "
      "eigenvalues of the one-step matrix in tests/unit/test_time_step_limits.cpp). Above 1 the scene needs "
      "time_step.force = true, and a scene that does not set it is refused. The energy guard (run/simulation.cpp, "
      "check_guards, every 64 steps) stops a run whose discrete energy rises, with no wall moving, above its lowest "
      "value by more than a tenth of the kinetic plus elastic energy at two checks in a row.";
  const ContactParams damped = params(kn0, nu_n0, ks0, nu_s0);
  const ContactParams undamped = params(kn0, 0.0, ks0, 0.0);
  const double zeta_pair = nu_n0 / (2 * std::sqrt(kn0 * 0.5 * m));
  const double cd_over_crit = 1.0 / (scheme_limit_wdt(zeta_pair) / (2 * (std::sqrt(1 + zeta_pair * zeta_pair) - zeta_pair)));
  long long gain_step_12 = -1;
  auto crit_of = [&](const ContactParams& c, TangentialLawKind law, bool lock_y) {
    Scene s = base_scene(c, rho);
    s.tangential = law;
    s.groups[0].lock_y = lock_y;
    s.grains.inline_grains = {grain(0, 0, radius), grain(2 * radius, 0, radius)};
    s.stages = {stage("x", 0.0)};
    BuildReport rep;
    build_world(s, &rep);
    return rep.time_step;
  };
  auto caught_text = [](const Run& r) {
    return fmt::format("InstabilityError at step {}, grain {}", r.err_step, r.err_grain);
  };
  // (i) the pile at 1.2 and 0.95 x dt_crit, normal law only (dt_crit: normal disk-disk)
  for (double factor : {1.2, 0.95}) {
    const PileOutcome o = run_pile100(TangentialLawKind::none, factor, 20000);
    StabilityRow row;
    row.case_name = "pile of 100 disks";
    row.setting = fmt::format("dt = {:g} dt_crit = {:.3g} s (normal disk-disk), tangential none", factor, o.run.dt);
    row.measured = "run outcome";
    row.value_text = o.run.caught ? caught_text(o.run)
                                  : fmt::format("ran {} steps, {} contacts", o.run.steps, o.contacts);
    // a packing is stiffer than one contact (critical_time_step.cpp): a disk
    // pressed from two sides has w = sqrt(4 kn/m) and more, so even 0.95 dt_crit diverges
    row.reference_text = factor > 1 ? "stopped with InstabilityError"
                                    : "diverges (a packing is stiffer than one contact): caught";
    fill_run(row, o.run);
    row.outcome = o.run.caught ? "caught" : "NOT caught";
    row.as_expected = o.run.caught;
    sec.rows.push_back(row);
  }
  // (ii) the pressed pair above dt_crit (forced): at 1.2 dt_crit, and at 1.2 x the
  // central-difference step (the dt_crit the engine reported before it used its own scheme's)
  for (double factor : {1.2, 1.2 * cd_over_crit}) {
    const TimeStepInfo ts = crit_of(damped, TangentialLawKind::none, false);
    const Pressed o = pressed_pair(damped, TangentialLawKind::none, factor * ts.dt_critical, true, 200000);
    if (gain_step_12 < 0) gain_step_12 = o.gain_step;
    StabilityRow row;
    row.case_name = "pressed pair";
    row.setting = fmt::format("dt = {:.3g} dt_crit{} = {:.3g} s ({}), zeta 0.0935", factor,
                              factor == 1.2 ? "" : " (1.2 x the central-difference step)", factor * ts.dt_critical,
                              ts.limiting);
    row.measured = "energy gain; run outcome";
    row.value_text = fmt::format("E - E0 > E_osc from step {}; {}", o.gain_step,
                                 o.run.caught ? caught_text(o.run) : fmt::format("ran {} steps", o.run.steps));
    row.reference_text = "stopped with InstabilityError within 1000 steps";
    fill_run(row, o.run);
    // the energy guard looks every 64 steps and needs two rises in a row: the divergence is
    // to be stopped within 1000 steps of its onset (step 0 here)
    row.outcome = !o.run.caught ? "NOT caught" : o.run.err_step > 1000 ? "caught late" : "caught";
    row.as_expected = o.run.caught && o.run.err_step <= 1000;
    sec.rows.push_back(row);
  }
  {
    const TimeStepInfo ts = crit_of(undamped, TangentialLawKind::none, false);
    const long long n = 5000;
    const Pressed o = pressed_pair(undamped, TangentialLawKind::none, 0.95 * ts.dt_critical, false, n);
    StabilityRow row;
    row.case_name = "pressed pair, undamped";
    row.setting = fmt::format("dt = 0.95 dt_crit = {:.3g} s, nu_n = 0, {} steps", 0.95 * ts.dt_critical, n);
    row.measured = "max abs(E - E0) / E_osc; drift";
    const double drift = std::fabs(o.energy_last - o.energy_first) / o.e_osc;
    row.value = drift;
    row.value_text = fmt::format("{:.3g}; drift {:.2g}", o.energy_dev_max / o.e_osc, drift);
    row.reference_text = "bounded, no drift (leapfrog is symplectic)";
    row.error = drift;
    fill_run(row, o.run);
    // E = kinetic (eq. 2.20 velocities) + elastic + body-force potential, E_osc = 2 (m a)^2/kn.
    // Near the limit the measured energy swings within each period (the leapfrog conserves a
    // modified energy) but must not grow: drift below 1 % of E_osc over the run.
    row.outcome = o.run.caught ? "caught" : drift < 0.01 ? "stable, bounded" : "stable, energy drifts";
    row.as_expected = !o.run.caught && drift < 0.01;
    sec.rows.push_back(row);
  }
  // between the scheme's limit and the central-difference step (0.95 x the latter = 1.04
  // dt_crit): the damped pair chatters around its equilibrium; a scene that does not force
  // the step is refused, a forced one is stopped by the energy guard
  {
    const TimeStepInfo ts = crit_of(damped, TangentialLawKind::none, false);
    const double factor = 0.95 * cd_over_crit;
    StabilityRow row;
    row.case_name = "pressed pair, step not forced";
    row.setting = fmt::format("dt = {:.3g} dt_crit (0.95 x the central-difference step) = {:.3g} s, zeta 0.0935",
                              factor, factor * ts.dt_critical);
    row.measured = "scene accepted?";
    std::string refusal;
    try {
      Scene s = base_scene(damped, rho);
      s.tangential = TangentialLawKind::none;
      s.time_step.dt = factor * ts.dt_critical;
      s.grains.inline_grains = {grain(0, 0, radius), grain(2 * radius, 0, radius)};
      s.stages = {stage("x", 0.0)};
      build_world(s);
    } catch (const InputError& e) {
      refusal = e.what();
    }
    row.value_text = refusal.empty() ? "accepted" : "refused: \"" + refusal + "\"";
    row.reference_text = "refused (above the scheme's limit, time_step.force not set)";
    row.outcome = refusal.empty() ? "NOT refused" : "prevented";
    row.as_expected = !refusal.empty() && refusal.find("critical step") != std::string::npos;
    sec.rows.push_back(row);
  }
  const double a_eq = m * gravity / kn0;  // equilibrium overlap of the pair: kn delta = m a
  for (double factor : {0.95 * cd_over_crit, 0.95, 0.85}) {
    const TimeStepInfo ts = crit_of(damped, TangentialLawKind::none, false);
    const long long n = 20000;
    const bool forced = factor > 1;
    const Pressed o = pressed_pair(damped, TangentialLawKind::none, factor * ts.dt_critical, forced, n);
    StabilityRow row;
    row.case_name = "pressed pair";
    row.setting = fmt::format("dt = {:.3g} dt_crit = {:.3g} s{}, zeta 0.0935, {} steps", factor,
                              factor * ts.dt_critical, forced ? " (forced)" : "", n);
    row.measured = "final overlap [m]; max overlap";
    row.value = o.final_overlap;
    row.reference = a_eq;
    row.error = rel(o.final_overlap, a_eq);
    row.value_text = o.run.caught ? caught_text(o.run) : fmt::format("{:.6g}; max {:.3g}", o.final_overlap, o.max_overlap);
    const bool expect_stable = factor < 1;
    row.reference_text = expect_stable ? "m a/kn: settles" : "m a/kn; above the scheme's limit: chatters, caught";
    fill_run(row, o.run);
    // settled: the scheme's static equilibrium is exact, only round-off remains (1e-6 is
    // generous: the overlap is r - x with x ~ 1 mm, ulp/overlap ~ 3e-11); the transient has
    // decayed by exp(-zeta w T) < e^-300 over the run
    const bool settled = !o.run.caught && row.error < 1e-6;
    row.outcome = o.run.caught ? "caught" : settled ? "stable, settles" : "runs, chatters (not caught)";
    row.as_expected = expect_stable ? settled : (o.run.caught && o.run.err_step <= 1000);
    sec.rows.push_back(row);
  }
  // (iii) the tangential spring
  for (double factor : {0.85, 0.9}) {
    const ContactParams c = params(kn0, nu_n0, ks0, 0.0, 0.5, 0.5);
    const TimeStepInfo ts = crit_of(c, TangentialLawKind::visco_elastic, true);
    PressedOptions po;
    po.spin0 = 1e-3;
    po.lock_y = true;
    const long long n = 20000;
    const Pressed o = pressed_pair(c, TangentialLawKind::visco_elastic, factor * ts.dt_critical, false, n, po);
    const double scheme = std::sqrt(2.0) / std::sqrt(4 * ks0 / m) / ts.dt_critical;
    StabilityRow row;
    row.case_name = "pressed pair, friction, spins";
    row.setting = fmt::format("dt = {:g} dt_crit = {:.3g} s ({}), mu = 0.5", factor, factor * ts.dt_critical, ts.limiting);
    row.measured = "max abs(Ft) / (mu Fn); max abs(omega)";
    row.value = o.max_ft_ratio;
    row.value_text = fmt::format("{:.3g}; {:.3g} rad/s; {} slipping steps", o.max_ft_ratio, o.max_spin, o.slip_steps);
    const bool expect_stable = factor < scheme;
    row.reference_text = fmt::format("scheme limit {:.3f} dt_crit: {}", scheme,
                                     expect_stable ? "stable, no slip" : "unstable spring");
    fill_run(row, o.run);
    // stable: the spin keeps its start value 1e-3 rad/s (the counter-rotating half is free,
    // the co-rotating half oscillates) and the spring load stays far below the cap
    const bool stable = !o.run.caught && o.max_spin <= 1.01e-3 && o.slip_steps == 0;
    row.outcome = o.run.caught ? "caught" : stable ? "stable" : "runs, slips at mu Fn (not caught)";
    row.as_expected = expect_stable ? stable : !stable;
    sec.rows.push_back(row);
  }
  {
    const StabilityRow& pile = sec.rows[0];
    const StabilityRow& pile95 = sec.rows[1];
    const StabilityRow& pair = sec.rows[2];
    const StabilityRow& pair_cd = sec.rows[3];
    const StabilityRow& chatter = sec.rows[6];
    sec.finding = fmt::format(
        "Above dt_crit the pile is stopped after {} steps by an InstabilityError that names the step, the grain and "
        "dt/dt_crit. The pressed pair, whose energy passes its whole oscillation energy from step {} on, is stopped "
        "by the energy guard at step {} at 1.2 dt_crit and at step {} at 1.2 x the central-difference step (the "
        "engine's dt_crit before it used its own scheme's limit; under the former energy guard, five rises of 1 % in a "
        "row of an energy that mixed time levels, this run went on until the tunnelling check stopped it at step "
        "94528). A damped contact between the "
        "scheme's limit and the central-difference step chatters around its equilibrium, kept bounded by the clip: "
        "such a step is now refused unless time_step.force is set, and when forced the chatter is stopped at step "
        "{}. The guard's energy is the one the leapfrog conserves for a linear spring, m v_(k-1/2).v_(k+1/2)/2 + k "
        "x_k^2/2, so a stable contact shows no swing within its period, only dissipation. The single-contact dt_crit "
        "is still no safe bound in a packing: the pile at 0.95 dt_crit is caught after {} steps (see the "
        "critical_time_step case). None of this touches the default eps = 0.02, where dt is 0.02 to 0.03 x dt_crit; "
        "it matters to a user who raises eps or sets dt near dt_crit.",
        pile.error_step, gain_step_12, pair.error_step, pair_cd.error_step, chatter.error_step, pile95.error_step);
  }
  return sec;
}

}  // namespace dem2d::verify
