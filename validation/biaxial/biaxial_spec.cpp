#include "validation/biaxial/biaxial_spec.hpp"

#include "validation/cell/sample_recipe.hpp"

#include <fmt/format.h>

#include <cmath>

namespace dem2d::biaxial {

TestSpec test_spec_for(const std::string& size, double sigma3) {
  const sample::Recipe r = cell::recipe_for(size);
  const double d_mean = 0.5 * (r.dmin + r.dmax);  // as the preparation defines I
  TestSpec s;
  s.name = fmt::format("s3_{:.0f}kPa", sigma3 / 1e3);
  s.sigma3 = sigma3;
  s.strain_rate = target_inertial_number / (d_mean * std::sqrt(r.density / 50e3));
  // The deviator leaves the peak by 5 % and ends its softening by about 10 % of axial strain;
  // after that it fluctuates with a period of a few percent (a shear band reorganising), so
  // the test runs to 30 % and the residual state is the mean over its last 10 %.
  s.max_axial_strain = 0.3;
  s.eps = study_eps;
  s.record_every = size == "full" ? 2.5e-4 : 5e-4;
  return s;
}

}  // namespace dem2d::biaxial
