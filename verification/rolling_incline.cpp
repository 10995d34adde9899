// rolling_incline: a free disk (r = 2 mm, Table 3.2, rotation free) released at rest on a
// fixed incline (a wall segment at angle beta), gravity 9.81 m/s^2.
//  (a) No rolling resistance. For tan(beta) <= 3 mu_s the disk rolls without slip:
//      a = (2/3) g sin(beta), angular acceleration a/r, friction ratio Ft/Fn = tan(beta)/3.
//      Beyond, it slides: a = g (sin(beta) - mu cos(beta)), angular acceleration
//      2 mu g cos(beta) / r, where mu is the law's own steady sliding coefficient: mu_s for
//      the one-mu visco-elastic law (tangential_visco_elastic.hpp, thesis ch. 4), and
//      2 mu_k - mu_s for the stick-slip law (thesis 3.5.3, eq. 3.8: in steady sliding every
//      step slips and the force sits at Fs_min).
//  (b) Shifted-normal rolling resistance (thesis eq. 4.5-4.6, psi = 0.5, as the rolling spring
//      of contact/rolling_shifted_normal.hpp): the disk stays at rest for
//      tan(beta) < lambda/r, lambda = psi sqrt(r Dn - Dn^2/4), Dn = m g cos(beta)/kn, with
//      neither creep nor chatter over a 1 s hold, held by the two springs: its centre moves
//      down by m g sin(beta) (1/ks + r^2/k_r) and it turns by r m g sin(beta) / k_r. Above the
//      threshold it rolls with a = (2/3) g (sin(beta) - (lambda/r) cos(beta)), the same for a
//      rolling spring ten times softer or stiffer: the result does not depend on k_r.
//  (c) The thesis's sign law read literally, M = -lambda Fn sign(w') with sign(0) = 0, on the
//      same hold: it chatters, the spin reversing every step or two with an amplitude of order
//      lambda Fn dt / I. This is why the law is regularised (docs/model.md).
// The disk is released at the equilibrium overlap Dn (centre at r - Dn from the line), so the
// normal contact starts at rest; the tangential spring starts from zero, and its short
// transient (decay time about 1 ms) is left out of the fitting windows.
#include "verification/case_support.hpp"
#include "contact/rolling_shifted_normal.hpp"
#include "world/build_world.hpp"
#include "world/step.hpp"
#include <chrono>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

namespace {

constexpr double g_acc = 9.81;
constexpr double radius = 2e-3;  // Table 3.2, quasi-static single-grain tests

double deg(double d) { return d * pi / 180.0; }

// Least-squares slope of y against t, accumulated on the fly.
struct Slope {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  void add(double t, double y) { n += 1; st += t; sy += y; stt += t * t; sty += t * y; }
  double slope() const { return (n * sty - st * sy) / (n * stt - st * st); }
};

struct Mean {
  double n = 0, s = 0;
  void add(double v) { n += 1; s += v; }
  double value() const { return n > 0 ? s / n : 0.0; }
};

struct Trace {
  double dt = 0, wall_s = 0;
  double accel = 0;        // down-slope acceleration in the window [m/s^2]
  double ang_accel = 0;    // angular acceleration in the window (counter-clockwise > 0 rolls down) [rad/s^2]
  double friction = 0;     // mean Ft/Fn in the window (up-slope friction > 0)
  double max_slip_ratio = 0;  // max |v_t + r omega| / |v_t| in the window (rolling: 0)
  // hold (part b, below threshold)
  double max_omega_hold = 0;   // max |omega| during the hold [rad/s]
  double disp_hold = 0;        // |s(end) - s(hold start)| [m]
  double rot_hold = 0;         // |theta(end) - theta(hold start)| [rad]
  double disp_total = 0;       // down-slope displacement from the release [m]
  double max_omega_total = 0;  // max |omega| from the release [rad/s]
  double rot_total = 0;        // |rotation| from the release [rad]
  double spring_theta = 0;     // |rolling spring angle| of the wall contact at the end [rad]
  double spring_ds = 0;        // |tangential spring stretch| of the wall contact at the end [m]
  long reversals = 0, hold_steps = 0;  // literal sign law: steps whose torque reverses sign
};

double mass() { return 2600.0 * pi * radius * radius; }

// One release on an incline at angle beta; [t0, t1] is the fitting window, and for a hold
// t0 is the start of the hold and t1 its end.
// The thesis's eq. 4.5 read literally (part c): not offered in scenes, run here only to show
// why it is not.
struct RollingLiteralSign {
  static constexpr bool active = true;
  static constexpr bool has_history = false;
  static constexpr bool same_lever = true;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "literal_sign";
  template <class T, class P>
  static RollingTorqueT<T> torque(const P& p, const KinematicsT<T>& k, T fn, NoHistory&) {
    const T m = -shifted_normal_lever(p.rolling.psi, k.r_lever, k.delta) * fn * sign_of(k.spin);
    return {m, -m};
  }
};

Trace release(double beta, TangentialLawKind law, RollingLawKind rolling, double t0, double t1,
              double dt_factor, const ScenePatchPtr& patch, double kr_factor = 1.0, bool literal = false) {
  ContactParams c = table_3_2();
  c.rolling.stiffness = kr_factor;
  Scene s = base_scene(c);
  s.tangential = law;
  s.rolling = rolling;
  s.gravity = Vec2(0, -g_acc);
  s.time_step.eps = 0.02 * dt_factor;  // thesis eq. 2.27, eps = 1/50 at the default
  const Vec2 t_hat(std::cos(beta), std::sin(beta));  // up-slope
  const Vec2 n_hat(-std::sin(beta), std::cos(beta)); // out of the incline
  const double dn = mass() * g_acc * std::cos(beta) / c.normal.kn;  // equilibrium overlap
  // The disk starts at the origin, where coordinates carry the finest round-off (the hold
  // measures displacements of 1e-11 m); the line lies r - Dn below it. A 1 m incline: the
  // fastest case travels about 0.1 m.
  const Vec2 x0 = Vec2::Zero();
  const Vec2 foot = -(radius - dn) * n_hat;
  s.walls.push_back(wall("incline", foot - 0.5 * t_hat, foot + 0.5 * t_hat, c));
  s.grains.inline_grains = {grain(x0.x(), x0.y(), radius)};
  s.stages = {stage("release", t1)};
  Trace tr;
  Slope fa, fw;
  Mean fr;
  double s_hold = 0, th_hold = 0;
  bool hold_started = false;
  auto hook = [&](const World& w) {
    const double down = -((Vec2(w.g.x[0], w.g.y[0]) - x0).dot(t_hat));  // down-slope travel
    const double vt = -(vel_x(w, 0) * t_hat.x() + vel_y(w, 0) * t_hat.y());
    const double om = spin(w, 0);
    tr.max_omega_total = std::max(tr.max_omega_total, std::fabs(om));
    tr.disp_total = down;
    tr.rot_total = std::fabs(w.g.theta[0]);
    if (!w.cw.theta.empty()) tr.spring_theta = std::fabs(w.cw.theta[0]);
    if (!w.cw.ds.empty()) tr.spring_ds = std::fabs(w.cw.ds[0]);
    if (w.t >= t0) {
      if (!hold_started) { hold_started = true; s_hold = down; th_hold = w.g.theta[0]; }
      fa.add(w.t, vt);
      fw.add(w.t, om);
      double fn = 0, ft = 0;
      for (std::size_t p = 0; p < w.wgrain.size(); ++p) { fn += w.cw.fn[p]; ft += w.cw.ft[p]; }
      if (fn > 0) fr.add(ft / fn);
      if (vt != 0) tr.max_slip_ratio = std::max(tr.max_slip_ratio, std::fabs(vt - radius * om) / std::fabs(vt));
      tr.max_omega_hold = std::max(tr.max_omega_hold, std::fabs(om));
      tr.disp_hold = std::fabs(down - s_hold);
      tr.rot_hold = std::fabs(w.g.theta[0] - th_hold);
    }
    tr.dt = w.dt;
  };
  if (literal) {
    World w = build_world(s);
    using S = Stepper<ContactModel<true, TangentialStickSlip, RollingLiteralSign>>;
    const auto c0 = std::chrono::steady_clock::now();
    const long long n = (long long)std::llround(t1 / w.dt);
    double m_prev = 0;
    for (long long k = 0; k < n; ++k)
      S::step(w, [&](const World& v) {
        hook(v);
        if (v.t >= t0 && !v.cw.troll.empty()) {
          const double m = v.cw.troll[0];
          tr.reversals += (m * m_prev < 0);
          ++tr.hold_steps;
          m_prev = m;
        }
      });
    tr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  } else {
    tr.wall_s = run_in_memory(s, hook, patch);
  }
  tr.accel = fa.slope();
  tr.ang_accel = fw.slope();
  tr.friction = fr.value();
  return tr;
}

const char* law_name(TangentialLawKind k) {
  return k == TangentialLawKind::stick_slip ? "stick_slip" : "visco_elastic";
}

// lambda of eq. 4.6 on a wall (r_lever = r), at the static overlap of angle beta.
double lambda_on_incline(double beta) {
  const ContactParams c = table_3_2();
  const double dn = mass() * g_acc * std::cos(beta) / c.normal.kn;
  return c.rolling.psi * std::sqrt(radius * dn - 0.25 * dn * dn);
}

// Threshold angle tan(beta*) = lambda(beta*)/r; lambda depends on beta through Dn, so solve
// by fixed-point iteration (the map is a strong contraction: lambda varies as sqrt(cos)).
double threshold_angle() {
  double b = 0.0;
  for (int k = 0; k < 100; ++k) b = std::atan(lambda_on_incline(b) / radius);
  return b;
}

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  const ContactParams c = table_3_2();
  const double mu_s = c.tangential.mu_s, mu_k = c.tangential.mu_k;

  // ---- (a) no rolling resistance
  for (auto law : {TangentialLawKind::visco_elastic, TangentialLawKind::stick_slip}) {
    for (double bdeg : {10.0, 30.0, 65.0}) {
      const double b = deg(bdeg);
      // window 10-50 ms: the tangential spring transient (decay time ~ 1/(zeta w) ~ 0.7 ms
      // for a rolling disk, w = sqrt(3 ks/m), zeta = 0.05) is gone by 10 ms
      const Trace tr = release(b, law, RollingLawKind::none, 0.01, 0.05, opt.dt_factor, opt.patch);
      const std::string tag = fmt::format("{}_beta{}", law_name(law), bdeg);
      const bool rolls = std::tan(b) <= 3.0 * mu_s;
      // Tolerance: the forces are constant once the spring has settled, and the leapfrog is
      // exact for constant forces, so what is left is round-off of the 4e4-point fit and the
      // exp(-15) remnant of the transient: errors <= 2e-11 over the whole dt ladder; 1e-9
      // (1e-8 for the friction ratio, errors <= 1.2e-10) keeps a 50x margin.
      const double tol = 1e-9;
      if (rolls) {
        const double a_ref = (2.0 / 3.0) * g_acc * std::sin(b);
        out.push_back(Result::compare("a_roll_" + tag, tr.dt, tr.accel, a_ref, tol, tr.wall_s,
                                      "(2/3) g sin(beta) [m/s^2]"));
        out.push_back(Result::compare("alpha_roll_" + tag, tr.dt, tr.ang_accel, a_ref / radius, tol, tr.wall_s,
                                      "(2/3) g sin(beta) / r [rad/s^2]: no slip"));
        out.push_back(Result::compare("friction_ratio_roll_" + tag, tr.dt, tr.friction, std::tan(b) / 3.0, 10 * tol,
                                      tr.wall_s, "Ft/Fn = tan(beta)/3 < mu_s: friction needed to roll"));
        // no slip: |v_t - r omega| / |v_t|; the spring holds a constant stretch, so the slip
        // speed is only what is left of the transient (<= 7e-10 over the ladder; sliding at
        // these angles would give a ratio of order 0.1 or more)
        out.push_back(Result::compare("slip_ratio_roll_" + tag, tr.dt, tr.max_slip_ratio, 0.0, 1e-8, tr.wall_s,
                                      "max |v_t - r omega| / |v_t| in the window: rolling without slip", true));
      } else {
        const double mu = law == TangentialLawKind::stick_slip ? 2.0 * mu_k - mu_s : mu_s;
        const double a_ref = g_acc * (std::sin(b) - mu * std::cos(b));
        const double al_ref = 2.0 * mu * g_acc * std::cos(b) / radius;
        const char* mu_txt = law == TangentialLawKind::stick_slip ? "2 mu_k - mu_s (eq. 3.8, steady sliding)"
                                                                   : "mu_s (one-mu law)";
        out.push_back(Result::compare("a_slide_" + tag, tr.dt, tr.accel, a_ref, tol, tr.wall_s,
                                      fmt::format("g (sin(beta) - mu cos(beta)), mu = {}", mu_txt)));
        out.push_back(Result::compare("alpha_slide_" + tag, tr.dt, tr.ang_accel, al_ref, tol, tr.wall_s,
                                      "2 mu g cos(beta) / r: friction torque mu Fn r over I = m r^2/2"));
        out.push_back(Result::compare("friction_ratio_slide_" + tag, tr.dt, tr.friction, mu, 10 * tol, tr.wall_s,
                                      fmt::format("Ft/Fn = {}", mu_txt)));
      }
    }
  }

  // ---- (b) shifted-normal rolling resistance
  const double b_star = threshold_angle();
  for (auto law : {TangentialLawKind::visco_elastic, TangentialLawKind::stick_slip}) {
    // holds at 0.5 and 0.9 x the threshold: 0.5 s to let the springs settle, then 1 s. The
    // slowest mode, the disk rocking on its rolling spring (w^2 = 0.44 ks/m with k_r = ks r^2),
    // moves the contact point little, so the tangential dashpot damps it slowly: its spin is
    // still 5e-7 rad/s after 50 ms, and round-off after 0.5 s. The first overshoot of the
    // springs exceeds lambda Fn for a moment (even at 0.5 x), so the disk rolls a little,
    // plastically, and must then stop for good.
    for (double f : {0.5, 0.9}) {
      const double b = f * b_star;
      const Trace tr = release(b, law, RollingLawKind::shifted_normal, 0.5, 1.5, opt.dt_factor, opt.patch);
      const std::string tag = fmt::format("{}_{}xthreshold", law_name(law), f);
      const std::string at = fmt::format(", beta = {:.4f} deg = {} x beta* ({:.4f} deg)", b * 180 / pi, f,
                                         b_star * 180 / pi);
      // Bounds: what is left of the transient after 50 ms and round-off. Chatter would turn
      // the disk by lambda Fn dt / I = 2e-5 rad/s per step (part c), and creep at the rolling
      // rate would move it by micrometres in 1 s: 1e-12 (rad/s, m, rad) separates rest from
      // either by many decades.
      out.push_back(Result::compare("hold_max_omega_" + tag, tr.dt, tr.max_omega_hold, 0.0, 1e-12, tr.wall_s,
                                    "max |omega| over the 1 s hold [rad/s]: at rest" + at, true));
      out.push_back(Result::compare("hold_displacement_" + tag, tr.dt, tr.disp_hold, 0.0, 1e-12, tr.wall_s,
                                    "|down-slope displacement| over the 1 s hold [m]: no creep" + at, true));
      out.push_back(Result::compare("hold_rotation_" + tag, tr.dt, tr.rot_hold, 0.0, 1e-12, tr.wall_s,
                                    "|rotation| over the 1 s hold [rad]: no creep" + at, true));
      // At rest the friction force Ft = m g sin(beta) stretches the tangential spring by
      // Ft / ks, and its torque r Ft turns the rolling spring by r Ft / k_r (k_r = ks r^2 on a
      // wall), whatever rolled plastically in the transient. Tolerance 1e-8: the remnant of
      // the transient and round-off.
      const double ft = mass() * g_acc * std::sin(b), kr = c.rolling.stiffness * c.tangential.ks * radius * radius;
      out.push_back(Result::compare("hold_rolling_spring_angle_" + tag, tr.dt, tr.spring_theta, radius * ft / kr,
                                    1e-8, tr.wall_s, "r m g sin(beta) / k_r [rad]: the rolling spring holds the torque" + at));
      out.push_back(Result::compare("hold_tangential_stretch_" + tag, tr.dt, tr.spring_ds, ft / c.tangential.ks,
                                    1e-8, tr.wall_s, "m g sin(beta) / ks [m]: the tangential spring holds the force" + at));
    }
    for (double f : {2.0, 4.0}) {
      const double b = f * b_star;
      // window 20-200 ms (transient as in part a); for the stick-slip law also with the
      // rolling spring ten times softer and stiffer (k_r-independence)
      for (double kr : {1.0, 0.1, 10.0}) {
        if (kr != 1.0 && (law != TangentialLawKind::stick_slip || f != 2.0)) continue;
        const Trace tr = release(b, law, RollingLawKind::shifted_normal, 0.02, 0.2, opt.dt_factor, opt.patch, kr);
        const std::string tag = fmt::format("{}_beta{:.4f}{}", law_name(law), b * 180 / pi,
                                            kr == 1.0 ? std::string() : fmt::format("_kr{}", kr));
        const double lr = lambda_on_incline(b) / radius;
        const double a_ref = (2.0 / 3.0) * g_acc * (std::sin(b) - lr * std::cos(b));
        const std::string kr_note = kr == 1.0 ? "" : fmt::format(", k_r = {} ks r^2", kr);
        // Tolerance as in (a): constant forces once rolling (the torque is lambda Fn at the
        // static overlap), 1e-9
        out.push_back(Result::compare("a_roll_resist_" + tag, tr.dt, tr.accel, a_ref, 1e-9, tr.wall_s,
                                      "(2/3) g (sin(beta) - (lambda/r) cos(beta)), lambda eq. 4.6" + kr_note));
        out.push_back(Result::compare("alpha_roll_resist_" + tag, tr.dt, tr.ang_accel, a_ref / radius, 1e-9,
                                      tr.wall_s, "a / r: rolling without slip" + kr_note));
      }
    }
  }

  // ---- (c) the literal sign law on the 0.5 x threshold hold: chatter
  {
    const double b = 0.5 * b_star;
    const Trace tr = release(b, TangentialLawKind::stick_slip, RollingLawKind::shifted_normal, 0.5, 1.5,
                             opt.dt_factor, opt.patch, 1.0, true);
    const double dn = mass() * g_acc * std::cos(b) / c.normal.kn;
    const double kick = lambda_on_incline(b) * c.normal.kn * dn * tr.dt / (0.5 * mass() * radius * radius);
    // chatter: the spin jumps by about one torque kick lambda Fn dt / I each step; at rest it
    // would be 0. Tolerance 0.9: at rest (0) the row fails, as it does if the spin ran away.
    out.push_back(Result::compare("literal_sign_law_hold_max_omega_stick_slip_0.5xthreshold", tr.dt,
                                  tr.max_omega_hold / kick, 1.0, 0.9, tr.wall_s,
                                  fmt::format("max |omega| / (lambda Fn dt / I) over the hold; chatter, not rest "
                                              "(lambda Fn dt / I = {:.3g} rad/s); torque reversed on {} of {} steps",
                                              kick, tr.reversals, tr.hold_steps)));
    out.push_back(Result::compare("literal_sign_law_reversal_fraction_stick_slip_0.5xthreshold", tr.dt,
                                  double(tr.reversals) / double(std::max(1L, tr.hold_steps)), 1.0, 0.9, tr.wall_s,
                                  "fraction of hold steps whose rolling torque reverses sign (at rest: 0)"));
  }
  return out;
}

}  // namespace

Case case_rolling_incline() {
  return {"rolling_incline",
          "Free disk on a fixed incline: rolling without slip (a = 2/3 g sin beta) and sliding beyond tan beta = 3 mu_s, "
          "visco-elastic and stick-slip laws; with shifted-normal rolling resistance: rest without creep below "
          "tan beta = lambda/r over a 1 s hold, rolling with the reduced acceleration above, the same for k_r / 10 "
          "and x 10; the literal sign law chatters on the same hold.",
          "thesis eq. 3.8, 4.5-4.6; Iwashita and Oda 1998; Ai et al. 2011",
          run_case};
}

}  // namespace dem2d::verify
