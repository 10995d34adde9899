// The stress-path study (thesis 5.9, Figs. 5.20-5.23, Table 5.3): on the biaxial study's
// sample, the conventional biaxial compression (CBCT, path OA of Fig. 5.20: sigma_3 held,
// sigma_1 raised) beside the biaxial compression by unloading (BUCT, path OE: sigma_1 held,
// sigma_3 lowered), each BUCT starting from an isotropic state at the sigma_1 at failure of
// a CBCT. Two BUCT sets: from the thesis's CBCT peaks (153, 307, 452 kPa) and from ours;
// Mohr envelopes at failure for both paths, failure picked several ways for the BUCT curves,
// which have no distinct peak; Rankine's K_a and K_p from each angle beside the retaining-wall
// study's measured ones.
//
//   dem2d reproduce stress_path [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
#pragma once
#include "sample/isotropic_compression.hpp"
#include "validation/biaxial/biaxial_study.hpp"
#include "validation/biaxial/biaxial_test.hpp"
#include "validation/cell/mohr_fit.hpp"
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::stress_path {

namespace thesis {
// 5.9.2: the BUCT starts from the CBCT sigma_1 at failure (Table 3.4) [Pa]
inline constexpr double sigma0[3] = {153e3, 307e3, 452e3};
// Table 5.3 [deg]; both cohesions 0
inline constexpr double cbct_phi_peak = 30.0, cbct_phi_c = 20.0, buct_phi = 25.0;
// Rankine coefficients quoted in 5.8-5.9, and the wall's measured ones (5.7)
inline constexpr double kp_30 = 3.0, ka_30 = 0.33, ka_20 = 0.49, ka_25 = 0.41;
inline constexpr double wall_ka = 0.4, wall_kp = 3.0;
}  // namespace thesis

using cell::Circle;
using cell::Envelope;
using biaxial::TestResult;

// A BUCT reduced to the numbers of the report. "Failure" of a curve without a peak is picked
// several ways (failure_choices below); each gives a circle (sigma_1, sigma_3).
struct BuctSummary {
  std::string name, set;  // set: "own", "thesis", "rate_check"
  double sigma0 = 0;      // [Pa] isotropic start, then the sigma_1 the platens hold
  // the row of largest q
  double q_max = 0, s1_at_max = 0, s3_at_max = 0, eps_l_at_max = 0, eps_a_at_max = 0, phi_mob_max = 0;
  double target_at_max = 0;  // the lateral walls' target at that row
  // where the lateral walls stop following their target (measured sigma_3 more than 2 % of
  // sigma_0 above it): the stress-controlled path ends and the capped lateral speed takes over
  double eps_l_flow = 0, s3_flow = 0, s1_flow = 0;
  // circles of the failure choices, aligned with failure_choices()
  std::vector<Circle> circles;
  double q_end = 0;  // mean q over the last 2 % of lateral strain
  double eps_v_min = 0, eps_v_end = 0, eps_l_end = 0, eps_a_end = 0;
  double dilating_fraction = 0;  // of the rows after the first 0.2 % of lateral strain: eps_v > 0
  // |sigma_1 - sigma_0| / sigma_0: the largest before the flow point (the stress-controlled
  // path), and after it the mean, the largest and the rows above 5 % (slip events of the
  // failing sample unload the platens for a row or two before their servo catches up)
  double sigma1_max_dev = 0, sigma1_dev_post_mean = 0, sigma1_dev_post_max = 0;
  std::size_t sigma1_rows_post_above_5pct = 0;
  double inertial_max = 0;       // over the rows
  // contacts at the q_max row (biaxial::Row): median |Ft| / (mu_s Fn), median |M| / (lambda Fn),
  // fraction at the rolling cap, fraction sliding
  double fric_mob = 0, roll_mob = 0, roll_cap = 0, sliding = 0;
};

// The ways failure is read off a BUCT curve: "q_max" (the headline), "flow" (end of the
// stress-controlled path), and q at fixed lateral strains.
struct FailureChoice {
  std::string key, what;
  double eps_l = 0;  // for the fixed-strain choices (mean over +- 0.5 %), else 0
};
const std::vector<FailureChoice>& failure_choices();

BuctSummary summarise_buct(const TestResult& t, const std::string& set);

struct StudyResult {
  study::Options options;
  sample::Prepared sample;
  double prep_wall_s = 0;
  bool sample_reused = false;
  std::vector<TestResult> cbct;                 // sigma_3 = 50, 100, 150 kPa
  std::vector<biaxial::TestSummary> cbct_sum;
  std::vector<TestResult> buct;                 // own set, thesis set, rate check
  std::vector<BuctSummary> buct_sum;
  Envelope cbct_peak, cbct_residual;
  // per failure choice: the envelope of the own set and of the thesis set
  std::vector<Envelope> buct_own, buct_thesis;
  // the BUCT envelope read at fixed lateral strains (mean over +- half the spacing): where
  // the thesis's 25 deg falls on our curves
  std::vector<double> sweep_eps_l, sweep_phi_own, sweep_phi_thesis;
  double eps_l_at_thesis_phi = 0;  // first sweep strain where the own set's phi >= 25 deg (NaN: never)
  std::vector<study::Metric> metrics;
  std::vector<study::Check> checks;
};

study::Study study();

// Draws the figures and writes stress_path.h5 into r.options.out.
void draw_figures(const StudyResult& r);

}  // namespace dem2d::stress_path
