// Stability study: stiff and extreme cases, every row a real run of the engine.
// References: clipped restitution, Schwager and Poeschel, Granular Matter 9
// (2007) 465, eq. 21; undamped maximum overlap v0 sqrt(m*/kn); equilibrium overlap mg/kn;
// the engine's scheme on one oscillator stable for dt < (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta)
// (world/time_step.cpp); the central difference for dt < (2/w)(sqrt(1 + zeta^2) - zeta).
// The engine's own stability guard is the overlap / finiteness check of world/step.hpp,
// which makes Simulation::run throw InstabilityError (run/simulation.cpp, fail_unstable).
#include "verification/stability_study.hpp"
#include "core/build_info.hpp"
#include "neighbour/all_pairs.hpp"
#include "verification/case_support.hpp"
#include "verification/restitution_reference.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <omp.h>
#include <time.h>

namespace dem2d::verify {

namespace {

using clock_type = std::chrono::steady_clock;

// Thesis Table 3.2 values and the disk used by every single-grain row.
constexpr double rho = 2600.0, radius = 1e-3, kn0 = 1.2e7, ks0 = 9.6e6, nu_n0 = 41.38, nu_s0 = 33.10;
constexpr double gravity = 9.81, eps0 = 0.02;  // eps: thesis eq. 2.27, "close to 1/50"

double disk_mass(double r) { return rho * pi * r * r; }
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
// CPU time of the calling thread: the machine may be shared, so costs are compared in CPU
// time (the wall time is reported too).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double rel(double v, double ref) { return ref != 0 ? std::fabs(v - ref) / std::fabs(ref) : std::fabs(v); }

// One run through Simulation (the engine as a user runs it), with the instability detection.
struct Run {
  double wall_s = 0, cpu_s = 0, dt = 0, dt_crit = 0;
  std::string limiting;     // the oscillator that sets dt_crit
  long long steps = 0;
  bool caught = false;
  std::string message;
  long long err_step = -1;
  index_t err_grain = -1;
};

Run run_scene(const Scene& s, const std::function<void(const World&)>& hook) {
  Run r;
  BuildReport rep;
  {
    const World w = build_world(s, &rep);
    r.dt = w.dt;
  }
  r.dt_crit = rep.time_step.dt_critical;
  r.limiting = rep.time_step.limiting;
  long long last = 0;
  auto h = [&](const World& w) {
    last = w.step;
    if (hook) hook(w);
  };
  const auto t0 = clock_type::now();
  const double c0 = thread_cpu_seconds();
  try {
    run_in_memory(s, h);
  } catch (const InstabilityError& e) {
    r.caught = true;
    r.message = e.what();
    r.err_step = e.step;
    r.err_grain = e.grain;
  }
  r.wall_s = seconds_since(t0);
  r.cpu_s = thread_cpu_seconds() - c0;
  r.steps = last;
  return r;
}

void fill_run(StabilityRow& row, const Run& r) {
  row.wall_s = r.wall_s;
  row.cpu_s = r.cpu_s;
  row.steps = r.steps;
  row.dt = r.dt;
  if (r.caught) {
    row.message = r.message;
    row.error_step = r.err_step;
    row.error_grain = r.err_grain;
  }
}

ContactParams params(double kn, double nu_n, double ks, double nu_s, double mu_s = 0.5, double mu_k = 0.45) {
  ContactParams c;
  c.normal = {kn, nu_n};
  c.tangential = {ks, nu_s, mu_s, mu_k};
  c.rolling = {0.0, 0.5};
  return c;
}

// Head-on collision of two equal disks (radius 1 mm) at relative speed v0; e measured from
// the velocities at the end (observer time, eq. 2.20).
struct Collision {
  Run run;
  double e = 0, e_ref = 0, tc_ref = 0, max_overlap = 0;
};
Collision collide_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, double gap = 1e-6,
                       double v0 = 0.1) {
  const double m = disk_mass(radius), ms = 0.5 * m;
  Collision o;
  const Restitution ref = restitution_clipped(c.normal.kn, c.normal.nu_n, ms);
  o.e_ref = ref.e;
  o.tc_ref = ref.tc;
  Scene s = base_scene(c, rho);
  s.tangential = law;
  s.neighbour = NeighbourKind::all_pairs;
  s.time_step.dt = dt;
  s.time_step.force = force;
  s.grains.inline_grains = {grain(0, 0, radius, 0.5 * v0), grain(2 * radius + gap, 0, radius, -0.5 * v0)};
  s.stages = {stage("collide", gap / v0 + 2.0 * ref.tc + 20 * dt)};
  double last_rel = 0;
  o.run = run_scene(s, [&](const World& w) {
    last_rel = vel_x(w, 1) - vel_x(w, 0);
    if (w.pairs.size() > 0) o.max_overlap = std::max(o.max_overlap, w.pair_state(0).delta);
  });
  o.e = last_rel / v0;
  return o;
}

// The row of one collision run: restitution against the clipped formula.
StabilityRow collision_row(const std::string& setting, const Collision& o) {
  StabilityRow row;
  row.case_name = "head-on collision";
  row.setting = setting;
  row.measured = "restitution e";
  row.value = o.e;
  row.reference = o.e_ref;
  row.error = rel(o.e, o.e_ref);
  fill_run(row, o.run);
  return row;
}

// Two equal disks pressed together by opposite body forces (group gravities +a and -a along
// x), released at rest just touching: a persistent disk-disk contact, the oscillator that
// sets the engine's critical step when the tangential law is "none" (m* = m/2). The given
// velocity is v_{-1/2} = -a dt/2 per disk, a disk at rest at t = 0 (see normal_rest_on_plane).
// lock_y holds both centres on the x axis, so that with friction only the spins carry the
// tangential mode (two free disks pressed head-on would roll off each other, a physical
// instability that would hide the numerical one).
struct PressedOptions {
  double accel = gravity;
  double spin0 = 0.0;   // initial spin of the left disk [rad/s]
  bool lock_y = false;
};
struct Pressed {
  Run run;
  double final_overlap = 0, max_overlap = 0, max_spin = 0;
  double e_osc = 0;                          // 2 (m a)^2 / kn: elastic energy at the turning point of the exact motion
  double energy0 = 0, energy_dev_max = 0;    // max |E - E0| over the run
  double energy_first = 0, energy_last = 0;  // mean E over the first / last 20 % of the steps
  long long gain_step = -1;                  // first step where E - E0 > e_osc (energy gained, not possible physically)
  double max_ft_ratio = 0;                   // max |Ft| / (mu_s Fn)
  long long slip_steps = 0;
};
Pressed pressed_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, long long n_steps,
                     const PressedOptions& po = {}) {
  Scene s = base_scene(c, rho);
  s.tangential = law;
  s.neighbour = NeighbourKind::all_pairs;
  s.time_step.dt = dt;
  s.time_step.force = force;
  for (int k = 0; k < 2; ++k) {
    GroupSpec gr;
    gr.name = k == 0 ? "left" : "right";
    gr.material = "m";
    gr.gravity = Vec2(k == 0 ? po.accel : -po.accel, 0.0);
    gr.lock_y = po.lock_y;
    s.groups.push_back(gr);
  }
  GrainSpec a = grain(0, 0, radius, -0.5 * po.accel * dt, 0, "left");
  GrainSpec b = grain(2 * radius, 0, radius, 0.5 * po.accel * dt, 0, "right");
  a.omega = po.spin0;
  s.grains.inline_grains = {a, b};
  s.stages = {stage("press", double(n_steps) * dt)};
  Pressed o;
  const double m = disk_mass(radius);
  o.e_osc = 2 * std::pow(m * po.accel, 2) / c.normal.kn;
  std::vector<double> energy;
  energy.reserve(std::size_t(n_steps + 2));
  o.run = run_scene(s, [&](const World& w) {
    const double e = w.kinetic_energy() + w.elastic_energy() + w.potential_energy();
    if (energy.empty()) o.energy0 = e;
    if (o.gain_step < 0 && e - o.energy0 > o.e_osc) o.gain_step = w.step;
    energy.push_back(e);
    const PairState ps = w.pairs.size() > 0 ? w.pair_state(0) : PairState{};
    o.final_overlap = ps.delta;
    o.max_overlap = std::max(o.max_overlap, o.final_overlap);
    o.max_spin = std::max(o.max_spin, std::fabs(spin(w, 0)));
    if (ps.fn > 0) {
      o.max_ft_ratio = std::max(o.max_ft_ratio, std::fabs(ps.ft) / (c.tangential.mu_s * ps.fn));
      o.slip_steps += ps.slipping;
    }
  });
  if (!energy.empty()) {
    for (double e : energy) o.energy_dev_max = std::max(o.energy_dev_max, std::fabs(e - o.energy0));
    const std::size_t n5 = std::max<std::size_t>(1, energy.size() / 5);
    for (std::size_t k = 0; k < n5; ++k) {
      o.energy_first += energy[k] / double(n5);
      o.energy_last += energy[energy.size() - 1 - k] / double(n5);
    }
  }
  return o;
}

// The engine's step on one damped oscillator x'' = -w^2 x - 2 zeta w v. The dashpot sees the
// velocity of eq. 2.20, v_k = v_{k-1/2} + a_{k-1} dt/2 = (1.5 x_k - 2 x_{k-1} + 0.5 x_{k-2})/dt,
// so x_{k+1} - 2 x_k + x_{k-1} = -W x_k - B (1.5 x_k - 2 x_{k-1} + 0.5 x_{k-2}), W = (w dt)^2,
// B = 2 zeta w dt, with characteristic polynomial l^3 + (W + 1.5 B - 2) l^2 + (1 - 2 B) l + B/2
// (derived here). Jury's test: stable iff p(1) = W > 0, -p(-1) = 4 - W - 4 B > 0, |B/2| < 1
// and |B^2/4 - 1| > |(B/2)(W + 1.5 B - 2) - (1 - 2 B)|.
bool scheme_stable(double wdt, double zeta) {
  const double W = wdt * wdt, B = 2 * zeta * wdt;
  const double a2 = W + 1.5 * B - 2, a1 = 1 - 2 * B, a0 = 0.5 * B;
  return W > 0 && 4 - W - 4 * B > 0 && std::fabs(a0) < 1 && std::fabs(a0 * a0 - 1) > std::fabs(a0 * a2 - a1);
}
// The binding condition is p(-1): W + 8 zeta w dt < 4, i.e. w dt < 2 (sqrt(1 + 4 zeta^2) - 2 zeta),
// the central-difference limit 2 (sqrt(1 + zeta^2) - zeta) with zeta doubled. Checked
// against the full test on both sides.
double scheme_limit_wdt(double zeta) {
  const double l = 2 * (std::sqrt(1 + 4 * zeta * zeta) - 2 * zeta);
  if (zeta > 0 && !(scheme_stable(0.999 * l, zeta) && !scheme_stable(1.001 * l, zeta)))
    throw std::logic_error("stability_study: the damped limit of the engine's scheme is not where derived");
  return l;
}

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

// ---------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------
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

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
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

// ---------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------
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


// ---------------------------------------------------------------------------------------

std::vector<StabilitySection> stability_study() {
  std::vector<StabilitySection> out;
  out.push_back(stability_stiffness());
  out.push_back(stability_step_above_critical());
  out.push_back(stability_size_ratio());
  out.push_back(stability_fast_impact());
  out.push_back(stability_heavy_damping());
  out.push_back(stability_friction_limits());
  return out;
}

std::vector<StabilityRow> stability_rows() {
  std::vector<StabilityRow> out;
  for (const auto& s : stability_study()) out.insert(out.end(), s.rows.begin(), s.rows.end());
  return out;
}

namespace {

std::string cell(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? '/' : (c == '\n' ? ' ' : c);
  return o;
}

std::string value_cell(double v, const std::string& text) {
  if (!text.empty()) return cell(text);
  if (std::isnan(v)) return "-";
  return fmt::format("{:.6g}", v);
}

}  // namespace

void write_stability_report(const std::string& dir) {
  const auto t0 = clock_type::now();
  std::string load = "load average unknown";
  {
    std::ifstream la("/proc/loadavg");
    double l1 = 0;
    if (la >> l1) load = fmt::format("load average {:.1f} on {} hardware threads when this ran", l1, omp_get_num_procs());
  }
  std::vector<StabilitySection> secs;
  auto timed = [&](auto&& f) {
    const auto t = clock_type::now();
    secs.push_back(f());
    fmt::print("{:72s} {:3d} rows, {:.1f} s\n", secs.back().title, secs.back().rows.size(), seconds_since(t));
  };
  timed([] { return stability_stiffness(); });
  timed([] { return stability_step_above_critical(); });
  timed([] { return stability_size_ratio(); });
  timed([] { return stability_fast_impact(); });
  timed([] { return stability_heavy_damping(); });
  timed([] { return stability_friction_limits(); });
  const double total = seconds_since(t0);
  int n = 0, unexpected = 0;
  for (const auto& s : secs)
    for (const auto& r : s.rows) { ++n; unexpected += !r.as_expected; }

  std::filesystem::create_directories(dir);
  std::ofstream md(dir + "/stability.md");
  md << "# Numerical stability on stiff and extreme cases\n\n";
  md << fmt::format("Generated by `dem2d verify --stability` (commit {}): {} rows, {} not as expected, total run time "
                    "{:.1f} s on this machine. Every row is a real run of the engine (in memory, through "
                    "`Simulation` as `dem2d run` uses it, except section 3 which steps the world directly to time "
                    "the two neighbour searches).\n\n",
                    build_commit(), n, unexpected, total);
  md << "Conventions. Thesis parameters (Table 3.2): kn = 1.2e7 N/m, ks = 9.6e6 N/m, nu_n = 41.38 kg/s, "
        "nu_s = 33.10 kg/s, mu_s = 0.5, mu_k = 0.45, rho = 2600 kg/m^3 (per metre of thickness; disks, "
        "m = rho pi r^2). dt = eps sqrt(m_min/kn) (thesis eq. 2.27). dt_crit is the engine's single-contact "
        "critical step (world/time_step.cpp; printed at the start of every run): the limit of the engine's own "
        "scheme, (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta) for a normal spring-dashpot and (sqrt(2)/w)(sqrt(1 + 2 zeta^2) - "
        "sqrt(2) zeta) for a tangential spring, for the stiffest single-contact oscillator of the scene. Errors are "
        "relative to the reference unless the "
        "reference is 0. \"Caught\" means the run stopped with `InstabilityError`; its message is quoted under the "
        "table. Run time: wall time and CPU time of the run(s) behind the row, and the steps taken; costs are "
        "compared in CPU time, since the machine may be shared ("
     << load << ").\n\n";
  for (const auto& s : secs) {
    md << "## " << s.title << "\n\n" << s.setup << "\n\n";
    md << "| case | setting | measured | ours | reference / expectation | error | run time | outcome |\n";
    md << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : s.rows) {
      const std::string ref = !r.reference_text.empty() && !std::isnan(r.reference)
                                  ? fmt::format("{:.6g}: {}", r.reference, r.reference_text)
                                  : value_cell(r.reference, r.reference_text);
      const std::string time = r.steps > 0 ? fmt::format("{:.3f} s, CPU {:.3f} s ({} steps)", r.wall_s, r.cpu_s, r.steps)
                               : r.outcome == "prevented" ? std::string("no run (refused)")
                                                          : std::string("(the runs of the row above)");
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {}{} |\n", cell(r.case_name), cell(r.setting),
                        cell(r.measured), value_cell(r.value, r.value_text), cell(ref),
                        std::isnan(r.error) ? std::string("-") : fmt::format("{:.2e}", r.error), time,
                        cell(r.outcome), r.as_expected ? "" : " (**not as expected**)");
    }
    md << "\n";
    bool any = false;
    for (const auto& r : s.rows)
      if (!r.message.empty()) {
        if (!any) md << "Messages of the caught runs:\n\n";
        any = true;
        md << fmt::format("- {}, {}: \"{}\"\n", r.case_name, r.setting, r.message);
      }
    if (any) md << "\n";
    md << "Finding: " << s.finding << "\n\n";
  }
  fmt::print("stability: {} rows, {} not as expected, {:.1f} s; written to {}/stability.md\n", n, unexpected, total, dir);
}

}  // namespace dem2d::verify
