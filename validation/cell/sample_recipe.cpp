// The biaxial family's sample recipe (sample_recipe.hpp).
#include "validation/cell/sample_recipe.hpp"

namespace dem2d::cell {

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

}  // namespace dem2d::cell
