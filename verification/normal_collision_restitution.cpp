// normal_collision_restitution: head-on collisions with the linear spring-dashpot (thesis
// eq. 2.5), disk-disk (equal and unequal masses) and disk-wall, for damping ratios 0.05,
// 0.3, 0.8 and 1.5. References: clipped force, Schwager and Poeschel,
// Granular Matter 9 (2007) 465, eq. 21: w t_c = pi - atan2(2 beta w, w^2 - beta^2) for
// zeta < 1, t_c = ln((beta + W)/(beta - W))/W for zeta > 1, e = exp(-beta t_c); unclipped
// force: t_c = pi/w, e = exp(-pi zeta/sqrt(1 - zeta^2)). Momentum of a pair: to round-off.
#include "verification/case_support.hpp"
#include "verification/restitution_reference.hpp"
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

struct Outcome { double e, tc, momentum_error, wall_s, dt; };

// Two disks (or one disk and a wall when r2 == 0) approaching at relative speed v0 = 0.1 m/s.
Outcome collide(double r1, double r2, double zeta, bool clip, double dt_factor, Restitution& ref, const ScenePatchPtr& patch) {
  const double rho = 2600, kn = 1.2e7, v0 = 0.1;
  const double m1 = rho * pi * r1 * r1, m2 = r2 > 0 ? rho * pi * r2 * r2 : 0.0;
  const double ms = r2 > 0 ? m1 * m2 / (m1 + m2) : m1;
  ContactParams c;
  c.normal = {kn, 2 * zeta * std::sqrt(kn * ms)};
  ref = clip ? restitution_clipped(kn, c.normal.nu_n, ms) : restitution_unclipped(kn, c.normal.nu_n, ms);
  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::none;
  s.clip_normal = clip;
  s.neighbour = NeighbourKind::all_pairs;
  // 400 steps per reference contact duration at the default, times the ladder factor
  s.time_step.dt = dt_factor * ref.tc / 400.0;
  const double gap = 1e-6;
  if (r2 > 0) {
    s.grains.inline_grains = {grain(0, 0, r1, v0 * m2 / (m1 + m2)), grain(r1 + r2 + gap, 0, r2, -v0 * m1 / (m1 + m2))};
  } else {
    s.grains.inline_grains = {grain(0, 0, r1, v0)};
    s.walls.push_back(wall("w", Vec2(r1 + gap, -1), Vec2(r1 + gap, 1), c));
  }
  s.stages = {stage("collide", gap / v0 + 2.0 * ref.tc + 20 * s.time_step.dt)};
  double t_in = -1, t_out = -1, p0 = 0, pmax_err = 0, last_rel = 0;
  bool first = true;
  double prev_delta = -gap, prev_t = 0;
  auto hook = [&](const World& w) {
    const double vx1 = vel_x(w, 0), vx2 = r2 > 0 ? vel_x(w, 1) : 0.0;
    const double p = m1 * vx1 + m2 * vx2;
    if (first) { p0 = p; first = false; }
    if (r2 > 0) pmax_err = std::max(pmax_err, std::fabs(p - p0) / (m1 * v0));
    last_rel = r2 > 0 ? vx2 - vx1 : -vx1;
    const double delta = r2 > 0 ? (r1 + r2) - (w.g.x[1] - w.g.x[0]) : (w.g.x[0] + r1) - (r1 + gap);
    // the clipped contact ends when the force first vanishes, the unclipped one when the
    // overlap does; both located between steps by linear interpolation
    const double f = kn * delta + c.normal.nu_n * (r2 > 0 ? vx1 - vx2 : vx1);
    static thread_local double prev_f = 0;
    if (t_in < 0 && delta > 0) t_in = prev_t + (w.t - prev_t) * (0 - prev_delta) / (delta - prev_delta);
    else if (t_in >= 0 && t_out < 0) {
      if (clip && f <= 0) t_out = prev_t + (w.t - prev_t) * prev_f / (prev_f - f);
      if (!clip && delta <= 0) t_out = prev_t + (w.t - prev_t) * (0 - prev_delta) / (delta - prev_delta);
    }
    prev_delta = delta; prev_t = w.t; prev_f = f;
  };
  Outcome o{};
  o.wall_s = run_in_memory(s, hook, patch);
  o.dt = s.time_step.dt;
  o.e = last_rel / v0;
  o.tc = t_out - t_in;
  o.momentum_error = pmax_err;
  return o;
}

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  struct Pair { const char* name; double r1, r2; };
  const Pair pairs[] = {{"disk_disk_equal", 1e-3, 1e-3}, {"disk_disk_unequal", 1e-3, 0.5e-3}, {"disk_wall", 1e-3, 0.0}};
  for (bool clip : {true, false})
    for (double zeta : {0.05, 0.3, 0.8, 1.5}) {
      if (!clip && zeta >= 1.0) continue;  // the unclipped formula holds for zeta < 1
      for (const auto& pr : pairs) {
        Restitution ref{};
        const Outcome o = collide(pr.r1, pr.r2, zeta, clip, opt.dt_factor, ref, opt.patch);
        const std::string tag = fmt::format("{}_{}_zeta{}", clip ? "clipped" : "unclipped", pr.name, zeta);
        // Tolerance: the leapfrog velocity estimate of eq. 2.20 makes the damping force first
        // order in dt, so e and t_c carry errors of about C dt/t_c with C <= 4 over these
        // damping ratios (seen in the sweep); at the default dt = t_c/400 that is 1 %.
        const double tol = 0.01;
        const char* src = clip ? "Schwager-Poeschel 2007 eq. 21" : "exp(-pi zeta/sqrt(1-zeta^2)), pi/w";
        out.push_back(Result::compare("e_" + tag, o.dt, o.e, ref.e, tol, o.wall_s, src));
        out.push_back(Result::compare("tc_" + tag, o.dt, o.tc, ref.tc, tol, o.wall_s, src));
        if (pr.r2 > 0)
          out.push_back(Result::compare("momentum_" + tag, o.dt, o.momentum_error, 0.0, 1e-12, o.wall_s,
                                        "max |p - p0| / (m1 v0): round-off", true));
      }
    }
  return out;
}

}  // namespace

Case case_normal_collision_restitution() {
  return {"normal_collision_restitution",
          "Head-on collisions (disk-disk equal and unequal masses, disk-wall) with the linear spring-dashpot, "
          "damping ratios 0.05, 0.3, 0.8, 1.5, clipped and unclipped force: restitution, contact duration, momentum.",
          "Schwager and Poeschel, Granular Matter 9 (2007) 465, eq. 21; unclipped: the damped harmonic oscillator",
          run_case};
}

}  // namespace dem2d::verify
