// The tests of the biaxial study (thesis 3.7) at each study size: the spec of a conventional
// test on the sample of validation/cell/sample_recipe.hpp, which the stress-path study also
// runs (thesis 5.9.2: "The same samples that were used for both tests").
#pragma once
#include "validation/biaxial/biaxial_test.hpp"

#include <string>

namespace dem2d::biaxial {

// Quasi-static loading: inertial number I = eps_dot d_mean sqrt(rho / sigma_3) (GDR MiDi
// 2004) at the lowest confinement of the study, 50 kPa, where I is largest.
inline constexpr double target_inertial_number = 1e-4;
// dt = eps sqrt(m_min / kn) (thesis eq. 2.27) with eps = 0.1: the thesis's "50 steps per
// period" reading (2 pi sqrt(m_min / (2 kn)) / dt = 44 steps per period of the stiffest
// normal oscillator); its "eps close to 1/50" reading is 2 pi smaller.
inline constexpr double study_eps = 0.1;
// The residual state: the mean over the last 10 % of axial strain.
inline constexpr double residual_window = 0.10;

// The conventional test of the study at confinement sigma3 [Pa]: strain rate from
// target_inertial_number at 50 kPa, 30 % of axial strain, a row every 0.025 % (full) or
// 0.05 % (smoke), named "s3_<kPa>kPa".
TestSpec test_spec_for(const std::string& size, double sigma3);

}  // namespace dem2d::biaxial
