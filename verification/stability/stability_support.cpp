// The runs and formulas the sections of the stability study share (stability_support.hpp):
// one run through Simulation, the head-on collision, the pressed pair, the scheme's limit.
#include "verification/stability/stability_support.hpp"
#include "verification/restitution_reference.hpp"
#include "world/build_world.hpp"
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <time.h>

namespace dem2d::verify::stability_detail {

double disk_mass(double r) { return rho * pi * r * r; }
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double rel(double v, double ref) { return ref != 0 ? std::fabs(v - ref) / std::fabs(ref) : std::fabs(v); }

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

ContactParams params(double kn, double nu_n, double ks, double nu_s, double mu_s, double mu_k) {
  ContactParams c;
  c.normal = {kn, nu_n};
  c.tangential = {ks, nu_s, mu_s, mu_k};
  c.rolling = {0.0, 0.5};
  return c;
}

// The head-on collision of stability_support.hpp, run to its end.
Collision collide_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, double gap,
                       double v0) {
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

// The pressed pair of stability_support.hpp: runs n_steps and records its energy, overlaps and spins.
Pressed pressed_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, long long n_steps,
                     const PressedOptions& po) {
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

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace dem2d::verify::stability_detail
