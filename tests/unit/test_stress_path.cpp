// The stress-path study's reductions on a BUCT of known answer: a rigid-plastic sample that
// follows the falling lateral target until sigma_3 = K sigma_0, then holds it (Rankine's
// active state with K = K_a(phi)); failure, the end of stress control, the circles of the
// failure choices and the envelope must come out as that law says.
#include <boost/test/unit_test.hpp>

#include "core/types.hpp"
#include "validation/cell/mohr_fit.hpp"
#include "validation/stress_path/stress_path_study.hpp"

#include <cmath>

using namespace dem2d;

namespace {

constexpr double deg = pi / 180.0;

// Rows of the synthetic test every 1e-3 s: the target falls at rate r from sigma_0; sigma_3
// follows it down to K sigma_0; the lateral strain grows slowly (elastic) before, at the
// capped speed after; the volume grows with it once the sample flows.
biaxial::TestResult rigid_plastic_buct(double sigma0, double K, double r = 2.0) {
  biaxial::TestResult t;
  t.spec.name = "synthetic";
  t.spec.path = biaxial::StressPath::lateral_unloading;
  t.spec.sigma3 = sigma0;
  t.spec.unloading_rate = r;
  double el = 0;
  for (int k = 0; k <= 1000; ++k) {
    biaxial::Row row{};
    row.t = 1e-3 * k;
    row.target3 = sigma0 * std::max(0.05, 1.0 - r * row.t);
    const bool flowing = row.target3 < K * sigma0;
    row.sigma3 = flowing ? K * sigma0 : row.target3;
    // one slip event after failure (eps_l near 17 %, outside every reading window): the platens
    // unloaded by 10 % for a row
    row.sigma1 = k == 900 ? 0.9 * sigma0 : sigma0;
    el += flowing ? 3e-4 : 1e-5;
    row.eps_l = el;
    row.eps_a = 0.5 * el;
    row.eps_v = flowing ? 0.2 * (el - 0.003) : -1e-5;
    row.q = row.sigma1 - row.sigma3;
    row.p = 0.5 * (row.sigma1 + row.sigma3);
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(stress_path_reductions)

BOOST_AUTO_TEST_CASE(buct_failure_is_the_rankine_active_state_of_a_rigid_plastic_sample) {
  const double phi = 30.0;
  const double K = std::pow(std::tan((45.0 - 0.5 * phi) * deg), 2);  // 1/3
  const double s0 = 300e3;
  const dem2d::stress_path::BuctSummary s = dem2d::stress_path::summarise_buct(rigid_plastic_buct(s0, K), "own");
  // q_max = (1 - K) sigma_0 and the mobilised friction of that circle is phi, to rounding
  BOOST_CHECK_CLOSE(s.q_max, (1 - K) * s0, 1e-9);
  BOOST_CHECK_CLOSE(s.phi_mob_max, phi, 1e-9);
  // stress control ends where the target falls 2 % of sigma_0 below K sigma_0:
  // t = (1 - K + 0.02) / r, the lateral strain then to one row
  BOOST_CHECK_CLOSE(s.s3_flow, K * s0, 1e-9);
  const int k_flow = int(std::floor((1 - K + 0.02) / 2.0 / 1e-3)) + 1;
  const int k_fail = int(std::floor((1 - K) / 2.0 / 1e-3)) + 1;  // first row with target < K sigma_0
  BOOST_CHECK_CLOSE(s.eps_l_flow, 1e-5 * k_fail + 3e-4 * (k_flow - k_fail + 1), 1e-6);
  // every failure choice at or past failure gives the same circle
  BOOST_REQUIRE_EQUAL(s.circles.size(), dem2d::stress_path::failure_choices().size());
  for (std::size_t c = 0; c < s.circles.size(); ++c) {
    BOOST_TEST_CONTEXT("choice " << dem2d::stress_path::failure_choices()[c].key) {
      BOOST_CHECK_CLOSE(s.circles[c].s1, s0, 1e-9);
      BOOST_CHECK_CLOSE(s.circles[c].s3, K * s0, 1e-9);
    }
  }
  // sigma_1 held exactly while stress-controlled; the slip event is counted after the flow point
  BOOST_CHECK_SMALL(s.sigma1_max_dev, 1e-12);
  BOOST_CHECK_CLOSE(s.sigma1_dev_post_max, 0.1, 1e-9);
  BOOST_CHECK_EQUAL(s.sigma1_rows_post_above_5pct, 1u);
  BOOST_CHECK_CLOSE(s.sigma1_dev_post_mean, 0.1 / double(1000 - k_flow + 1), 1e-9);
  // dilation once flowing, a contraction of 1e-5 before
  BOOST_CHECK_CLOSE(s.eps_v_min, -1e-5, 1e-9);
  BOOST_CHECK_GT(s.eps_v_end, 0.0);
  BOOST_CHECK_CLOSE(s.q_end, s.q_max, 1e-9);  // a plateau: no distinct peak
}

BOOST_AUTO_TEST_CASE(buct_envelope_of_three_rigid_plastic_tests_has_their_angle_and_no_cohesion) {
  const double phi = 25.0;
  const double K = std::pow(std::tan((45.0 - 0.5 * phi) * deg), 2);
  std::vector<cell::Circle> cs;
  for (double s0 : {180e3, 370e3, 550e3}) cs.push_back(dem2d::stress_path::summarise_buct(rigid_plastic_buct(s0, K), "own").circles[0]);
  const cell::Envelope e = cell::fit_envelope(cs);
  BOOST_CHECK_CLOSE(e.phi_deg, phi, 1e-9);
  BOOST_CHECK_SMALL(e.c, 1e-6);  // [Pa]
}

BOOST_AUTO_TEST_CASE(buct_that_never_leaves_its_target_has_no_flow_point) {
  // a sample as strong as the floor allows: sigma_3 follows the target to the end
  const dem2d::stress_path::BuctSummary s = dem2d::stress_path::summarise_buct(rigid_plastic_buct(100e3, 0.01), "own");
  BOOST_CHECK(std::isnan(s.eps_l_flow));
  BOOST_CHECK(std::isnan(s.circles[1].s1));  // the "flow" choice has no circle
}

BOOST_AUTO_TEST_SUITE_END()
