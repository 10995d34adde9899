// The Mohr-Coulomb envelope fits (mohr_fit.hpp).
#include "validation/cell/mohr_fit.hpp"

#include "core/types.hpp"

#include <fmt/format.h>
#include <gsl/gsl_fit.h>

#include <cmath>

namespace dem2d::cell {

namespace {

void centres_radii(const std::vector<Circle>& cs, std::vector<double>& s, std::vector<double>& t) {
  if (cs.size() < 2)
    throw InputError(fmt::format("Mohr envelope: {} circle(s); expected at least two", cs.size()));
  for (const auto& c : cs) {
    if (!(c.s1 >= c.s3) || !std::isfinite(c.s1) || !std::isfinite(c.s3))
      throw InputError(fmt::format("Mohr envelope: circle s1 = {} Pa, s3 = {} Pa; expected finite s1 >= s3",
                                   c.s1, c.s3));
    s.push_back(0.5 * (c.s1 + c.s3));
    t.push_back(0.5 * (c.s1 - c.s3));
  }
}

constexpr double deg = 180.0 / pi;

}  // namespace

Envelope fit_envelope(const std::vector<Circle>& circles) {
  std::vector<double> s, t;
  centres_radii(circles, s, t);
  double a = 0, b = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(s.data(), 1, t.data(), 1, s.size(), &a, &b, &cov00, &cov01, &cov11, &sumsq);
  if (!(std::abs(b) < 1.0))
    throw InputError(fmt::format("Mohr envelope: the s-t slope is {}; |sin(phi)| must be below 1", b));
  Envelope e;
  e.n = s.size();
  const double phi = std::asin(b), cphi = std::cos(phi);
  e.phi_deg = phi * deg;
  e.c = a / cphi;
  // With n = 2 the line passes through both points and GSL reports zero variances.
  // Error propagation: dphi = db / cos(phi); dc = da / cos(phi) to first order (the
  // correlation with b is neglected; the figures are indicative).
  e.phi_se_deg = std::sqrt(std::max(cov11, 0.0)) / cphi * deg;
  e.c_se = std::sqrt(std::max(cov00, 0.0)) / cphi;
  double mean = 0, sst = 0;
  for (double v : t) mean += v;
  mean /= double(t.size());
  for (double v : t) sst += (v - mean) * (v - mean);
  e.r2 = sst > 0 ? 1.0 - sumsq / sst : 1.0;
  return e;
}

double fit_phi_cohesionless_deg(const std::vector<Circle>& circles) {
  std::vector<double> s, t;
  centres_radii(circles, s, t);
  double b = 0, cov11 = 0, sumsq = 0;
  gsl_fit_mul(s.data(), 1, t.data(), 1, s.size(), &b, &cov11, &sumsq);
  if (!(std::abs(b) < 1.0))
    throw InputError(fmt::format("Mohr envelope (c = 0): the s-t slope is {}; |sin(phi)| must be below 1", b));
  return std::asin(b) * deg;
}

}  // namespace dem2d::cell
