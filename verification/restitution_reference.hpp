// Analytic restitution and contact duration of one linear spring-dashpot collision
// (thesis eq. 2.5; Schwager and Poeschel 2007 for the clipped force), the reference of
// normal_collision_restitution and of the damping rows of the stability study.
#pragma once

namespace dem2d::verify {

struct Restitution {
  double e;   // coefficient of restitution
  double tc;  // contact duration [s]
};

// Clipped force (no attraction): Schwager and Poeschel, Granular Matter 9 (2007) 465,
// eq. 21: w t_c = pi - atan2(2 beta w, w^2 - beta^2) for zeta < 1,
// t_c = ln((beta + W)/(beta - W))/W for zeta > 1, e = exp(-beta t_c).
// kn stiffness, nu dashpot, ms reduced mass.
Restitution restitution_clipped(double kn, double nu, double ms);

// Unclipped force (zeta < 1): t_c = pi/w, e = exp(-pi zeta/sqrt(1 - zeta^2)).
Restitution restitution_unclipped(double kn, double nu, double ms);

}  // namespace dem2d::verify
