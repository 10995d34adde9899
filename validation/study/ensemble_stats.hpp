// The spread of one quantity over an ensemble of samples: mean, sample standard deviation
// (n - 1) and the 95 % Student-t interval of the mean, mean +- t(0.975, n - 1) sd / sqrt(n)
// (GSL's gsl_cdf_tdist_Pinv). Non-finite values are left out and counted.
#pragma once
#include <vector>

namespace dem2d::study {

struct Spread {
  int n = 0;           // finite values
  int missing = 0;     // non-finite values left out
  double mean, sd, lo, hi;  // NaN where n is too small (sd and the interval need n >= 2)
};

Spread spread_of(const std::vector<double>& values);

}  // namespace dem2d::study
