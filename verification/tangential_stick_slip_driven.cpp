// tangential_stick_slip_driven: thesis 3.5.1, Fig. 3.9. One grain (r = 2 mm, Table 3.2) rests
// on a horizontal wall under gravity and is driven horizontally at V = 1e-5 m/s (x prescribed,
// rotation locked, y free), with the stick-slip law (thesis eq. 3.5-3.8). The contact spring
// loads at the rate V, so the friction force rises as Ks V t + nu_s V up to mu_s Fn, drops to
// (2 mu_k - mu_s) Fn, and repeats with the displacement period 2 (mu_s - mu_k) Fn / Ks
// (thesis 3.4 and Fig. 3.9).
//
// Start: the grain is placed at its equilibrium overlap m g / kn with vy = 0, so the normal
// force is m g from the first step and no settling stage is needed (a settling stage would
// need the drive switched on later, which a prescribed grain velocity cannot do; and at rest
// the normal oscillation would only perturb Fn). Driving starts at t = 0.
//
// The dashpot offset: eq. 3.8 resets the spring only (Ds = Fs_min / Ks), so the stick that
// follows a slip starts at Fs_min + nu_s V, not Fs_min. Over one tooth the spring therefore
// travels (2 (mu_s - mu_k) Fn - nu_s V) / Ks, 1.0 % shorter than the textbook period
// 2 (mu_s - mu_k) Fn / Ks, and the tooth mean is mu_k Fn + nu_s V / 2. Both refinements are
// derived here from the law as the thesis writes it; the rows state which one they use.
#include "verification/tangential_stick_slip_driven.hpp"

#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

DrivenGrainRun driven_grain_run(double dt_factor, double teeth, const ScenePatchPtr& patch) {
  const ContactParams c = table_3_2();
  DrivenGrainRun o;
  const double rho = o.rho, r = o.r, g = o.g, V = o.V;
  const double kn = c.normal.kn, ks = c.tangential.ks, nu_s = c.tangential.nu_s;
  const double mu_s = c.tangential.mu_s, mu_k = c.tangential.mu_k;
  const double m = rho * pi * r * r;
  const double Fn = m * g;  // normal force at rest on a horizontal wall
  o.ks = ks; o.nu_s = nu_s; o.mu_s = mu_s; o.mu_k = mu_k; o.Fn = Fn;

  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::stick_slip;
  s.gravity = Vec2(0.0, -g);
  s.groups[0].lock_x = true;          // vx = V prescribed
  s.groups[0].lock_rotation = true;   // translation only (thesis 3.5: no rolling)
  // Default step from eps = 0.02 (thesis eq. 2.27): dt = 1.04e-6 s, so the force rises by
  // Ks V dt = 1.0e-4 N per step, 6e-4 of mu_s Fn, and a tooth takes about 320 steps.
  s.time_step.eps = 0.02 * dt_factor;
  s.grains.inline_grains = {grain(0.0, r - Fn / kn, r, V, 0.0)};
  s.walls.push_back(wall("floor", Vec2(-0.01, 0.0), Vec2(0.01, 0.0), c));

  o.x_first = (mu_s * Fn - nu_s * V) / ks;                   // first rise, see the case's header
  o.period_ref = 2.0 * (mu_s - mu_k) * Fn / ks;               // the textbook period
  o.period_law = (2.0 * (mu_s - mu_k) * Fn - nu_s * V) / ks;  // with the dashpot offset
  // The case runs the first rise and 20 teeth (8.3 ms simulated, 8000 steps at the default dt).
  s.stages = {stage("drive", (o.x_first + teeth * o.period_law) / V)};

  auto hook = [&](const World& w) {
    o.dt = w.dt;
    o.x.push_back(w.g.x[0]);
    // friction on the grain along s = +x (n points down to the wall); it opposes the motion,
    // so -ft is its magnitude while the spring is loaded by the drive
    const bool touching = !w.cw.fn.empty();
    o.ft.push_back(touching ? -w.cw.ft[0] : 0.0);
    o.fn.push_back(touching ? w.cw.fn[0] : 0.0);
    o.ds.push_back(touching && !w.cw.ds.empty() ? w.cw.ds[0] : 0.0);
    o.slip.push_back(touching ? char(w.cw.slip[0]) : 0);
  };
  o.wall_s = run_in_memory(s, hook, patch);
  return o;
}

namespace {

std::vector<Result> run_case(const Options& opt) {
  const DrivenGrainRun run = driven_grain_run(opt.dt_factor, 20.5, opt.patch);
  const double V = run.V, ks = run.ks, nu_s = run.nu_s, mu_s = run.mu_s, mu_k = run.mu_k, Fn = run.Fn;
  const double x_first = run.x_first, period_ref = run.period_ref, period_law = run.period_law;
  const std::vector<double>& x = run.x;
  const std::vector<double>& ft = run.ft;
  const std::vector<double>& fn = run.fn;
  const std::vector<char>& slip = run.slip;
  const double dt = run.dt, wall_s = run.wall_s;

  std::vector<std::size_t> S;  // steps at which the contact slipped
  for (std::size_t k = 0; k < slip.size(); ++k) if (slip[k]) S.push_back(k);
  std::vector<Result> out;
  if (S.size() < 4) {
    out.push_back(Result::compare("slip_events", dt, double(S.size()), 21.0, 0.0, wall_s,
                                  "too few slips to measure teeth", true));
    return out;
  }
  const double a = ks * V * dt;  // force increment per step during a stick

  // Normal force: the grain sits at its equilibrium overlap and friction is horizontal, so
  // Fn = m g to round-off (a drift here would mean the drive disturbs the normal contact).
  // The overlap r - y is a difference of numbers 1e5 times larger, so its round-off is about
  // 1e-16 r / delta = 1e-11 relative; 1e-9 leaves room and still catches any physics.
  double fn_err = 0;
  for (double f : fn) fn_err = std::max(fn_err, std::fabs(f - Fn) / Fn);
  out.push_back(Result::compare("normal_force_max_rel_dev", dt, fn_err, 0.0, 1e-9, wall_s,
                                "max |Fn - m g| / m g over the run: round-off", true));

  // First rise: the last stick value before the first slip is within one increment Ks V dt
  // below mu_s Fn (the trial force crosses the threshold during that step).
  const double peak_first = *std::max_element(ft.begin(), ft.begin() + long(S[0]));
  out.push_back(Result::compare("first_rise_peak", dt, peak_first, mu_s * Fn, a / (mu_s * Fn), wall_s,
                                "mu_s Fn (thesis 3.5.1); tol Ks V dt / (mu_s Fn)"));
  out.push_back(Result::compare("first_slip_displacement", dt, x[S[0]] - x[0], x_first, V * dt / x_first, wall_s,
                                "(mu_s Fn - nu_s V)/Ks; tol one step V dt"));

  // Teeth between consecutive slips.
  double peak_err = 0, min_err = 0, slope_err = 0, period_err = 0, period_sum = 0;
  const std::size_t teeth = S.size() - 1;
  for (std::size_t i = 0; i + 1 < S.size(); ++i) {
    const std::size_t b = S[i], e = S[i + 1];  // tooth: steps b .. e-1, slip at b
    double mx = -1e300, mn = 1e300;
    for (std::size_t k = b; k < e; ++k) { mx = std::max(mx, ft[k]); mn = std::min(mn, ft[k]); }
    peak_err = std::max(peak_err, std::fabs(mx - mu_s * Fn));
    // against the normal force of the slip step itself (Fn carries round-off of the overlap)
    const double fmin = (2 * mu_k - mu_s) * fn[b];
    min_err = std::max(min_err, std::fabs(mn - fmin) / fmin);
    // slope of the stick branch against displacement (least squares over b+1 .. e-1)
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (std::size_t k = b + 1; k < e; ++k) {
      const double X = x[k] - x[b];
      sx += X; sy += ft[k]; sxx += X * X; sxy += X * ft[k]; n += 1;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    slope_err = std::max(slope_err, std::fabs(slope - ks) / ks);
    const double P = x[e] - x[b];
    period_sum += P;
    period_err = std::max(period_err, std::fabs(P - period_law) / period_law);
  }
  // Stick-branch maximum of every tooth: within one increment Ks V dt of mu_s Fn.
  out.push_back(Result::compare("tooth_peak_max_dev", dt, peak_err / (mu_s * Fn), 0.0, a / (mu_s * Fn), wall_s,
                                fmt::format("max |peak - mu_s Fn| / (mu_s Fn) over {} teeth; tol Ks V dt / (mu_s Fn)", teeth),
                                true));
  // The slip step returns Fs_min exactly (eq. 3.8): round-off.
  out.push_back(Result::compare("tooth_min_max_dev", dt, min_err, 0.0, 1e-12, wall_s,
                                "max |min - (2 mu_k - mu_s) Fn| / ((2 mu_k - mu_s) Fn), Fn of the slip step: round-off", true));
  // Slope per displacement: the spring adds Ks V dt per step and the grain moves V dt, both
  // exactly, so Ks to round-off of the fit (1e-6 leaves room for the cancellation in x[k] - x[b]).
  out.push_back(Result::compare("stick_slope_max_rel_dev", dt, slope_err, 0.0, 1e-6, wall_s,
                                "max |dFs/dx - Ks| / Ks over the teeth", true));
  // Period: every tooth is a whole number of steps, so within one step V dt of the law's value.
  out.push_back(Result::compare("tooth_period_max_rel_dev", dt, period_err, 0.0, V * dt / period_law, wall_s,
                                fmt::format("vs (2 (mu_s - mu_k) Fn - nu_s V)/Ks = {:.6g} m; tol V dt / period", period_law),
                                true));
  out.push_back(Result::compare("tooth_period_mean", dt, period_sum / double(teeth), period_ref,
                                nu_s * V / (ks * period_ref) + V * dt / period_ref, wall_s,
                                "2 (mu_s - mu_k) Fn / Ks (thesis 3.4); tol: the dashpot offset nu_s V / Ks + one step"));
  // Mean over whole teeth (first slip to last slip): mu_k Fn (thesis 3.4), plus the dashpot
  // offset nu_s V / 2; the stick values are sampled once per step, which moves the mean by
  // at most half an increment.
  double sum = 0;
  for (std::size_t k = S.front(); k < S.back(); ++k) sum += ft[k];
  const double mean = sum / double(S.back() - S.front());
  out.push_back(Result::compare("tooth_mean_force", dt, mean, mu_k * Fn, (0.5 * nu_s * V + 0.5 * a) / (mu_k * Fn), wall_s,
                                fmt::format("mu_k Fn over {} teeth; tol (nu_s V / 2 + Ks V dt / 2) / (mu_k Fn)", teeth)));
  // The same mean against the law's continuous tooth, from Fs_min + nu_s V up to mu_s Fn:
  // mu_k Fn + nu_s V / 2. Sampled once per step, a tooth of k steps holds Fs_min once and
  // then Fs_min + nu_s V + j Ks V dt, j = 1..k-1: its mean is lower by at most half an
  // increment plus nu_s V / k (k = period / (V dt)).
  const double mean_law = mu_k * Fn + 0.5 * nu_s * V;
  out.push_back(Result::compare("tooth_mean_force_with_dashpot", dt, mean, mean_law,
                                (0.5 * a + nu_s * V * V * dt / period_law) / mean_law, wall_s,
                                "mu_k Fn + nu_s V / 2; tol (Ks V dt / 2 + nu_s V / k) / ref"));
  return out;
}

}  // namespace

Case case_tangential_stick_slip_driven() {
  Case k{"tangential_stick_slip_driven",
         "One grain driven at V = 1e-5 m/s on a wall, stick-slip law (Table 3.2): first rise to mu_s Fn, "
         "teeth between mu_s Fn and (2 mu_k - mu_s) Fn, stick slope Ks, period, mean mu_k Fn.",
         "Thesis 3.5.1 and Fig. 3.9, eq. 3.5-3.8",
         run_case};
  return k;
}

}  // namespace dem2d::verify
