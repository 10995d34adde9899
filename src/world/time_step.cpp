#include "world/time_step.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace dem2d {

double critical_step_oscillator(double w, double zeta) {
  return (2.0 / w) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

TimeStepInfo choose_time_step(const World& w, const TimeStepSpec& spec) {
  TimeStepInfo info;
  info.dt_critical = std::numeric_limits<double>::infinity();
  double m_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < w.n_grains(); ++k) m_min = std::min(m_min, w.g.mass[k]);
  double kn_max = 0.0;
  auto consider = [&](double w0, double zeta, const char* what) {
    if (!(w0 > 0)) return;
    const double c = critical_step_oscillator(w0, zeta);
    if (c < info.dt_critical) { info.dt_critical = c; info.limiting = what; }
  };
  const bool rot_free = true;  // the conservative case: rotation free makes kt stiffer
  // Rolling resistance acts on the relative spin. For a grain of radius r, mass m and
  // I = m r^2 / 2 against a much larger grain or a wall (r_eff -> r, the stiffest case):
  //   spring k_r = f ks r^2 (contact/rolling_shifted_normal.hpp): w^2 = k_r / I = 2 f ks / m.
  //     It shares the grain's rotation with the tangential spring, so the two modes couple (on
  //     a wall with f = 1 the pair has w^2 = 4.56 ks/m, not 3); the sum of the two w^2 bounds
  //     the coupled one (the largest eigenvalue of a sum of symmetric matrices is at most the
  //     sum of theirs), and is what the tangential rows below use.
  //   dashpot D_r r (contact/rolling_viscous.hpp): rate D_r r / I = 2 D_r / (m r); explicit
  //     damping is stable for rate * dt < 2.
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < w.n_grains(); ++k) r_min = std::min(r_min, w.g.r[k]);
  const bool spring = w.rolling == RollingLawKind::shifted_normal;
  auto rolling_w2 = [&](const ContactParams& p) { return spring ? 2.0 * p.rolling.stiffness * p.tangential.ks / m_min : 0.0; };
  const char* tangential_pair = spring ? "tangential + rolling spring disk-disk" : "tangential disk-disk";
  const char* tangential_wall = spring ? "tangential + rolling spring disk-wall" : "tangential disk-wall";
  const bool tangential_spring =
      w.tangential == TangentialLawKind::visco_elastic || w.tangential == TangentialLawKind::stick_slip;
  auto rolling = [&](const ContactParams& p) {
    if (spring && !tangential_spring) consider(std::sqrt(2.0 * rolling_w2(p)), 0.0, "rolling spring");
    if (w.rolling == RollingLawKind::viscous && p.rolling.damping > 0 && r_min > 0) {
      const double c = 2.0 / (2.0 * p.rolling.damping / (m_min * r_min));
      if (c < info.dt_critical) { info.dt_critical = c; info.limiting = "rolling dashpot"; }
    }
  };
  for (const auto& p : w.pair_params) {
    rolling(p);
    kn_max = std::max(kn_max, p.normal.kn);
    const double ms = 0.5 * m_min;
    const double w0 = std::sqrt(p.normal.kn / ms);
    consider(w0, p.normal.nu_n / (2.0 * ms * w0), "normal disk-disk");
    if (w.tangential == TangentialLawKind::visco_elastic || w.tangential == TangentialLawKind::stick_slip) {
      // The spring integrates the velocity estimated at the integer step (eq. 2.20 with
      // 3.7), which acts half a step ahead: a tangential mode is stable for w dt < sqrt(2),
      // not 2 (verification/critical_time_step.cpp measures it). Hence the factor 2 in w^2.
      const double wt = std::sqrt(2.0 * ((rot_free ? 6.0 : 2.0) * p.tangential.ks / m_min + rolling_w2(p)));
      consider(wt, 0.0, tangential_pair);
    }
  }
  for (const auto& wl : w.walls) {
    kn_max = std::max(kn_max, wl.params.normal.kn);
    const double w0 = std::sqrt(wl.params.normal.kn / m_min);
    consider(w0, wl.params.normal.nu_n / (2.0 * m_min * w0), "normal disk-wall");
    if (w.tangential == TangentialLawKind::visco_elastic || w.tangential == TangentialLawKind::stick_slip)
      consider(std::sqrt(2.0 * (3.0 * wl.params.tangential.ks / m_min + rolling_w2(wl.params))), 0.0,
               tangential_wall);  // as above
    rolling(wl.params);
  }
  if (spec.dt > 0) info.dt = spec.dt;
  else info.dt = spec.eps * std::sqrt(m_min / kn_max);  // thesis eq. 2.27
  return info;
}

}  // namespace dem2d
