#include "validation/biaxial/biaxial_recipe.hpp"

#include <fmt/format.h>

#include <cmath>

namespace dem2d::biaxial {

sample::Recipe recipe_for(const std::string& size) {
  sample::Recipe r;  // Table 3.3 frictionless compression, Voivret a = b = 1, d in [1, 2] mm,
                     // 10 kPa, grid placement, seed 1 (sample/isotropic_compression.hpp)
  if (size == "full") {
    // Thesis 3.7: L = 6 cm, h = 12 cm and "greater than 4000 particles" (its REV argument).
    // With d in [1, 2] mm, Voivret a = b = 1 (uniform by area) the mean grain area is
    // pi/4 * 2 mm^2, and the dense frictionless packing (solid fraction 0.84) of a 6 x 12 cm
    // box holds 3850 grains: the two statements cannot both hold. We keep the grain count
    // (the REV criterion is the thesis's reason for the size) and the aspect ratio, and
    // scale the box by 1.02 to 6.12 x 12.24 cm (4006 grains, seed 1). The report says so.
    r.width = 0.0612;
    r.height = 0.1224;
  } else {
    r.width = 0.02;   // same aspect ratio h = 2 L, about 400 grains
    r.height = 0.04;
  }
  r.pressure = 10e3;  // thesis 3.7: isotropic compression at 10 kPa, mu = 0, g = 0
  return r;
}

TestSpec test_spec_for(const std::string& size, double sigma3) {
  const sample::Recipe r = recipe_for(size);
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
