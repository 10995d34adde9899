// Rankine's earth-pressure coefficients of a cohesionless backfill behind a smooth vertical
// wall, from its friction angle in degrees: the references of the retaining-wall and the
// stress-path studies.
#pragma once
#include <cmath>

namespace dem2d::wall {

// thesis eq. 5.4: K_a = tan^2(pi/4 - phi/2)
inline double rankine_ka(double phi_deg) {
  const double t = std::tan(M_PI / 4 - phi_deg * M_PI / 360);
  return t * t;
}
// thesis eq. 5.6: K_p = tan^2(pi/4 + phi/2)
inline double rankine_kp(double phi_deg) {
  const double t = std::tan(M_PI / 4 + phi_deg * M_PI / 360);
  return t * t;
}

}  // namespace dem2d::wall
