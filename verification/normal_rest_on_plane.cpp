// normal_rest_on_plane: a disk released at rest just touching a horizontal wall under
// gravity, linear spring-dashpot of thesis eq. 2.5 with the Table 3.2 normal parameters
// (kn = 1.2e7, nu_n = 41.38, rho = 2600). While in contact the overlap obeys
// m Dn'' + nu_n Dn' + kn Dn = m g (thesis eq. 2.21), Dn(0) = Dn'(0) = 0, so
//   Dn(t) = (mg/kn) [1 - exp(-beta t)(cos wt + (beta/w) sin wt)],
// beta = nu_n/(2m), w = sqrt(kn/m - beta^2): underdamped here (zeta = 0.033 for r = 2 mm,
// 0.066 for r = 1 mm, checked in the code). The force Fn = m (g - Dn'') is
//   Fn/(mg) = 1 - exp(-beta t)(cos wt - (beta/w) sin wt) = 1 - exp(-beta t) sqrt(1 + (beta/w)^2) cos(wt + phi),
// which starts at 0, rises, and stays positive as long as exp(-2 pi zeta/sqrt(1-zeta^2))
// sqrt(1 + (beta/w)^2) < 1 (its first minimum, one period on): the clip of eq. 2.5 never
// acts and the linear solution holds. The case compares the whole overlap history, the
// force's first minimum and the final equilibrium overlap mg/kn.
#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace dem2d::verify {

namespace {

constexpr double gravity = 9.81;

struct Outcome {
  double history_error = 0;  // max |Dn - Dn_ref| / (mg/kn) over the run
  double fmin = 0, fmin_ref = 0;  // min Fn/(mg) over [T/2, end], ours and the formula at the same instants
  double final_overlap = 0;  // Dn at the end [m]
  double raw_negative = 0;   // steps in contact where kn Dn + nu_n Dn' < 0 (the clip would act)
  double dt = 0, wall_s = 0;
  double A = 0, w0 = 0, beta = 0, w = 0, zeta = 0;  // mg/kn and the oscillator
};

// half_step_start: give v_{-1/2} = +g dt/2 (a disk at rest at t = 0); false: v_{-1/2} = 0.
Outcome rest(double r, double dt_factor, bool half_step_start, const ScenePatchPtr& patch) {
  const ContactParams c = table_3_2();
  const double rho = 2600.0, kn = c.normal.kn, nu = c.normal.nu_n;
  const double m = rho * pi * r * r;
  const double w0 = std::sqrt(kn / m), beta = nu / (2 * m), zeta = beta / w0;
  if (!(zeta < 1.0)) throw std::logic_error("normal_rest_on_plane: the formula used is the underdamped one");
  const double w = std::sqrt(w0 * w0 - beta * beta);
  const double A = m * gravity / kn;
  // the clip never acts: the first minimum of Fn/(mg), one period on, is above zero
  if (!(std::exp(-2 * pi * beta / w) * std::sqrt(1 + (beta / w) * (beta / w)) < 1.0))
    throw std::logic_error("normal_rest_on_plane: the force would turn attractive; the linear solution fails");
  auto D = [&](double t) { return A * (1 - std::exp(-beta * t) * (std::cos(w * t) + (beta / w) * std::sin(w * t))); };
  auto F = [&](double t) { return 1 - std::exp(-beta * t) * (std::cos(w * t) - (beta / w) * std::sin(w * t)); };

  Scene s = base_scene(c, rho);
  s.tangential = TangentialLawKind::none;  // a normal test: no tangential load arises
  s.gravity = Vec2(0, -gravity);
  s.neighbour = NeighbourKind::all_pairs;
  s.time_step.eps = 0.02 * dt_factor;  // dt = eps sqrt(m/kn), thesis eq. 2.27: w0 dt = eps
  const double dt = s.time_step.eps * std::sqrt(m / kn);
  // Released at rest at t = 0. The engine takes the given velocity as v_{-1/2} (the first
  // kick is v_{1/2} = v_{-1/2} + a_0 dt, eq. 2.19); a disk at rest at t = 0 under gravity
  // has v_{-1/2} = +g dt/2, so that the mean of the two half steps (eq. 2.20) is zero at t = 0.
  // Starting from v_{-1/2} = 0 instead would launch it at -g dt/2, an error of first order
  // in dt on the amplitude (relative w dt/2 = eps/2).
  s.grains.inline_grains = {grain(0, r, r, 0, half_step_start ? 0.5 * gravity * dt : 0.0)};
  s.walls.push_back(wall("floor", Vec2(-1, 0), Vec2(1, 0), c));
  // twelve decay times: the residual oscillation is exp(-12) = 6e-6 of mg/kn at the end
  s.stages = {stage("rest", 12.0 / beta)};
  const double T = 2 * pi / w;

  Outcome o;
  o.dt = dt;
  o.A = A; o.w0 = w0; o.beta = beta; o.w = w; o.zeta = zeta;
  o.fmin = o.fmin_ref = std::numeric_limits<double>::infinity();
  auto hook = [&](const World& ww) {
    const double delta = r - ww.g.y[0];  // the wall is the line y = 0
    o.history_error = std::max(o.history_error, std::fabs(delta - D(ww.t)) / A);
    o.final_overlap = delta;
    if (delta > 0) {
      const double raw = kn * delta + nu * (-vel_y(ww, 0));  // approach speed: downwards
      if (raw < 0) o.raw_negative += 1;
      if (ww.t >= 0.5 * T) {
        const double fn = ww.cw.fn.empty() ? 0.0 : ww.cw.fn[0];
        o.fmin = std::min(o.fmin, fn / (m * gravity));
        o.fmin_ref = std::min(o.fmin_ref, F(ww.t));
      }
    }
  };
  o.wall_s = run_in_memory(s, hook, patch);
  return o;
}

std::vector<Result> run_case(const Options& opt) {
  std::vector<Result> out;
  const double eps0 = 0.02;  // w0 dt at the default step
  for (double r : {2e-3, 1e-3}) {
    const Outcome o = rest(r, opt.dt_factor, true, opt.patch);
    const double zeta = o.zeta;
    const std::string tag = fmt::format("r{:g}mm", r * 1e3);
    // Tolerance: the leading error of the leapfrog on an oscillator is its phase lag,
    // (w dt)^2/24 per radian; the error it makes in Dn is A exp(-beta t) w t (w dt)^2/24,
    // largest at t = 1/beta: (w dt)^2 / (24 e zeta) of mg/kn (1.8e-4 for r = 2 mm, 9.3e-5
    // for 1 mm at the default step; the sweep measures order 2.0 and 1.05 x / 1.16 x this).
    // Allowed: 1.5 x that estimate at the default step, for the smaller amplitude and
    // damping errors (the dashpot uses V_k of eq. 2.20).
    const double tol_hist = 1.5 * eps0 * eps0 / (24.0 * std::exp(1.0) * zeta);
    out.push_back(Result::compare("overlap_history_max_error_" + tag, o.dt, o.history_error, 0.0, tol_hist, o.wall_s,
                                  fmt::format("max |Dn - Dn_ref| / (mg/kn), zeta = {:.4f}", zeta), true));
    // Tolerance 1e-3: one period on, the phase lag is 2 pi (w dt)^2/24 = 1e-4 rad, which moves
    // Fn/(mg) by at most 1e-4 (relative to the minimum 0.19 or 0.33: 5e-4, 3e-4); taking
    // the minimum over the steps misses it by at most (w dt)^2/8 = 5e-5
    out.push_back(Result::compare("force_first_minimum_" + tag, o.dt, o.fmin, o.fmin_ref, 1e-3, o.wall_s,
                                  "min Fn/(mg) over [T/2, end]; ref 1 - exp(-bt)(cos wt - (b/w) sin wt) at the same t"));
    out.push_back(Result::compare("clip_never_acts_" + tag, o.dt, o.raw_negative, 0.0, 0.0, o.wall_s,
                                  "steps in contact with kn Dn + nu_n Dn' < 0", true));
    // Tolerance 1e-5: the static balance kn Dn = mg is exact in the scheme; what is left is
    // the oscillation at twelve decay times, exp(-12) sqrt(1 + (beta/w)^2) = 6.2e-6 of mg/kn
    out.push_back(Result::compare("final_overlap_" + tag, o.dt, o.final_overlap, o.A, 1e-5, o.wall_s,
                                  "Dn at t = 12/beta; ref mg/kn"));
    if (r == 2e-3) {
      // The engine's start convention: the given velocity is v_{-1/2}. Released with
      // v_{-1/2} = 0, the disk starts at -g dt/2 instead of 0, which adds
      // (g dt/2)/w exp(-beta t) sin(wt) to Dn: a first-order error of relative size
      // (w0^2 dt / 2w) max_t exp(-beta t) sin(wt), the maximum at wt = atan(w/beta).
      const Outcome v0 = rest(r, opt.dt_factor, false, opt.patch);
      const double ts = std::atan(v0.w / v0.beta) / v0.w;
      const double ref = v0.w0 * v0.w0 * v0.dt / (2 * v0.w) * std::exp(-v0.beta * ts) * std::sin(v0.w * ts);
      // Tolerance 5 %: the second-order error of the half-step start (<= 2e-4, above) is 2 %
      // of this one and adds to it with another phase
      out.push_back(Result::compare("start_from_v_minus_half_zero_error_" + tag, v0.dt, v0.history_error, ref, 0.05,
                                    v0.wall_s, "max |Dn - Dn_ref|/(mg/kn) with v_{-1/2} = 0; ref (w0^2 dt/2w) max e^-bt sin wt"));
    }
  }
  return out;
}

}  // namespace

Case case_normal_rest_on_plane() {
  return {"normal_rest_on_plane",
          "Disk (r = 2 mm and 1 mm, Table 3.2 normal law) released at rest touching a horizontal wall under gravity: "
          "overlap history against the damped oscillation, first force minimum, clip never active, equilibrium mg/kn.",
          "damped oscillator m Dn'' + nu_n Dn' + kn Dn = mg, thesis eq. 2.5 and 2.21",
          run_case};
}

}  // namespace dem2d::verify
