#include "validation/oedometer/k0_formulas.hpp"

#include "core/types.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>

namespace dem2d::oedometer {

namespace {

double sin_deg(double phi_deg) { return std::sin(phi_deg * pi / 180.0); }

struct FitData {
  const std::vector<double>* ocr;
  const std::vector<double>* k0;
  double s;  // sin phi
};

// residual r_i = a (1 - s) OCR_i^(b s) - K0_i
int residual(const gsl_vector* p, void* data, gsl_vector* f) {
  const FitData& d = *static_cast<const FitData*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
  for (std::size_t i = 0; i < d.k0->size(); ++i)
    gsl_vector_set(f, i, a * (1 - d.s) * std::pow((*d.ocr)[i], b * d.s) - (*d.k0)[i]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* data, gsl_matrix* J) {
  const FitData& d = *static_cast<const FitData*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
  for (std::size_t i = 0; i < d.k0->size(); ++i) {
    const double o = (*d.ocr)[i], m = std::pow(o, b * d.s);
    gsl_matrix_set(J, i, 0, (1 - d.s) * m);
    gsl_matrix_set(J, i, 1, a * (1 - d.s) * m * d.s * std::log(o));
  }
  return GSL_SUCCESS;
}

}  // namespace

double mayne_kulhawy(double phi_deg, double ocr) {
  const double s = sin_deg(phi_deg);
  return (1 - s) * std::pow(ocr, s);
}

double zeng_ni(double phi_deg, double ocr, double a, double b) {
  const double s = sin_deg(phi_deg);
  return a * (1 - s) * std::pow(ocr, b * s);
}

ZengNiFit fit_zeng_ni(const std::vector<double>& ocr, const std::vector<double>& k0, double phi_deg) {
  ZengNiFit out;
  const std::size_t n = k0.size();
  out.points = int(n);
  if (n < 3 || ocr.size() != n) return out;
  FitData d{&ocr, &k0, sin_deg(phi_deg)};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = 2;
  fdf.params = &d;
  gsl_multifit_nlinear_parameters prm = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* ws = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &prm, n, 2);
  gsl_vector* x = gsl_vector_alloc(2);
  gsl_vector_set(x, 0, 1.0);
  gsl_vector_set(x, 1, 1.0);
  gsl_multifit_nlinear_init(x, &fdf, ws);
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, ws);
  out.converged = status == GSL_SUCCESS;
  out.iterations = int(gsl_multifit_nlinear_niter(ws));
  const gsl_vector* p = gsl_multifit_nlinear_position(ws);
  out.a = gsl_vector_get(p, 0);
  out.b = gsl_vector_get(p, 1);
  double chi2 = 0;
  gsl_blas_ddot(gsl_multifit_nlinear_residual(ws), gsl_multifit_nlinear_residual(ws), &chi2);
  out.rms = std::sqrt(chi2 / double(n));
  gsl_matrix* cov = gsl_matrix_alloc(2, 2);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(ws), 0.0, cov);
  const double s2 = n > 2 ? chi2 / double(n - 2) : 0.0;
  out.se_a = std::sqrt(s2 * gsl_matrix_get(cov, 0, 0));
  out.se_b = std::sqrt(s2 * gsl_matrix_get(cov, 1, 1));
  gsl_matrix_free(cov);
  gsl_vector_free(x);
  gsl_multifit_nlinear_free(ws);
  return out;
}

}  // namespace dem2d::oedometer
