// three_grain_k0: the symmetric three-grain assembly of thesis 4.5.3-4.5.5 (Figs. 4.10-4.13).
// Two bottom grains on a floor, held apart by two fixed smooth side walls, carry a top grain;
// a servo-controlled top plate loads it to sigma_v = 10 kPa, then through an oedometric
// cycle 10 -> 100 -> 10 kPa in 10 kPa steps (gravity off, Table 3.3, r = 1 mm). At the end
// of every step (at equilibrium) K0 = sigma_xx/sigma_yy of the Love-Weber stress of the two
// grain-grain contacts (thesis eq. 4.7, 4.9) and F = Phi_xx/Phi_yy of their fabric (eq. 4.8)
// are compared with
//  - frictionless grains: K0 = F = cot^2(alpha), alpha the angle of the contact normals to
//    the horizontal (thesis 4.5.4, eq. 4.10-4.11), the same on loading and unloading;
//  - every mu: a quasi-static reference, the static equilibrium of the same linear springs
//    solved by Newton's method along the load path in small increments, with the contact's
//    tangential spring integrated and capped at mu Fn as the visco-elastic law does (thesis
//    eq. 2.9-2.12). It gives alpha(sigma_v) (hence K0 and F) without friction, and the loop
//    with friction: locked and sliding branches, unloading K0 above loading K0 (thesis
//    4.5.4b and the branch description of 4.5.5).
// Choices where the thesis is silent (stated in the report):
//  - The side walls are fixed from the start, 2.15 r from the axis, so the bottom grains sit
//    0.3 r apart and alpha starts at 54.9 deg (cos alpha = 1.15/2). An isotropic servo on the
//    side walls cannot hold them apart: for this assembly sigma_h = sigma_v would need the
//    side thrust Fn cos(alpha) to match 10 kPa over the height, which is about 2.4 times what
//    the top grain produces, so the bottom grains would close on each other. Stage 1 is
//    therefore the top plate at 10 kPa with the side walls fixed.
//  - Rotations are locked. With smooth walls the only torque on a bottom grain is that of the
//    grain-grain friction force, so a free bottom grain would roll until that force vanished
//    and friction would have no effect at equilibrium; the thesis's force diagrams (Fig.
//    4.10b-c) keep the friction force, which needs the grains not to roll.
//  - All walls are frictionless; the grain-grain law is the one-mu visco-elastic law of
//    chapter 4 with mu = 0, 0.02, 0.4 (mu = 0 during stage 1, so the cycle starts with no
//    tangential force, as after the thesis's frictionless isotropic confinement).
#include "verification/three_grain_k0.hpp"

#include "measure/fabric_tensor.hpp"
#include "measure/stress_tensor.hpp"
#include "verification/case_support.hpp"
#include <Eigen/Dense>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace three_grain {

std::vector<double> load_path() {
  std::vector<double> p = {10e3};
  for (int k = 2; k <= 10; ++k) p.push_back(k * 10e3);
  for (int k = 9; k >= 1; --k) p.push_back(k * 10e3);
  return p;
}

Point measure_contacts(const std::vector<ContactRecord>& cs) {
  std::vector<ContactRecord> gg;
  for (const auto& c : cs) if (!c.is_wall()) gg.push_back(c);
  Point p;
  if (gg.empty()) return p;
  // any positive area: K0 is a ratio (the wall-enclosed box would give the same K0)
  const Mat2 sigma = measure::average_stress(gg, 1.0, false);
  const Mat2 phi = measure::fabric_tensor(gg);
  p.k0 = sigma(0, 0) / sigma(1, 1);
  p.f = measure::anisotropy_ratio(phi);
  double a = 0, mob = 0;
  for (const auto& c : gg) {
    a += std::atan2(std::fabs(c.normal.y()), std::fabs(c.normal.x()));
    mob += std::fabs(c.ft) / c.fn;
  }
  p.alpha = a / double(gg.size());
  p.cot2 = 1.0 / (std::tan(p.alpha) * std::tan(p.alpha));
  p.mobilised = mob / double(gg.size());
  return p;
}

// ---------------------------------------------------------------------------------------
// Quasi-static reference. Unknowns q = (xb, yb, yt): the right bottom grain at (xb, yb), the
// top grain at (0, yt); the left grain mirrors the right one. Contact (bottom i, top j) as in
// the engine: n = (T - B)/|T - B|, s = n turned +90 deg, Fn = kn (2r - |T - B|), tangential
// force on the bottom grain ft = -ks D along s with D = sum (dB - dT).s (thesis eq. 3.7),
// capped at mu Fn (eq. 2.11-2.12: the spring then holds exactly mu Fn). Walls: linear springs
// kn, frictionless; the plate pushes the top grain down with sigma_v times the width.
namespace {
struct QuasiStatic {
  ContactParams c;
  double mu = 0;
  Eigen::Vector3d q;  // current equilibrium
  double D = 0;       // tangential spring of the right contact (the left one mirrors it)

  struct Eval {
    Eigen::Vector3d residual;
    double D_new, fn, ft;
    Vec2 n;
  };

  Eval evaluate(const Eigen::Vector3d& x, double load) const {
    const Vec2 B(x(0), x(1)), T(0.0, x(2));
    const Vec2 d = T - B;
    const double len = d.norm();
    const Vec2 n = d / len, s(-n.y(), n.x());
    // every contact stays closed along the path (fn > 0 in the simulation), so the springs
    // are written without the clip, which keeps the residual smooth for Newton
    const double fn = c.normal.kn * (2 * radius - len);
    // increment of the relative tangential displacement, along s at the mid configuration
    // (midpoint rule: the sum converges as 1/sub^2)
    const Vec2 B0(q(0), q(1)), T0(0.0, q(2));
    const Vec2 nm = ((T - B) + (T0 - B0)).normalized(), sm(-nm.y(), nm.x());
    double Dn = D + ((B - B0) - (T - T0)).dot(sm);
    double ft = -c.tangential.ks * Dn;
    const double cap = mu * fn;
    if (std::fabs(ft) > cap) { ft = (ft > 0 ? 1.0 : -1.0) * cap; Dn = -ft / c.tangential.ks; }
    const Vec2 on_b = -fn * n + ft * s;  // force on the bottom grain from the top grain
    Eval e;
    e.residual(0) = on_b.x() - c.normal.kn * (x(0) + radius - x_wall);  // side wall
    e.residual(1) = on_b.y() + c.normal.kn * (radius - x(1));           // floor
    e.residual(2) = -2.0 * on_b.y() - load * width;                                  // top grain
    e.D_new = Dn; e.fn = fn; e.ft = ft; e.n = n;
    return e;
  }

  // Newton from the last equilibrium to the one at sigma_v = load (scaled residuals).
  void solve(double load) {
    Eigen::Vector3d x = q;
    for (int it = 0; it < 60; ++it) {
      const Eval e = evaluate(x, load);
      if (e.residual.cwiseAbs().maxCoeff() < 1e-11 * load * width) break;
      Eigen::Matrix3d J;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d xp = x;
        const double h = 1e-12;  // [m]: overlaps are ~1e-5 m, positions ~1e-3 m
        xp(k) += h;
        J.col(k) = (evaluate(xp, load).residual - e.residual) / h;
      }
      x -= J.partialPivLu().solve(e.residual);
    }
    const Eval e = evaluate(x, load);
    D = e.D_new;
    q = x;
  }

  Point point(double load) const {
    const Eval e = evaluate(q, load);
    const Vec2 s(-e.n.y(), e.n.x());
    const Vec2 on_top = e.fn * e.n - e.ft * s;  // force by the bottom grain on the top grain
    const Vec2 l = (2 * radius - e.fn / c.normal.kn) * e.n;
    Point p;
    // both contacts mirror each other: sigma_xx/sigma_yy of one is that of the pair
    p.k0 = (on_top.x() * l.x()) / (on_top.y() * l.y());
    p.f = e.n.x() * e.n.x() / (e.n.y() * e.n.y());
    p.alpha = std::atan2(std::fabs(e.n.y()), std::fabs(e.n.x()));
    p.cot2 = 1.0 / (std::tan(p.alpha) * std::tan(p.alpha));
    p.mobilised = std::fabs(e.ft) / e.fn;
    return p;
  }
};

}  // namespace

// Reference points at the end of every stage of the path: stage 1 frictionless, then mu.
std::vector<Point> reference_path(const ContactParams& c, double mu, std::vector<RefPoint>* dense) {
  QuasiStatic qs;
  qs.c = c;
  qs.mu = 0.0;
  // start from the touching geometry
  qs.q = Eigen::Vector3d(half_gap, radius, radius + std::sqrt(4 * radius * radius - half_gap * half_gap));
  const auto path = load_path();
  std::vector<Point> out;
  // load increments per stage; the sum converges as 1/sub^2 (100 and 1600 increments give
  // the same K0 to 1e-11 on the locked branches)
  const int sub = 200;
  double prev = 0.0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k == 1) qs.mu = mu;
    for (int i = 1; i <= sub; ++i) {
      const double load = prev + (path[k] - prev) * double(i) / sub;
      qs.solve(load);
      if (dense) dense->push_back({load, k, k < n_load, qs.point(load)});
    }
    prev = path[k];
    out.push_back(qs.point(path[k]));
  }
  return out;
}

// ---------------------------------------------------------------------------------------
Run simulate(const CycleOptions& o) {
  const double mu = o.mu, dt_factor = o.dt_factor, max_speed = o.max_speed, stage_s = o.stage_s;
  ContactParams c = table_3_3();
  c.tangential.mu_s = c.tangential.mu_k = 0.0;  // frictionless confinement (stage 1)
  ContactParams smooth = table_3_3();
  smooth.tangential.mu_s = smooth.tangential.mu_k = 0.0;
  Scene s = base_scene(c);
  s.tangential = TangentialLawKind::visco_elastic;
  s.groups[0].lock_rotation = true;
  s.time_step.eps = 0.02 * dt_factor;  // thesis eq. 2.27, eps = 1/50 at the default
  const double yt = radius + std::sqrt(4 * radius * radius - half_gap * half_gap);
  s.grains.inline_grains = {grain(-half_gap, radius, radius), grain(half_gap, radius, radius), grain(0.0, yt, radius)};
  s.walls.push_back(wall("floor", Vec2(-x_wall, 0), Vec2(x_wall, 0), smooth));
  s.walls.push_back(wall("left", Vec2(-x_wall, 0), Vec2(-x_wall, 10 * radius), smooth));
  s.walls.push_back(wall("right", Vec2(x_wall, 0), Vec2(x_wall, 10 * radius), smooth));
  WallSpec top = wall("top", Vec2(-x_wall, yt + radius + 1e-6), Vec2(x_wall, yt + radius + 1e-6), smooth);
  top.motion = WallMotionKind::servo;
  top.servo.target_stress = 10e3;
  top.servo.direction = Vec2(0, -1);
  top.servo.between = {"left", "right"};
  top.servo.max_speed = max_speed;
  // Servo gain. walls/wall_motion.cpp moves the plate by alpha F_err / (kn n) per step,
  // which counts the contact spring but not its dashpot: a speed change dv also changes the
  // plate force at once by nu_n dv, so the loop gain is alpha (1 + nu_n / (kn dt)), which is
  // 3.8 for the default alpha = 0.5 with the thesis's nu_n and eps = 1/50 (nu_n/(kn dt) =
  // 2 zeta/eps = 6.6): the plate then chatters at +-max_speed and its force is off by
  // +-nu_n max_speed (about 20 Pa here), and the mean load by about 1 Pa. A gain of
  // 0.25 kn dt / (kn dt + nu_n) keeps the loop gain at 0.25 for every step of the ladder.
  const double dt = s.time_step.eps * std::sqrt(2600.0 * pi * radius * radius / c.normal.kn);  // eq. 2.27
  s.time_step.dt = dt;
  top.servo.alpha = 0.25 * c.normal.kn * dt / (c.normal.kn * dt + c.normal.nu_n);
  s.walls.push_back(top);
  const auto path = load_path();
  std::vector<long long> stage_end;  // last step of each stage
  {
    StageSpec st = stage("confine", 2 * stage_s);
    s.stages.push_back(st);
    for (std::size_t k = 1; k < path.size(); ++k) {
      StageSpec sk = stage(fmt::format("{}_{}kPa", k < 10 ? "load" : "unload", path[k] / 1e3), stage_s);
      sk.changes.push_back({"walls.top.servo.target_stress", {path[k]}});
      if (k == 1) {
        sk.changes.push_back({"materials.m.mu_s", {mu}});
        sk.changes.push_back({"materials.m.mu_k", {mu}});
      }
      s.stages.push_back(sk);
    }
  }
  Run run;
  std::size_t next = 0;
  long long end_step = -1;
  auto hook = [&](const World& w) {
    run.dt = w.dt;
    if (end_step < 0) {
      // stage k runs llround(duration/dt) steps (simulation.cpp, stage_done)
      long long acc = 0;
      for (const auto& st : s.stages) { acc += std::llround(st.end.duration / w.dt); stage_end.push_back(acc - 1); }
      end_step = 0;
    }
    if (next < stage_end.size() && w.step == stage_end[next]) {
      run.points.push_back(measure_contacts(w.contact_records(false)));
      for (const Wall& pl : w.walls)
        if (pl.name == "top") run.sigma_v.push_back(-pl.force.dot(pl.servo.direction) / width);
      if (o.keep_states) {
        State st;
        st.grains = w.g;
        for (const Wall& pl : w.walls) st.walls.push_back({pl.a, pl.b});
        st.contacts = w.contact_records(false);
        run.states.push_back(std::move(st));
      }
      ++next;
    }
    if (o.trace_every > 0 && w.step % o.trace_every == 0) {
      run.trace_t.push_back(w.t);
      for (const Wall& pl : w.walls)
        if (pl.name == "top") run.trace_sigma_v.push_back(-pl.force.dot(pl.servo.direction) / width);
      run.trace.push_back(measure_contacts(w.contact_records(false)));
    }
  };
  run.wall_s = run_in_memory(s, hook, o.patch);
  return run;
}

}  // namespace three_grain

namespace {

using namespace three_grain;

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  const auto path = load_path();
  // n_load = 10: path[0..9] loading (10..100 kPa), path[9..18] unloading
  // Stages of 25 ms (the confinement 50 ms); the plate speed is capped at 0.5 mm/s, so each
  // 10 kPa step is a ramp of at most 19 ms (plate travel about 9.5 um), slow against the
  // contact periods (0.2 ms), and then at least 6 ms to settle (normal decay time
  // 1/(zeta w) = 0.4 ms).
  const double stage_s = 0.025, vmax = 5e-4;
  // Tolerances.
  //  Frictionless: the equilibrium depends on sigma_v alone, so the run must land on the
  //  reference to round-off (seen: <= 2e-14 over the dt ladder): 1e-10.
  //  With friction the state depends on the path: the dynamic run slips under forces that
  //  differ from the static ones by the damping and inertial forces of the ramp, and the
  //  locked branches keep that difference. The error is first order in the plate speed
  //  (rate study: K0 errors 2.4e-3 at 2 mm/s, 5.9e-4 at 0.5 mm/s; F 1.7e-5 and 4.2e-6) and
  //  is at most 7e-4 (K0) and 5.3e-6 (F) over the dt ladder at 0.5 mm/s: 1.5e-3 and 2e-5.
  const double tol_smooth = 1e-10, tol_k0 = 1.5e-3, tol_f = 2e-5;
  double noise = 0;  // frictionless same-path mismatch, the numerical noise of K0
  double min_ref_gap = 1e300;
  for (double mu : {0.0, 0.02, 0.4}) {
    CycleOptions ro;
    ro.mu = mu;
    ro.dt_factor = opt.dt_factor;
    ro.max_speed = vmax;
    ro.stage_s = stage_s;
    ro.patch = opt.patch;
    const Run run = simulate(ro);
    const auto ref = reference_path(table_3_3(), mu);
    if (run.points.size() != path.size()) {
      out.push_back(Result::compare(fmt::format("stages_recorded_mu{}", mu), run.dt, double(run.points.size()),
                                    double(path.size()), 0.0, run.wall_s, "the run stopped early"));
      continue;
    }
    const double tk = mu == 0 ? tol_smooth : tol_k0, tf = mu == 0 ? tol_smooth : tol_f;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const std::string tag = fmt::format("mu{}_{}{:03.0f}kPa", mu, k == 0 ? "start" : (k < n_load ? "load" : "unload"),
                                          path[k] / 1e3);
      const std::string at = fmt::format(" (plate {:.2f} kPa; ref alpha {:.4f} deg, |Ft|/Fn {:.4f})",
                                         run.sigma_v[k] / 1e3, ref[k].alpha * 180 / pi, ref[k].mobilised);
      out.push_back(Result::compare("K0_" + tag, run.dt, run.points[k].k0, ref[k].k0, tk, run.wall_s,
                                    "quasi-static equilibrium of the same springs, Love-Weber eq. 4.9" + at));
      out.push_back(Result::compare("F_" + tag, run.dt, run.points[k].f, ref[k].f, tf, run.wall_s,
                                    "quasi-static equilibrium, F = Phi_xx/Phi_yy eq. 4.8" + at));
    }
    if (mu == 0) {
      double dk = 0, df = 0;
      for (const auto& p : run.points) {
        dk = std::max(dk, std::fabs(p.k0 - p.cot2) / p.cot2);
        df = std::max(df, std::fabs(p.f - p.cot2) / p.cot2);
      }
      // eq. 4.10-4.11 are exact for normal forces on mirrored contacts: round-off (seen
      // <= 9e-16), 1e-12
      out.push_back(Result::compare("K0_eq_cot2alpha_mu0_max", run.dt, dk, 0.0, 1e-12, run.wall_s,
                                    "max |K0 - cot^2 alpha| / cot^2 alpha over the cycle, eq. 4.10", true));
      out.push_back(Result::compare("F_eq_cot2alpha_mu0_max", run.dt, df, 0.0, 1e-12, run.wall_s,
                                    "max |F - cot^2 alpha| / cot^2 alpha over the cycle, eq. 4.11", true));
      for (std::size_t k = 0; k < n_load - 1; ++k)
        noise = std::max(noise, std::fabs(run.points[path.size() - 1 - k].k0 - run.points[k].k0));
      // same path: loading and unloading K0 at equal sigma_v, to round-off as the K0 rows
      out.push_back(Result::compare("K0_same_path_mu0_max_gap", run.dt, noise, 0.0, tol_smooth, run.wall_s,
                                    "max |K0_unload - K0_load| at equal sigma_v 10..90 kPa (thesis 4.5.4a)", true));
    } else {
      // The loop: K0_unload - K0_load at every sigma_v of both branches; the smallest gap
      // against the reference's. Its tolerance follows from that of the two K0 it subtracts:
      // tol_k0 (K0_u + K0_l) / gap. A wrong sign fails it.
      double min_gap = 1e300, min_ref = 1e300, gap_tol = 0;
      for (std::size_t k = 0; k < n_load - 1; ++k) {
        const std::size_t u = path.size() - 1 - k;
        const double gr = ref[u].k0 - ref[k].k0;
        min_gap = std::min(min_gap, run.points[u].k0 - run.points[k].k0);
        if (gr < min_ref) { min_ref = gr; gap_tol = tol_k0 * (ref[u].k0 + ref[k].k0) / gr; }
      }
      min_ref_gap = std::min(min_ref_gap, min_ref);
      out.push_back(Result::compare(fmt::format("K0_loop_min_gap_mu{}", mu), run.dt, min_gap, min_ref, gap_tol,
                                    run.wall_s, "min over sigma_v = 10..90 kPa of K0_unload - K0_load (> 0: a loop, "
                                    "thesis 4.5.4b)"));
      // Mobilised friction |Ft|/Fn: mu on the sliding branches, below on the locked ones
      // (thesis 4.5.5, branches 1-4). Absolute error. The same rate effect: when a ramp
      // stops, the contact sticks a little inside the cone (seen: 2.8e-4 for both mu at
      // 0.5 mm/s); 1e-3.
      double dm = 0;
      for (std::size_t k = 1; k < path.size(); ++k)
        dm = std::max(dm, std::fabs(run.points[k].mobilised - ref[k].mobilised));
      out.push_back(Result::compare(fmt::format("mobilised_friction_mu{}_max", mu), run.dt, dm, 0.0, 1e-3,
                                    run.wall_s, "max over the cycle of | |Ft|/Fn - reference |", true));
    }
  }
  // The loop gaps must stand far above the numerical noise of K0 (the frictionless
  // mismatch): ask the noise to be below 1e-3 of the smallest reference gap.
  out.push_back(Result::compare("K0_noise_over_min_loop_gap", 0.0, noise / min_ref_gap, 0.0, 1e-3, 0.0,
                                "frictionless same-path mismatch / smallest reference loop gap", true));
  return out;
}

}  // namespace

Case case_three_grain_k0() {
  Case c{"three_grain_k0",
         "Symmetric three-grain assembly under an oedometric cycle 10-100-10 kPa (servo top plate, fixed smooth side "
         "walls): K0 and F of the grain-grain contacts equal cot^2(alpha) on one path without friction, and follow the "
         "quasi-static loop with mu = 0.02 and 0.4 (unloading K0 above loading K0).",
         "thesis 4.5.3-4.5.5, eq. 4.7-4.11, Figs. 4.10-4.13",
         run_case};
  return c;
}

}  // namespace dem2d::verify
