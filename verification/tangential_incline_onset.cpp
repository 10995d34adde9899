// tangential_incline_onset: thesis 3.5.3, Fig. 3.13-3.15. One grain (r = 2 mm, Table 3.2,
// rotation locked: translation only) rests on a plate (a wall segment) that turns about a
// pivot under the grain at a constant angular speed until tan(beta) = mu_s, and is then held.
// Stick-slip law (thesis eq. 3.5-3.8). References (thesis 3.5.3):
//   - before the onset the friction force is the reaction to the driving component of the
//     weight, Fs = P sin(beta), P = m g;
//   - sliding starts when tan(beta) = mu_s;
//   - in steady sliding (stick no longer resolved, every step slips) Fs = (2 mu_k - mu_s) Fn,
//     so the acceleration along the plate is g (sin beta - (2 mu_k - mu_s) cos beta).
//
// Quasi-static rotation: omega = 0.5 rad/s, so the plate reaches atan(0.5) in 0.93 s. The
// grain then moves with the plate point under it, at a distance of about r from the pivot:
// its acceleration r omega^2 = 5e-4 m/s^2 is 5e-5 of g, the size of the inertial departure
// from P sin(beta) and from the onset at tan(beta) = mu_s. The contact point travels up the
// plate by r beta (the grain does not turn while the normal does), 0.9 mm: the plate is
// 10 cm long, and the grain slides down by about 1.6 mm in the 0.06 s hold.
#include "verification/tangential_incline_onset.hpp"

#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

InclineRun incline_run(double dt_factor, double hold_s, const ScenePatchPtr& patch) {
  const ContactParams c = table_3_2();
  InclineRun o;
  const double rho = o.rho, r = o.r, g = o.g, omega = o.omega;
  const double kn = c.normal.kn, mu_s = c.tangential.mu_s;
  const double m = rho * pi * r * r, P = m * g;
  const double beta_onset = std::atan(mu_s);
  o.m = m; o.P = P; o.mu_s = mu_s; o.mu_k = c.tangential.mu_k;

  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::stick_slip;
  s.gravity = Vec2(0.0, -g);
  s.groups[0].lock_rotation = true;
  s.time_step.eps = 0.02 * dt_factor;  // dt = 1.04e-6 s at the default (thesis eq. 2.27)
  s.grains.inline_grains = {grain(0.0, r - P / kn, r)};  // at its equilibrium overlap
  WallSpec plate = wall("plate", Vec2(-0.05, 0.0), Vec2(0.05, 0.0), c);
  plate.motion = WallMotionKind::rotate;
  plate.pivot = Vec2(0.0, 0.0);
  plate.omega = omega;
  s.walls.push_back(plate);
  StageSpec tilt = stage("tilt", 0.0);
  tilt.end.quantity = "walls.plate.angle";
  tilt.end.compare = Compare::above;
  tilt.end.value = beta_onset;
  tilt.end.max_duration = 2.0 * beta_onset / omega;  // a guard; the angle ends the stage
  StageSpec hold = stage("hold", hold_s);
  hold.changes.push_back({"walls.plate.omega", {0.0}});
  s.stages = {tilt, hold};

  auto hook = [&](const World& w) {
    o.dt = w.dt;
    const Wall& pl = w.walls[0];
    const bool touching = !w.cw.fn.empty();
    const Vec2 t_hat = pl.unit();
    // s = n turned +90 deg with n from the grain down to the plate: s is the up-slope unit
    // vector, so ft > 0 is friction holding the grain against gravity.
    o.rows.push_back({w.t, pl.angle, touching ? w.cw.ft[0] : 0.0, touching ? w.cw.fn[0] : 0.0,
                      vel_x(w, 0) * t_hat.x() + vel_y(w, 0) * t_hat.y(), touching && w.cw.slip[0] != 0});
  };
  o.wall_s = run_in_memory(s, hook, patch);
  return o;
}

namespace {

std::vector<Result> run_case(const Options& opt) {
  const InclineRun run = incline_run(opt.dt_factor, 0.06, opt.patch);
  const double r = run.r, g = run.g, omega = run.omega;
  const double mu_s = run.mu_s, mu_k = run.mu_k, m = run.m, P = run.P;
  const std::vector<InclineRow>& rows = run.rows;
  using Row = InclineRow;
  const double dt = run.dt, wall_s = run.wall_s;
  std::vector<Result> out;

  // End of the tilt: the first row at which the plate angle has stopped growing.
  std::size_t k_stop = rows.size();
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].beta == rows[k - 1].beta) { k_stop = k - 1; break; }
  const double beta_hold = rows[std::min(k_stop, rows.size() - 1)].beta;

  // 1. Before the onset: Fs = P sin(beta) (thesis 3.5.3). The first 0.05 s are left out: the
  // plate starts turning at once, which excites the tangential and normal contact oscillators
  // (both decay in about 2 ms, zeta = 0.03, so after 0.05 s they are e^-25 smaller).
  // Derived here: a sticking grain that does not turn keeps its centre at c = r beta t + r n
  // (t along the plate, n its normal; the contact point moves up by r beta), so it accelerates
  // by r omega^2 (n - beta t), and the friction that holds it is P sin(beta) - m r omega^2 beta.
  // Against the thesis's P sin(beta) the tolerance is that inertial term, r omega^2 / g times
  // beta / sin(beta) <= 5.3e-5, with a margin (2e-4); against the refined value what is left
  // is the lag of the contact oscillators behind the load, of order (omega / w_t)^2 = 1e-9
  // (w_t = sqrt(ks/m)), so 1e-7.
  double dev = 0, dev_refined = 0;
  for (std::size_t k = 0; k < k_stop; ++k) {
    if (rows[k].t < 0.05) continue;
    const double ref = P * std::sin(rows[k].beta);
    const double ref_refined = ref - m * r * omega * omega * rows[k].beta;
    dev = std::max(dev, std::fabs(rows[k].ft - ref) / ref);
    dev_refined = std::max(dev_refined, std::fabs(rows[k].ft - ref_refined) / ref_refined);
  }
  out.push_back(Result::compare("friction_vs_P_sin_beta_max_rel_dev", dt, dev, 0.0, 2e-4, wall_s,
                                "max |Fs - P sin beta| / (P sin beta) while turning, t > 0.05 s", true));
  out.push_back(Result::compare("friction_vs_P_sin_beta_inertial_max_rel_dev", dt, dev_refined, 0.0, 1e-7, wall_s,
                                "max |Fs - (P sin beta - m r omega^2 beta)| / ref while turning, t > 0.05 s", true));

  // Mobilised friction when the plate stops at tan(beta) = mu_s. With the inertial terms above
  // (normal: Fn = m g cos(beta) + m r omega^2) Fs / (mu_s Fn) is
  // (sin b - r omega^2 b / g) / (mu_s (cos b + r omega^2 / g)) = 1 - 1.1e-4 at tan(b) = mu_s;
  // tolerance 1e-6 for the oscillator lag (1e-9) and the angle step omega dt (5e-7 rad).
  if (k_stop > 0 && k_stop < rows.size()) {
    const Row& q = rows[k_stop - 1];
    const double e = r * omega * omega / g;
    const double ref = (std::sin(q.beta) - e * q.beta) / (mu_s * (std::cos(q.beta) + e));
    out.push_back(Result::compare("mobilised_friction_at_stop", dt, q.ft / (mu_s * q.fn), ref, 1e-6, wall_s,
                                  "Fs / (mu_s Fn) on the last turning step, with the inertial terms"));
  }

  // 2. Onset: the angle at the first slip. It cannot be below atan(mu_s) by more than the
  // inertial terms (1.1e-4) nor above the held angle, which exceeds atan(mu_s) by at most
  // omega dt; tolerance 2e-4 on tan(beta) / mu_s. (At the stop the grain keeps its normal
  // velocity r beta omega away from the plate, so the normal force drops and the contact,
  // already at its threshold, slips at once: the thesis's transition phase.)
  std::size_t k_slip = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k) if (rows[k].slip) { k_slip = k; break; }
  const double beta_slip = k_slip < rows.size() ? rows[k_slip].beta : 0.0;
  out.push_back(Result::compare("tan_beta_at_first_slip", dt, std::tan(beta_slip), mu_s, 2e-4, wall_s,
                                fmt::format("mu_s; first slip {} steps after the plate stopped",
                                            (long long)k_slip - (long long)k_stop)));

  // 3. Steady sliding: the rows from the last stick to the end all slip. Fit the velocity
  // along the plate over those rows later than 0.02 s into the hold (the normal bounce caused
  // by the sudden stop, zeta_n = 0.033, has decayed by e^-12 by then).
  std::size_t k_last_stick = k_stop;
  for (std::size_t k = k_stop; k < rows.size(); ++k) if (!rows[k].slip) k_last_stick = k;
  const double t_from = std::max(rows[k_last_stick].t, rows[std::min(k_stop, rows.size() - 1)].t + 0.02);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t k = k_last_stick + 1; k < rows.size(); ++k) {
    if (rows[k].t < t_from) continue;
    sx += rows[k].t; sy += rows[k].vt; sxx += rows[k].t * rows[k].t; sxy += rows[k].t * rows[k].vt; n += 1;
  }
  const double a_sim = n > 10 ? -(n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;  // down the slope
  const double a_ref = g * (std::sin(beta_hold) - (2 * mu_k - mu_s) * std::cos(beta_hold));
  // Every step slips, so Fs = (2 mu_k - mu_s) Fn exactly and the leapfrog integrates the
  // constant force exactly; what remains is the decayed normal bounce, below e^-12 = 6e-6 of
  // Fn in the window: tolerance 1e-5.
  out.push_back(Result::compare("steady_sliding_acceleration", dt, a_sim, a_ref, 1e-5, wall_s,
                                fmt::format("g (sin b - (2 mu_k - mu_s) cos b), b = held angle; fit over {:.0f} steps, "
                                            "steady from {:.4g} s after the stop",
                                            n, rows[k_last_stick].t - rows[std::min(k_stop, rows.size() - 1)].t)));
  return out;
}

}  // namespace

Case case_tangential_incline_onset() {
  Case k{"tangential_incline_onset",
         "One grain (translation only) on a plate turned at 0.5 rad/s until tan(beta) = mu_s, then held, stick-slip "
         "law (Table 3.2): Fs = P sin(beta) before the onset, onset at tan(beta) = mu_s, steady sliding acceleration.",
         "Thesis 3.5.3 and Fig. 3.14-3.15; a block on a tilted plane sticks while tan(beta) <= mu_s",
         run_case};
  return k;
}

}  // namespace dem2d::verify
