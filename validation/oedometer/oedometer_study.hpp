// The oedometer study (thesis 4.3-4.5, Figs. 4.4-4.9): the biaxial study's sample in a cell
// with fixed smooth side walls, friction on, a servo plate along (a) one cycle 10 -> 100 ->
// 10 kPa, the same at half the stress rate (the rate check), and (b) three cycles to 200 kPa;
// K0 from the Love-Weber stress (eq. 4.7) and from the walls, the fabric (eq. 4.8), the
// contact counts in two bands of orientation, the rose diagrams, and Jaky / Mayne-Kulhawy
// (eq. 4.3) and Zeng-Ni (eq. 4.4) beside them, the latter also fitted.
//
//   dem2d reproduce oedometer [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
#pragma once
#include "sample/isotropic_compression.hpp"
#include "validation/oedometer/k0_formulas.hpp"
#include "validation/oedometer/oedometer_test.hpp"
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::oedometer {

// The thesis's numbers the study compares with.
namespace thesis {
inline constexpr double phi_deg = 30.0;   // Table 4.1
inline constexpr double zn_a = 0.9, zn_b = 0.8;  // 4.4.1: the fitted Zeng-Ni coefficients
inline constexpr double min_grains = 4000;  // 4.3.2
}  // namespace thesis

// What the figures and the words need of the runs.
struct StudyResult {
  study::Options options;
  sample::Prepared sample;
  double prep_wall_s = 0;
  bool sample_reused = false;
  TestResult cycle, cycle_slow, cycles3;  // path (a), (a) at half the rate, path (b)
  TestResult cycle_rough;                 // path (a) with rough plate and bottom (sensitivity)
  double sigma_max_a = 100e3, sigma_max_b = 200e3;
  double phi_own = 0;                     // phi_peak of the biaxial study [deg]
  std::string phi_own_source;
  double fit_from = 20e3;                 // loading points of the fit: sigma_v at least this
  ZengNiFit fit30, fit_own;               // eq. 4.4 fitted at phi = 30 deg and at phi_own
  std::vector<study::Metric> metrics;
  std::vector<study::Check> checks;
};

study::Study study();

// Draws the figures and writes the data tables into r.options.out.
void draw_figures(const StudyResult& r);

}  // namespace dem2d::oedometer
