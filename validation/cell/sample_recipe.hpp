// The sample of the biaxial family at each study size: the recipe of its isotropic
// compression.
#pragma once
#include "sample/isotropic_compression.hpp"

#include <string>

namespace dem2d::cell {

// The biaxial study's sample. The oedometer study prepares the same sample (thesis 4.3.2: "The
// simulation parameter are taken the same as for the biaxial test"); the stress-path study
// runs the biaxial tests on it (thesis 5.9.2: "The same samples that were used for both
// tests"), so its CBCT curves are the biaxial study's bits.
// size: "smoke" (20 x 40 mm, about 430 grains) or "full" (6.12 x 12.24 cm, 4006 grains).
sample::Recipe recipe_for(const std::string& size);

}  // namespace dem2d::cell
