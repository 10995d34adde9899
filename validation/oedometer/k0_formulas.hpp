// The empirical K0 laws the thesis compares with (thesis eq. 4.3-4.4) and the fit of the
// Zeng-Ni coefficients to a simulated loading-unloading curve.
#pragma once
#include <vector>

namespace dem2d::oedometer {

// Jaky: K0 = 1 - sin phi (normally consolidated); Mayne and Kulhawy 1982 on unloading:
// K0 = (1 - sin phi) OCR^sin phi (thesis eq. 4.3). phi in degrees.
double mayne_kulhawy(double phi_deg, double ocr);
// Zeng and Ni 1999 (thesis eq. 4.4): K0 = a (1 - sin phi) OCR^(b sin phi); OCR = 1 on loading.
double zeng_ni(double phi_deg, double ocr, double a, double b);

struct ZengNiFit {
  double a = 0, b = 0;        // the coefficients
  double se_a = 0, se_b = 0;  // their standard errors (covariance scaled by the residual variance)
  double rms = 0;             // root-mean-square residual of K0
  int points = 0, iterations = 0;
  bool converged = false;
};

// Nonlinear least squares (GSL multifit_nlinear, trust region) of eq. 4.4 to points (ocr,
// k0) at a fixed phi, from a = b = 1.
ZengNiFit fit_zeng_ni(const std::vector<double>& ocr, const std::vector<double>& k0, double phi_deg);

}  // namespace dem2d::oedometer
