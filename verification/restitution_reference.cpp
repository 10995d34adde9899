#include "verification/restitution_reference.hpp"
#include "core/types.hpp"
#include <cmath>

namespace dem2d::verify {

Restitution restitution_clipped(double kn, double nu, double ms) {
  const double w0 = std::sqrt(kn / ms), beta = nu / (2 * ms);
  double tc;
  if (beta < w0) {
    const double w = std::sqrt(w0 * w0 - beta * beta);
    tc = (pi - std::atan2(2 * beta * w, w * w - beta * beta)) / w;
  } else {
    const double W = std::sqrt(beta * beta - w0 * w0);
    tc = std::log((beta + W) / (beta - W)) / W;
  }
  return {std::exp(-beta * tc), tc};
}

Restitution restitution_unclipped(double kn, double nu, double ms) {
  const double w0 = std::sqrt(kn / ms), beta = nu / (2 * ms);
  const double w = std::sqrt(w0 * w0 - beta * beta);
  return {std::exp(-pi * (beta / w0) / std::sqrt(1 - (beta / w0) * (beta / w0))), pi / w};
}

}  // namespace dem2d::verify
