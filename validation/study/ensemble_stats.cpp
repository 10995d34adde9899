#include "validation/study/ensemble_stats.hpp"

#include "validation/study/study.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>

namespace dem2d::study {

Spread spread_of(const std::vector<double>& values) {
  Spread s{0, 0, no_value, no_value, no_value, no_value};
  double sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) {
      ++s.missing;
      continue;
    }
    ++s.n;
    sum += v;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  const double half = gsl_cdf_tdist_Pinv(0.975, s.n - 1) * s.sd / std::sqrt(double(s.n));
  s.lo = s.mean - half;
  s.hi = s.mean + half;
  return s;
}

}  // namespace dem2d::study
