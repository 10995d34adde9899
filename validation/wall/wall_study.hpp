// The retaining-wall study (thesis 5.5-5.8, Figs. 5.9-5.19): a backfill prepared by isotropic
// compression at 5 kPa with mu = 0, loaded by the bonded flexible chain (Table 5.2) with the
// walls fixed (Fig. 5.11), at rest at q_u = 30 kPa (Figs. 5.12-5.14), then the wall translated
// away from the backfill (active) and into it (passive) (Figs. 5.15-5.19), with Rankine's
// coefficients from the biaxial study's friction angles beside them (5.8).
//
//   dem2d reproduce wall [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
#pragma once
#include "validation/study/study.hpp"
#include "validation/wall/wall_test.hpp"

#include <string>

namespace dem2d::wall {

// The thesis's numbers the study compares with (5.5-5.8).
namespace thesis {
inline constexpr double k_ramp = 0.5;          // Fig. 5.11: K close to 0.5 from 15 kPa on
inline constexpr double sigma_h_rest = 15e3;   // 5.6: mean lateral pressure at q_u = 30 kPa
inline constexpr double k0 = 0.5;
inline constexpr double passive_peak = 90e3, passive_residual = 75e3, active_end = 11.5e3;  // Fig. 5.16
inline constexpr double passive_e_min_s = 0.017;  // Fig. 5.17
inline constexpr double kp = 3.0, ka = 0.4;       // Fig. 5.18
inline constexpr double sa_reach = 0.0035;        // Fig. 5.18: Ka reached at 3H/1000 to 4H/1000
inline constexpr double phi_peak = 30.0, phi_c = 20.0;  // 5.8
inline constexpr int backfill_grains = 4500, chain_grains = 120;
}  // namespace thesis

study::Study study();

}  // namespace dem2d::wall
