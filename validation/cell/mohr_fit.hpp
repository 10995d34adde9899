// Mohr-Coulomb envelope tangent to a set of Mohr circles (thesis 3.7, Fig. 3.20, Table 3.5),
// fitted with GSL.
#pragma once
#include <vector>

namespace dem2d::cell {

struct Circle {
  double s1, s3;  // compression positive [Pa]
};

struct Envelope {
  double phi_deg = 0;    // friction angle
  double c = 0;          // cohesion [Pa]
  double phi_se_deg = 0; // standard error of phi from the fit (0 with two circles)
  double c_se = 0;       // standard error of c [Pa]
  double r2 = 0;         // coefficient of determination of the s-t fit
  std::size_t n = 0;
};

// A circle of principal stresses s1 >= s3 has centre s = (s1 + s3)/2 and radius
// t = (s1 - s3)/2; the line tau = c + sigma tan(phi) touches it when
//   t = c cos(phi) + s sin(phi)
// (the s-t or "Kf line" form, e.g. Lambe & Whitman 1969, ch. 11), so a least-squares line
// t = a + b s gives sin(phi) = b and c = a / cos(phi). Fitted with GSL gsl_fit_linear.
// Throws InputError with fewer than two circles, a circle with s1 < s3 or a fit that gives
// |sin(phi)| >= 1.
Envelope fit_envelope(const std::vector<Circle>& circles);

// The same with c = 0 imposed (cohesionless soil): t = s sin(phi), least squares through
// the origin (gsl_fit_mul).
double fit_phi_cohesionless_deg(const std::vector<Circle>& circles);

}  // namespace dem2d::cell
