// conservation: what the leapfrog (thesis eq. 2.18-2.20) must conserve when nothing
// dissipates. Undamped (nu_n = 0), frictionless (tangential law none) disks, no gravity.
//   - In a closed box of four fixed walls, the energy E = kinetic + elastic (kn delta^2/2
//     per contact) is a constant of the motion. The leapfrog conserves a modified energy
//     within O(dt^2) (Hairer, Lubich and Wanner, Geometric Numerical Integration, ch. IX;
//     the contact's force kn delta is only continuous at delta = 0, which leaves an O(dt^2)
//     energy jump per contact onset and end, so the bound stays O(dt^2) over a run of many
//     collisions). The energy is measured at observer time with the velocity of eq. 2.20
//     at the integer step (World::kinetic_energy(), elastic_energy()).
//     Checks: max relative energy error at the default step; observed order from dt and dt/2.
//   - Without walls (an isolated system colliding in free space), the pair forces are equal
//     and opposite and central, so the linear and angular momenta are constant: the scheme
//     conserves them exactly (for Verlet, x_k x v_{k+1/2} summed is an exact invariant of
//     central pair forces), i.e. to round-off.
#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

constexpr double kn = 1.2e7, rho = 2600.0;
constexpr double golden = 0.6180339887498949;

double frac(double x) { return x - std::floor(x); }

ContactParams undamped_frictionless() {
  ContactParams c;
  c.normal = {kn, 0.0};
  return c;
}

Scene gas_scene(double eps, bool walls, double duration) {
  const ContactParams c = undamped_frictionless();
  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::none;
  s.neighbour = NeighbourKind::all_pairs;
  s.time_step.eps = eps;
  const int nx = 6, ny = 5;
  const double L = 20e-3, pitch = L / nx;
  // deterministic "random-looking" radii in [0.8, 1.2] mm and velocities up to 0.5 m/s
  // (quasi-random sequences of the golden ratio; no random numbers)
  for (int k = 0; k < nx * ny; ++k) {
    const int i = k % nx, j = k / nx;
    const double r = 1e-3 * (0.8 + 0.4 * frac(0.5 + k * golden));
    const double speed = 0.5 * (0.4 + 0.6 * frac(0.3 + k * 0.7548776662466927));
    const double ang = 2 * pi * frac(0.1 + k * 0.5698402909980532);
    double x = (i + 0.5) * pitch, y = (j + 0.5) * (L / ny);
    double vx = speed * std::cos(ang), vy = speed * std::sin(ang);
    if (!walls) {
      // free space: the cluster is centred on the origin and moves inwards, so that it
      // collides many times before it disperses; a drift gives a non-zero total momentum
      x -= 0.5 * L; y -= 0.5 * L;
      vx = 0.5 * vx - 30.0 * x + 0.05;
      vy = 0.5 * vy - 30.0 * y - 0.03;
    }
    s.grains.inline_grains.push_back(grain(x, y, r, vx, vy));
  }
  if (walls) {
    s.walls.push_back(wall("bottom", Vec2(0, 0), Vec2(L, 0), c));
    s.walls.push_back(wall("right", Vec2(L, 0), Vec2(L, L), c));
    s.walls.push_back(wall("top", Vec2(L, L), Vec2(0, L), c));
    s.walls.push_back(wall("left", Vec2(0, L), Vec2(0, 0), c));
  }
  s.stages = {stage("gas", duration)};
  return s;
}

struct EnergyRun {
  double max_rel_error = 0, dt = 0, wall_s = 0;
  // Collision events: the energy changes only while some contact is active (with no
  // contact, v is constant and E purely kinetic), so E at two contact-free steps with
  // contacts in between differs by the error of that event (one or a few collisions).
  long long events = 0;
  double mean_event_error = 0;  // mean |E_after - E_before| / E0 over the events
  double rel_spread = 0;        // standard deviation of the event errors over their mean
  long long onsets = 0;         // contact onsets (increments of the number of active contacts)
};

EnergyRun energy_run(double eps, double duration, const ScenePatchPtr& patch) {
  const Scene s = gas_scene(eps, true, duration);
  EnergyRun er;
  double e0 = -1, e_quiet = 0, sum_abs = 0, sum_sq = 0;
  bool in_event = false;
  long long n_prev = 0;
  auto hook = [&](const World& w) {
    const double e = w.kinetic_energy() + w.elastic_energy();
    if (e0 < 0) { e0 = e_quiet = e; }
    er.max_rel_error = std::max(er.max_rel_error, std::fabs(e - e0) / e0);
    er.dt = w.dt;
    const long long n_active = (long long)(w.count_contacts() + w.count_wall_contacts());
    er.onsets += std::max(0LL, n_active - n_prev);
    n_prev = n_active;
    if (n_active > 0) { in_event = true; return; }
    if (in_event) {
      const double d = std::fabs(e - e_quiet) / e0;
      sum_abs += d; sum_sq += d * d; ++er.events; in_event = false;
    }
    e_quiet = e;
  };
  er.wall_s = run_in_memory(s, hook, patch);
  if (er.events > 1) {
    const double n = double(er.events), mean = sum_abs / n;
    er.mean_event_error = mean;
    er.rel_spread = std::sqrt(std::max(0.0, sum_sq / n - mean * mean)) / mean;
  }
  return er;
}

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  const double eps = 0.02 * opt.dt_factor;  // dt = eps sqrt(m_min/kn), thesis eq. 2.27
  const double duration = 0.5;              // 0.2-0.5 m/s in a 20 mm box: ~2500 contact onsets

  const EnergyRun a = energy_run(eps, duration, opt.patch), b = energy_run(0.5 * eps, duration, opt.patch);
  // Tolerance 1e-3 (derived): a single contact between the lightest disks, w dt =
  // sqrt(kn/m*) dt = sqrt(2) eps, changes the measured energy of the pair by at most
  // (w dt)^2/4 = 2e-4 of it (the mean-velocity energy exceeds the leapfrog invariant
  // v_{k-1/2} v_{k+1/2}/2 + w^2 x^2/2 by (w dt)^2/4 of the elastic energy; a head-on
  // test gives 1.0-1.85e-4 over the onset phases). Each event leaves a change with a
  // sign set by its onset phase within the step, so N events add like a random walk: with
  // a pair carrying <= 10 % of E0 (30 disks, up to ~3 x the mean energy per disk),
  // 3 sqrt(N) x 2e-5 = 2.4e-3 is the 3-sigma envelope for N = 1600 events at the rms bound; the
  // rms is about half the bound, so 1e-3.
  out.push_back(Result::compare("energy_max_rel_error", a.dt, a.max_rel_error, 0.0, 1e-3, a.wall_s,
                                fmt::format("max |E - E0|/E0, E = kinetic + elastic; {} contact onsets, {} events",
                                            a.onsets, a.events), true));
  // The observed order from dt and dt/2. The maximum above is an extreme of a random walk
  // over collision sequences that differ between the two runs (the gas is chaotic: the
  // runs part after a few collisions), so its ratio scatters (orders 1.2-3.0 seen over the
  // ladder). The mean error per event is a mean over ~1600 events of c(phase) dt^2 with the
  // onset phases uniform, so its ratio is 4 up to sampling: the relative standard error of
  // each mean is s/sqrt(N) (s = spread of the event errors / mean, measured ~1.5), and that
  // of the order sqrt(2) s/(sqrt(N) ln 2) = 0.075. Tolerance [1.7, 2.3]: 4 standard errors.
  const double order = std::log2(a.mean_event_error / b.mean_event_error);
  out.push_back(Result::compare("energy_error_order", a.dt, order, 2.0, 0.3, a.wall_s + b.wall_s,
                                fmt::format("log2 of the mean |dE|/E0 per event at dt and dt/2: log2({:.3g}/{:.3g}); "
                                            "{} and {} events, spread {:.2f} {:.2f}; max errors {:.3g}, {:.3g}",
                                            a.mean_event_error, b.mean_event_error, a.events, b.events, a.rel_spread,
                                            b.rel_spread, a.max_rel_error, b.max_rel_error), true));
  // the mean event error itself, at the default step, for the ladder (its order over the
  // sweep is the one that shows dt^2 cleanly); compared with the single-contact bound
  // (w dt)^2/4 x (mean pair energy share ~ 1/15 of E0) = 1.3e-5 as an upper limit
  out.push_back(Result::compare("energy_mean_event_error", a.dt, a.mean_event_error, 0.0, 1.3e-5, a.wall_s,
                                "mean |E_after - E_before|/E0 over contact events", true));

  // isolated system: momenta to round-off
  const Scene s = gas_scene(eps, false, 0.04);
  double px0 = 0, py0 = 0, l0 = 0, pscale = 0, lscale = 0, perr = 0, lerr = 0, dt = 0;
  bool first = true;
  long long onsets = 0, n_prev = 0;
  auto hook = [&](const World& w) {
    double px = 0, py = 0, l = 0, ps = 0, ls = 0;
    for (std::size_t k = 0; k < w.n_grains(); ++k) {
      const double m = w.g.mass[k], vx = vel_x(w, k), vy = vel_y(w, k);
      px += m * vx; py += m * vy;
      l += m * (w.g.x[k] * vy - w.g.y[k] * vx) + w.g.inertia[k] * spin(w, k);
      ps += m * std::hypot(vx, vy);
      ls += m * std::hypot(w.g.x[k], w.g.y[k]) * std::hypot(vx, vy);
    }
    if (first) { px0 = px; py0 = py; l0 = l; pscale = ps; lscale = ls; first = false; }
    perr = std::max(perr, std::hypot(px - px0, py - py0) / pscale);
    lerr = std::max(lerr, std::fabs(l - l0) / lscale);
    dt = w.dt;
    const long long n_active = (long long)w.count_contacts();
    onsets += std::max(0LL, n_active - n_prev);
    n_prev = n_active;
  };
  const double wall_s = run_in_memory(s, hook, opt.patch);
  out.push_back(Result::compare("linear_momentum_free_space", dt, perr, 0.0, 1e-12, wall_s,
                                fmt::format("max |P - P0| / sum m|v|: round-off; {} contact onsets", onsets), true));
  // Tolerance 1e-12 for both (round-off): the pair forces are antisymmetric to the bit
  // (the gather adds and subtracts the same numbers), the linear momentum drifts by the
  // rounding of m (f/m) only; the angular momentum takes the rounding of the drift
  // x += v dt, up to 2^-53 |x| per step (measured 2.4e-13 over the 96000 default steps,
  // growing with the step count)
  out.push_back(Result::compare("angular_momentum_free_space", dt, lerr, 0.0, 1e-12, wall_s,
                                "max |L - L0| / sum m|x||v| about the origin: round-off", true));
  return out;
}

}  // namespace

Case case_conservation() {
  return {"conservation",
          "Undamped frictionless disks: energy (kinetic + elastic) in a closed box of four walls, error and its order "
          "in dt; linear and angular momentum of an isolated cluster colliding in free space, to round-off.",
          "Hairer, Lubich and Wanner, Geometric Numerical Integration (2006), ch. IX (leapfrog energy); "
          "thesis eq. 2.18-2.20",
          run_case};
}

}  // namespace dem2d::verify
