// The sample of the biaxial study (thesis 3.7): the recipe of its isotropic compression at
// each study size. The oedometer study prepares the same sample (thesis 4.3.2: "The
// simulation parameter are taken the same as for the biaxial test").
#pragma once
#include "sample/isotropic_compression.hpp"

#include <string>

namespace dem2d::biaxial {

// size: "smoke" (20 x 40 mm, about 430 grains) or "full" (6.12 x 12.24 cm, 4006 grains).
sample::Recipe recipe_for(const std::string& size);

}  // namespace dem2d::biaxial
