// The three-grain study (thesis 4.5.3-4.5.5, Figs. 4.10-4.13): the symmetric assembly of the
// verification case three_grain_k0 (verification/three_grain_k0.hpp) through an oedometric
// cycle 10 -> 100 -> 10 kPa for several friction coefficients, K0 and F against sigma_v
// beside cot^2(alpha) and the quasi-static loop with its four branches.
//
//   dem2d reproduce three_grains [--size smoke|full] [--jobs N] [--out DIR]
#pragma once
#include "validation/study/study.hpp"

namespace dem2d::three_grains {

study::Study study();

}  // namespace dem2d::three_grains
