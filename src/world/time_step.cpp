#include "world/time_step.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dem2d {

namespace {

// sqrt(1 + a^2) - a written as 1/(sqrt(1 + a^2) + a): no cancellation when a is large (a
// stiffness near zero against its dashpot gives a ~ 1e150), no overflow of a^2 (hypot).
double one_over_hypot_sum(double a) { return 1.0 / (std::hypot(1.0, a) + a); }

}  // namespace

double critical_step_oscillator(double w, double zeta) { return (2.0 / w) * one_over_hypot_sum(zeta); }

// The scheme of world/step.hpp on one damped oscillator, h = dt, W = w h, c = zeta W:
//   x_{k+1} = x_k + h v_{k+1/2},  v_{k+1/2} = v_{k-1/2} + h a_k        (eq. 2.18-2.19)
//   a_k = -w^2 x_k - 2 zeta w u_k,  u_k = v_{k-1/2} + a_{k-1} h/2       (eq. 2.20)
// Since a_{k-1} h = v_{k-1/2} - v_{k-3/2}, u_k = (3 v_{k-1/2} - v_{k-3/2})/2 =
// (3 x_k - 4 x_{k-1} + x_{k-2})/(2h): a second-order backward difference. Then
//   x_{k+1} - 2 x_k + x_{k-1} + W^2 x_k + c (3 x_k - 4 x_{k-1} + x_{k-2}) = 0,
//   p(z) = z^3 + (W^2 - 2 + 3c) z^2 + (1 - 4c) z + c.
// Jury's conditions: p(1) = W^2 > 0; |c| < 1; 1 - c^2 > |c (W^2 - 2 + 3c) - (1 - 4c)|; and
// -p(-1) = 4 - W^2 - 8c > 0, which binds first (the others hold up to it for every zeta >= 0,
// the unit test scans the spectral radius): W^2 + 8 zeta W < 4, W < 2 (sqrt(1 + 4 zeta^2) - 2 zeta).
// The central-difference limit with zeta doubled: 0.912 of it at zeta = 0.0935 (thesis Table
// 3.2, disk-disk), 0.50 at zeta >= 3.
double scheme_limit_position_spring(double w, double zeta) {
  return (2.0 / w) * one_over_hypot_sum(2.0 * zeta);
}

// The spring integrates the same estimate, s_k = s_{k-1} + h u_k (contact/tangential_params.hpp),
// a_k = -w^2 s_k - 2 zeta w u_k. With d_k = v_{k+1/2} and u_k = (3 d_{k-1} - d_{k-2})/2, the
// difference of d_k - d_{k-1} = h a_k gives, times z,
//   p(z) = z^3 + (1.5 W^2 - 2 + 3c) z^2 + (1 - 0.5 W^2 - 4c) z + c,
// and -p(-1) = 4 - 2 W^2 - 8c > 0 binds: W^2 + 4 zeta W < 2, W < sqrt(2)(sqrt(1 + 2 zeta^2) - sqrt(2) zeta);
// sqrt(2), not 2, undamped (the spring acts half a step ahead).
double scheme_limit_accumulated_spring(double w, double zeta) {
  return (std::sqrt(2.0) / w) * one_over_hypot_sum(std::sqrt(2.0) * zeta);
}

// v_{k+1/2} = v_{k-1/2} - g (3 v_{k-1/2} - v_{k-3/2})/2, g = gamma h: the two-step
// Adams-Bashforth formula, p(z) = z^2 - (1 - 1.5 g) z - 0.5 g, p(-1) = 2 - 2 g > 0: g < 1.
double scheme_limit_dashpot(double gamma) { return 1.0 / gamma; }

TimeStepInfo choose_time_step(const World& w, const TimeStepSpec& spec) {
  TimeStepInfo info;
  info.dt_critical = std::numeric_limits<double>::infinity();
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < w.n_grains(); ++k) m_min = std::min(m_min, w.g.mass[k]);
  double kn_max = 0.0;
  auto keep = [&](double c, const std::string& what) {
    if (c < info.dt_critical) { info.dt_critical = c; info.limiting = what; }
  };
  // a spring on the position with a dashpot (the normal law) of stiffness k on mass m*
  auto position_spring = [&](double k, double nu, double ms, const char* what) {
    if (!(k > 0) || !(ms > 0)) return;
    const double w0 = std::sqrt(k / ms), zeta = nu / (2.0 * ms * w0);
    keep(scheme_limit_position_spring(w0, zeta), std::string(what) + ", (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta)");
  };
  // an accumulated spring of squared frequency w2 and dashpot rate gamma (tangential, rolling)
  auto accumulated_spring = [&](double w2, double gamma, const char* what) {
    if (!(w2 > 0)) return;
    const double w0 = std::sqrt(w2), zeta = gamma / (2.0 * w0);
    keep(scheme_limit_accumulated_spring(w0, zeta),
         std::string(what) + ", (sqrt(2)/w)(sqrt(1 + 2 zeta^2) - sqrt(2) zeta)");
  };
  const bool rot_free = true;  // the conservative case: rotation free makes kt stiffer
  // Rolling resistance acts on the relative spin. For a grain of radius r, mass m and
  // I = m r^2 / 2 against a much larger grain or a wall (r_eff -> r, the stiffest case):
  //   spring k_r = f ks r^2 (contact/rolling_shifted_normal.hpp): w^2 = k_r / I = 2 f ks / m.
  //     It shares the grain's rotation with the tangential spring, so the two modes couple (on
  //     a wall with f = 1 the pair has w^2 = 4.56 ks/m, not 3); the sum of the two w^2 bounds
  //     the coupled one (the largest eigenvalue of a sum of symmetric matrices is at most the
  //     sum of theirs), and is what the tangential rows below use.
  //   dashpot D_r r (contact/rolling_viscous.hpp): rate D_r r / I = 2 D_r / (m r).
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < w.n_grains(); ++k) r_min = std::min(r_min, w.g.r[k]);
  const bool spring = w.rolling == RollingLawKind::shifted_normal;
  auto rolling_w2 = [&](const ContactParams& p) { return spring ? 2.0 * p.rolling.stiffness * p.tangential.ks / m_min : 0.0; };
  const char* tangential_pair = spring ? "tangential + rolling spring disk-disk" : "tangential disk-disk";
  const char* tangential_wall = spring ? "tangential + rolling spring disk-wall" : "tangential disk-wall";
  const bool tangential_spring =
      w.tangential == TangentialLawKind::visco_elastic || w.tangential == TangentialLawKind::stick_slip;
  auto rolling = [&](const ContactParams& p) {
    if (spring && !tangential_spring) accumulated_spring(rolling_w2(p), 0.0, "rolling spring");
    if (w.rolling == RollingLawKind::viscous && p.rolling.damping > 0 && r_min > 0)
      keep(scheme_limit_dashpot(2.0 * p.rolling.damping / (m_min * r_min)), "rolling dashpot, 1/rate");
  };
  for (const auto& p : w.pair_params) {
    rolling(p);
    kn_max = std::max(kn_max, p.normal.kn);
    position_spring(p.normal.kn, p.normal.nu_n, 0.5 * m_min, "normal disk-disk");
    // The tangential mode of two equal disks, rotation free: the relative sliding velocity
    // responds to Ft with 1/m + 1/m + r^2/I + r^2/I = 6/m, so w^2 = 6 ks/m and the dashpot's
    // rate is 6 nu_s/m; on a wall 1/m + r^2/I = 3/m.
    if (tangential_spring)
      accumulated_spring((rot_free ? 6.0 : 2.0) * p.tangential.ks / m_min + rolling_w2(p),
                         (rot_free ? 6.0 : 2.0) * p.tangential.nu_s / m_min, tangential_pair);
  }
  for (const auto& wl : w.walls) {
    kn_max = std::max(kn_max, wl.params.normal.kn);
    position_spring(wl.params.normal.kn, wl.params.normal.nu_n, m_min, "normal disk-wall");
    if (tangential_spring)
      accumulated_spring(3.0 * wl.params.tangential.ks / m_min + rolling_w2(wl.params),
                         3.0 * wl.params.tangential.nu_s / m_min, tangential_wall);
    rolling(wl.params);
  }
  // Bonds (world/bonds.hpp): a grain with d bonds feels at most d of them, so by Gershgorin's
  // bound the stiffest mode of a chain of equal grains has w^2 <= d 2 K_Cn / m (a pair: 2 K/m,
  // exact; an alternating chain, d = 2: 4 K/m, exact), i.e. the normal oscillator on
  // m* = m / (2 d); the shear spring with free rotation 6 K_Cs / m per bond (as the tangential
  // contact) plus the bending spring on the relative rotation 2 K_Cr / I, summed (the bound of
  // a sum of symmetric matrices), times d.
  if (!w.bonds.empty()) {
    std::vector<int> degree(w.n_grains(), 0);
    for (std::size_t b = 0; b < w.bonds.size(); ++b) { ++degree[w.bonds.i[b]]; ++degree[w.bonds.j[b]]; }
    double mb = std::numeric_limits<double>::infinity(), ib = mb;
    int dmax = 0;
    for (std::size_t k = 0; k < w.n_grains(); ++k)
      if (degree[k] > 0) { mb = std::min(mb, w.g.mass[k]); ib = std::min(ib, w.g.inertia[k]); dmax = std::max(dmax, degree[k]); }
    const BondParams& p = w.bonds.params;
    kn_max = std::max(kn_max, p.kn);
    position_spring(p.kn, p.nu_n, mb / (2.0 * dmax), "bond normal spring");
    const double w2 = dmax * (6.0 * p.ks / mb + 2.0 * p.kr / ib);
    accumulated_spring(w2, dmax * 6.0 * p.nu_s / mb, "bond shear + bending spring");
  }
  if (spec.dt > 0) info.dt = spec.dt;
  else info.dt = spec.eps * std::sqrt(m_min / kn_max);  // thesis eq. 2.27
  return info;
}

}  // namespace dem2d
