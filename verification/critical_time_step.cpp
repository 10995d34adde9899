// critical_time_step: the stability limit of the leapfrog in a dense packing, which is
// stiffer than any single contact.
//
// Set-up: a hexagonal lattice of equal disks pre-compressed by an overlap of 1e-3 r at every
// contact, held by a frame of fixed lattice disks (the outer ring, no translation and no
// spin), so that every mobile disk has its six neighbours (Z = 6) and the start is an exact
// equilibrium. ks = kn, rotation free, no damping, friction so high that no contact slides.
//
// Reference (derived here): with u_s = (u_i - u_j).s + r th_i +
// r th_j, the mode where every disk turns by the same angle th and none moves stretches
// every tangential spring by 2 r th; the torque on a disk is -Z kt r (2 r th), and with
// I = m r^2/2, th'' = -(4 Z kt / m) th. For Z = 6 this is w^2 = 24 kt/m, the top of the
// spectrum of M^-1 K (the translational branch alone tops out at 9 kn/m, at the K point of
// the lattice; the power iteration below confirms that the co-rotating mode is the top).
// Central difference on it is stable for dt < 2/w = (2/sqrt(24)) sqrt(m/kt) = 0.408 sqrt(m/kn).
//
// The engine's scheme is not the pure central difference for the tangential spring: it
// accumulates D_s = sum V_s dt (thesis eq. 3.7) with the velocity estimated at the integer
// step, V_k = V_{k-1/2} + a_{k-1} dt/2 (eq. 2.20). Summing, D_s,k = u_k + (u_k - u_{k-1})/2
// (plus a constant fixed at the onset):
// the spring acts on a position half a step ahead. On one oscillator x'' = -w^2 x this gives
// x_{k+1} - 2 x_k + x_{k-1} = -W (1.5 x_k - 0.5 x_{k-1}), W = w^2 dt^2, whose
// characteristic polynomial l^2 - (2 - 1.5 W) l + (1 - 0.5 W) has p(-1) = 4 - 2 W: stable
// for W < 2, i.e. dt < sqrt(2)/w, not 2/w (derived here). For a mode whose stiffness is a
// fraction f in tangential springs, p(-1) = 4 - W (1 + f): dt < 2 / (w sqrt(1 + f)). The
// co-rotating mode has f = 1, so the engine's limit in the hexagonal packing is
// sqrt(2)/sqrt(24) sqrt(m/kn) = 0.2887 sqrt(m/kn). The case checks:
//   - power iteration on M^-1 K of the live contact network: 2/w_max against 0.408 sqrt(m/kn),
//     the mode's tangential fraction against 1 and its spins all of one sign (co-rotation);
//   - the engine's own limit found by bisection on dt against 2/(w_max sqrt(1 + f));
//   - the engine at 0.95 x its limit stays bounded, at 1.05 x it is caught by the
//     instability detection (InstabilityError naming the step and a grain).
#include "verification/case_support.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

// Lattice: n_side x n_side sites, the outer ring fixed; spacing a = 2 r (1 - 5e-4) so
// every contact overlaps by 1e-3 r.
constexpr int n_side = 22;
constexpr double radius = 1e-3, rho = 2600.0, kn = 1.2e7, overlap_fraction = 1e-3;
// The engine accumulates the tangential spring with V_k of eq. 2.20 (see the header): its
// limit is sqrt(2)/w for a pure tangential mode. If the spring is ever accumulated with the
// half-step velocity V_{k-1/2} (the plain central difference, as Cundall and Strack 1979),
// the limit becomes 2/w = 0.408 sqrt(m/kn): set this to false then (the rows at 0.95 x and
// the bisection fail until it is).
constexpr bool spring_uses_integer_step_velocity = true;

double mass() { return rho * pi * radius * radius; }

// The bulk limits of the hexagonal packing (derived in the header).
double dt_central_difference() { return 2.0 / std::sqrt(24.0) * std::sqrt(mass() / kn); }
double dt_engine_scheme() {
  return (spring_uses_integer_step_velocity ? std::sqrt(2.0) : 2.0) / std::sqrt(24.0) * std::sqrt(mass() / kn);
}

Scene packing_scene(double dt) {
  ContactParams c;
  c.normal = {kn, 0.0};                 // no damping
  c.tangential = {kn, 0.0, 1e3, 1e3};   // ks = kn; mu so high that no contact slides
  Scene s = base_scene(c, rho);
  GroupSpec frame;
  frame.name = "frame"; frame.material = "m";
  frame.velocity = Vec2(0.0, 0.0);
  frame.omega = 0.0;
  s.groups.push_back(frame);
  s.tangential = TangentialLawKind::visco_elastic;
  s.time_step.dt = dt;
  s.time_step.force = true;  // above the single-contact check when needed (it is not here)
  const double a = 2.0 * radius * (1.0 - 0.5 * overlap_fraction);
  const double h = a * std::sqrt(3.0) / 2.0;
  int k = 0;
  for (int j = 0; j < n_side; ++j)
    for (int i = 0; i < n_side; ++i) {
      const bool edge = i == 0 || j == 0 || i == n_side - 1 || j == n_side - 1;
      GrainSpec gs = grain(i * a + (j % 2 ? 0.5 * a : 0.0), j * h, radius, 0, 0, edge ? "frame" : "g");
      if (!edge) {
        // a small deterministic perturbation of every degree of freedom: 1 mm/s and
        // 1 rad/s, so that the tangential displacements (~1e-8 m) stay far below the
        // overlap (1e-6 m): every contact stays closed and stuck, the system linear
        const double v = 1e-3;
        gs.vx = v * std::sin(1.7 * k + 0.3);
        gs.vy = v * std::cos(2.3 * k + 1.1);
        gs.omega = (v / radius) * std::sin(3.1 * k + 0.7);
        ++k;
      }
      s.grains.inline_grains.push_back(gs);
    }
  return s;
}

// Power iteration on M^-1/2 K M^-1/2 (symmetric, same spectrum as M^-1 K) of the contacts
// alive in the world: per contact K = kn b_n b_n^T + kt b_s b_s^T with b_n = (n, 0, -n, 0),
// b_s = (s, r_i, -s, r_j) on (x_i, y_i, th_i, x_j, y_j, th_j), the linearisation of the
// overlap and of u_s = (u_i - u_j).s + r_i th_i + r_j th_j (contact_kinematics.hpp). The
// geometric stiffness of the pre-stress, fn/d ~ kn delta/(2 r) = 5e-4 kn, is left out.
struct Spectrum {
  double w2_max = 0;       // largest eigenvalue of M^-1 K [1/s^2]
  double f_tangential = 0; // share of the mode's elastic energy in tangential springs
  double spin_same_sign = 0;  // fraction of mobile disks turning the way of the mean spin
  int iterations = 0;
};

Spectrum network_spectrum(const World& w) {
  const std::size_t n = w.n_grains();
  std::vector<int> dof(n, -1);
  int nd = 0;
  for (std::size_t k = 0; k < n; ++k) if (w.g.inv_mx[k] > 0) dof[k] = nd++;
  struct C { int i, j; double nx, ny, ri, rj, kn, kt; };
  std::vector<C> cs;
  for (std::size_t p = 0; p < w.pairs.size(); ++p) {
    const PairState ps = w.pair_state(p);
    if (ps.delta <= 0) continue;
    const index_t i = w.pairs.i[p], j = w.pairs.j[p];
    if (dof[i] < 0 && dof[j] < 0) continue;
    const auto& prm = w.params(i, j);
    cs.push_back({dof[i], dof[j], ps.nx, ps.ny, w.g.r[i], w.g.r[j], prm.normal.kn, prm.tangential.ks});
  }
  // scaled coordinates z = M^1/2 q: y = M^-1/2 K M^-1/2 z
  const double sm = 1.0 / std::sqrt(mass()), si = 1.0 / std::sqrt(0.5 * mass() * radius * radius);
  const std::size_t N = std::size_t(3 * nd);
  auto apply = [&](const std::vector<double>& z, std::vector<double>& y, double* et = nullptr, double* en = nullptr) {
    std::fill(y.begin(), y.end(), 0.0);
    double e_t = 0, e_n = 0;
    for (const auto& c : cs) {
      const double sx = -c.ny, sy = c.nx;
      double bn = 0, bs = 0;  // b . q with q = M^-1/2 z
      if (c.i >= 0) {
        const std::size_t o = 3 * std::size_t(c.i);
        bn += (c.nx * z[o] + c.ny * z[o + 1]) * sm;
        bs += (sx * z[o] + sy * z[o + 1]) * sm + c.ri * z[o + 2] * si;
      }
      if (c.j >= 0) {
        const std::size_t o = 3 * std::size_t(c.j);
        bn -= (c.nx * z[o] + c.ny * z[o + 1]) * sm;
        bs += -(sx * z[o] + sy * z[o + 1]) * sm + c.rj * z[o + 2] * si;
      }
      e_n += c.kn * bn * bn; e_t += c.kt * bs * bs;
      const double fn = c.kn * bn, ft = c.kt * bs;
      if (c.i >= 0) {
        const std::size_t o = 3 * std::size_t(c.i);
        y[o] += (fn * c.nx + ft * sx) * sm; y[o + 1] += (fn * c.ny + ft * sy) * sm; y[o + 2] += ft * c.ri * si;
      }
      if (c.j >= 0) {
        const std::size_t o = 3 * std::size_t(c.j);
        y[o] -= (fn * c.nx + ft * sx) * sm; y[o + 1] -= (fn * c.ny + ft * sy) * sm; y[o + 2] += ft * c.rj * si;
      }
    }
    if (et) *et = e_t;
    if (en) *en = e_n;
  };
  // a generic deterministic start (not the co-rotating mode itself, so that the answer is found, not given)
  std::vector<double> z(N), y(N);
  for (std::size_t d = 0; d < N; ++d) z[d] = std::sin(0.37 * double(d) + 0.2) + 0.5 * std::cos(1.91 * double(d));
  auto normalise = [](std::vector<double>& v) {
    double s = 0; for (double x : v) s += x * x;
    s = 1.0 / std::sqrt(s); for (double& x : v) x *= s;
  };
  normalise(z);
  Spectrum sp;
  double lambda = 0, prev = -1;
  // the top of the band is dense (neighbouring eigenvalues ~1 % apart): the Rayleigh
  // quotient converges as (l2/l1)^(2k); stop when it changes by less than 1e-12
  for (int it = 1; it <= 200000; ++it) {
    apply(z, y);
    double rq = 0; for (std::size_t d = 0; d < N; ++d) rq += z[d] * y[d];
    lambda = rq;
    z.swap(y);
    normalise(z);
    sp.iterations = it;
    if (it > 50 && std::fabs(lambda - prev) < 1e-12 * lambda) break;
    prev = lambda;
  }
  double et = 0, en = 0;
  apply(z, y, &et, &en);
  sp.w2_max = lambda;
  sp.f_tangential = et / (et + en);
  double mean = 0; for (int k = 0; k < nd; ++k) mean += z[3 * std::size_t(k) + 2];
  int same = 0; for (int k = 0; k < nd; ++k) same += (z[3 * std::size_t(k) + 2] * mean > 0);
  sp.spin_same_sign = double(same) / nd;
  return sp;
}

struct Diverged {};  // thrown from the hook to end a bisection trial early

struct Trial {
  double ke_ratio_max = 0;  // max kinetic energy over the initial one
  bool caught = false;      // InstabilityError thrown by the engine
  bool diverged = false;    // caught, or the kinetic energy grew past the trial's limit
  std::string message;
  long long step = -1;
  index_t grain = -1;
  double wall_s = 0;
};

// Runs the packing at dt for n_steps. ke_limit > 0 ends the run (diverged) once the kinetic
// energy exceeds ke_limit times its initial value; 0 leaves it to the engine's detection.
Trial run_packing(double dt, long long n_steps, double ke_limit, const ScenePatchPtr& patch,
                  Spectrum* spectrum = nullptr) {
  Scene s = packing_scene(dt);
  s.stages = {stage("vibrate", double(n_steps) * dt)};
  Trial tr;
  double ke0 = -1;
  auto hook = [&](const World& w) {
    if (ke0 < 0) {
      ke0 = w.kinetic_energy();
      if (spectrum) *spectrum = network_spectrum(w);
    }
    const double r = w.kinetic_energy() / ke0;
    tr.ke_ratio_max = std::max(tr.ke_ratio_max, r);
    if (ke_limit > 0 && !(r < ke_limit)) throw Diverged{};
  };
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run_in_memory(s, hook, patch);
  } catch (const InstabilityError& e) {
    tr.caught = tr.diverged = true;
    tr.message = e.what(); tr.step = e.step; tr.grain = e.grain;
  } catch (const Diverged&) {
    tr.diverged = true;
  }
  tr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return tr;
}

// The message a person reads must name the step and a grain (docs/running.md).
bool names_step_and_grain(const Trial& t) {
  return t.caught && t.grain >= 0 && t.message.find(fmt::format("step {}", t.step)) != std::string::npos &&
         t.message.find(fmt::format("grain {}", t.grain)) != std::string::npos;
}

// Stable runs are 20000 steps: about 4000 periods of the fastest mode (5 steps each) and
// tens of periods of the slowest (the lattice's lowest acoustic mode, a few hundred steps).
constexpr long long stable_steps = 20000;
// An unstable run grows by at least 1.38 per step at 1.05 x the limit (the root -1.38 of
// the characteristic polynomial at W = 2.205): from the perturbation to overflow in about
// 2300 steps; the run is given four times that.
constexpr long long unstable_steps = 10000;

Result stable_row(const std::string& q, double dt, const Trial& t) {
  // A stable linear scheme keeps a positive quadratic form constant (leapfrog) or lets it
  // decrease (the tangential increment of eq. 3.7 damps); the kinetic energy can exceed its
  // initial value only by the ratio of that form to the kinetic one, O(1) below the limit,
  // while an unstable mode multiplies it by >= 1.9 per step. Bounded: below 10 x.
  Result r = Result::compare(q, dt, t.ke_ratio_max, 1.0, 9.0, t.wall_s,
                             "max KE / KE(0) over 20000 steps; pass: < 10 and no instability error", true);
  r.pass = r.pass && !t.caught;
  return r;
}

Result caught_row(const std::string& q, double dt, const Trial& t) {
  return Result::compare(q, dt, names_step_and_grain(t) ? 1.0 : 0.0, 1.0, 0.0, t.wall_s,
                         t.caught ? "InstabilityError: " + t.message.substr(0, 120)
                                  : fmt::format("not caught; max KE / KE(0) = {:.3g}", t.ke_ratio_max), true);
}

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  const double dtc = dt_engine_scheme();
  const double f = opt.dt_factor;
  if (f != 1.0) {
    // the sweep: one run at f x the limit; stable below, caught above
    const double dt = f * dtc;
    const std::string q = fmt::format("{}_at_{}x_limit", f < 1 ? "stable" : "caught", f);
    out.push_back(f < 1 ? stable_row(q, dt, run_packing(dt, stable_steps, 0.0, opt.patch))
                        : caught_row(q, dt, run_packing(dt, unstable_steps, 0.0, opt.patch)));
    return out;
  }

  // 1. the spectrum of the live network, at the start of a stable run
  Spectrum sp;
  const Trial below = run_packing(0.95 * dtc, stable_steps, 0.0, opt.patch, &sp);
  const double dt_net = 2.0 / std::sqrt(sp.w2_max);
  // Tolerance 1 %: the frame of fixed disks clamps the co-rotating mode at the boundary, so
  // the top mode is a half sine over the 20 x 20 mobile disks, w^2 = 24 kt/m (1 - a^2 q^2 / 8)
  // with a^2 q^2 = pi^2 (1/21^2 + 1/18.2^2) = 0.05: dt 0.33 % above the bulk value.
  out.push_back(Result::compare("dt_crit_central_difference_network", dt_net, dt_net, dt_central_difference(), 0.01,
                                below.wall_s, fmt::format("2/sqrt(lambda_max(M^-1 K)) by power iteration ({} it.); "
                                                          "ref 0.408 sqrt(m/kn)", sp.iterations)));
  // The limiting mode is the co-rotating one (derived at the top of this file): its stiffness is tangential
  // but for the translation coupled in by the spin varying over the clamped frame (measured
  // 1 - f ~ 1e-5). Tolerance 1e-3: the bisection row below uses f through sqrt(1 + f), and
  // 1e-3 in f moves that prediction by 2.5e-4, within its own tolerance.
  out.push_back(Result::compare("tangential_energy_fraction_of_limiting_mode", dt_net, sp.f_tangential, 1.0, 1e-3,
                                below.wall_s, "share of the top eigenvector's elastic energy in tangential springs"));
  out.push_back(Result::compare("co_rotating_fraction_of_limiting_mode", dt_net, sp.spin_same_sign, 1.0, 0.0,
                                below.wall_s, "fraction of mobile disks whose spin has the sign of the mean", true));

  // 2. the engine's limit by bisection on dt: diverged = InstabilityError or KE x 100
  double lo = 0.9 * dtc, hi = 1.1 * dtc, bis_wall = 0;
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Trial t = run_packing(mid, 6000, 100.0, opt.patch);
    bis_wall += t.wall_s;
    (t.diverged ? hi : lo) = mid;
  }
  const double dt_measured = 0.5 * (lo + hi);
  const double f_t = spring_uses_integer_step_velocity ? sp.f_tangential : 0.0;
  const double dt_predicted = 2.0 / (std::sqrt(sp.w2_max) * std::sqrt(1.0 + f_t));
  // Tolerance 0.5 %: the bisection brackets to 0.2 x 2^-12 = 5e-5 of dtc; a trial 0.1 %
  // above the limit grows by 0.8 % per step in amplitude, so even a top mode holding 1e-3
  // of the initial energy passes 100 x the initial kinetic energy within ~900 of its 6000
  // steps: the bracket is right to 0.1 %. The prediction 2/(w sqrt(1+f)) is exact for a
  // mode that is an eigenvector of both spring matrices, here to O(1 - f) = 1e-5.
  out.push_back(Result::compare("dt_crit_engine_bisection", dt_measured, dt_measured, dt_predicted, 0.005, bis_wall,
                                "bisection of stable/unstable runs; ref 2/(w_max sqrt(1+f_t)) (eq. 2.20 + 3.7 scheme)"));

  // 3. just below and just above the engine's limit
  out.push_back(stable_row("stable_at_0.95x_limit", 0.95 * dtc, below));
  const Trial above = run_packing(1.05 * dtc, unstable_steps, 0.0, opt.patch);
  out.push_back(caught_row("caught_at_1.05x_limit", 1.05 * dtc, above));
  return out;
}

}  // namespace

Case case_critical_time_step() {
  Case c{"critical_time_step",
         "Hexagonal packing of equal disks (ks = kn, free rotation, no slip, no damping) held by a frame of fixed "
         "disks: network spectrum by power iteration against 0.408 sqrt(m/kn); the engine's limit by bisection; "
         "bounded at 0.95 x the limit, caught by the instability detection at 1.05 x.",
         "central-difference stability; limiting mode w^2 = 4 Z kt/m derived in the case; tangential spring of "
         "thesis eq. 3.7 with V_k of eq. 2.20",
         run_case};
  c.sweep_factors = {0.9, 0.95, 1.0, 1.05, 1.1};
  return c;
}

}  // namespace dem2d::verify
