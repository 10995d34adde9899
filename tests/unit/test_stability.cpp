// The stability study's cheap rows (verification/stability_study.hpp): a step above the
// critical one is caught with a message naming the step and a grain; a fast impact past
// max_overlap_fraction is caught and one just below matches v0 sqrt(m/kn); the stick-slip law
// with mu_s = mu_k gives the visco-elastic bits and mu = 0 gives Ft = 0 exactly for every law;
// the cell grid and all-pairs agree bit for bit for a size ratio of 10.
#include "verification/stability_study.hpp"
#include <boost/test/unit_test.hpp>
#include <fmt/format.h>

using namespace dem2d::verify;

BOOST_AUTO_TEST_SUITE(stability)

BOOST_AUTO_TEST_CASE(step_above_critical_is_caught_with_step_and_grain) {
  const StabilitySection sec = stability_step_above_critical();
  // rows: pile at 1.2 and 0.95 dt_crit, pressed pair at 1.2 dt_crit and at 1.2 x the
  // central-difference step, undamped pair at 0.95, the damped pair at 0.95 x the
  // central-difference step unforced (refused) and forced, damped pair at 0.95 and 0.85, pair
  // with friction at 0.85 and 0.9 (stability/step_above_critical.cpp)
  BOOST_REQUIRE(sec.rows.size() == 11u);
  const StabilityRow& above = sec.rows[0];  // the pile of 100 disks at dt = 1.2 dt_crit
  BOOST_TEST(above.setting.find("dt = 1.2 dt_crit") != std::string::npos, above.setting);
  BOOST_TEST(above.outcome == "caught");
  BOOST_TEST(above.error_step > 0);
  BOOST_TEST((above.error_grain >= 0 && above.error_grain < 100));  // names one of the 100 grains
  BOOST_TEST(above.message.find(fmt::format("step {}", above.error_step)) != std::string::npos, above.message);
  BOOST_TEST(above.message.find(fmt::format("grain {}", above.error_grain)) != std::string::npos, above.message);
  BOOST_TEST(above.message.find("dt/dt_critical = 1.2") != std::string::npos, above.message);
  // the pressed pair above the scheme's limit is stopped by the energy guard within 1000
  // steps of the onset (step 0), its message naming the step and the scheme's limit
  for (int k : {2, 3, 6}) {
    BOOST_TEST(sec.rows[k].outcome == "caught", sec.rows[k].setting << ": " << sec.rows[k].value_text);
    BOOST_TEST((sec.rows[k].error_step > 0 && sec.rows[k].error_step <= 1000), sec.rows[k].error_step);
    BOOST_TEST(sec.rows[k].message.find(fmt::format("step {}", sec.rows[k].error_step)) != std::string::npos);
    BOOST_TEST(sec.rows[k].message.find("the scheme's critical step") != std::string::npos, sec.rows[k].message);
  }
  // just below: the undamped pair keeps its energy (drift < 1 % of the oscillation energy,
  // the row's own bound) and the damped pair settles to m a/kn (round-off only: 1e-6)
  BOOST_TEST(sec.rows[4].outcome == "stable, bounded");
  BOOST_TEST(sec.rows[4].error < 0.01);
  BOOST_TEST(sec.rows[5].outcome == "prevented", sec.rows[5].value_text);  // above the limit, not forced
  BOOST_TEST(sec.rows[7].outcome == "stable, settles", sec.rows[7].value_text);
  BOOST_TEST(sec.rows[7].error < 1e-6);
  BOOST_TEST(sec.rows[8].outcome == "stable, settles");
  BOOST_TEST(sec.rows[9].outcome == "stable");  // tangential spring below its limit
}

BOOST_AUTO_TEST_CASE(fast_impact_is_caught_and_slow_one_matches_the_formula) {
  const StabilitySection sec = stability_fast_impact();
  BOOST_REQUIRE(sec.rows.size() == 3u);  // f = 0.3, 0.48, 0.6 of the radius
  for (int k = 0; k < 2; ++k) {
    BOOST_TEST(sec.rows[k].outcome == "completes");
    // sampled peak and modified frequency of the leapfrog: (w dt)^2/8 + (w dt)^2/24 < 2e-4 at eps = 0.02
    BOOST_TEST(sec.rows[k].error < 2e-4);
  }
  BOOST_TEST(sec.rows[2].outcome == "caught");
  BOOST_TEST(sec.rows[2].message.find("overlap reached") != std::string::npos, sec.rows[2].message);
  BOOST_TEST(sec.rows[2].message.find("grain 0") != std::string::npos, sec.rows[2].message);
}

BOOST_AUTO_TEST_CASE(friction_limits_zero_mu_and_equal_mu) {
  const StabilitySection sec = stability_friction_limits(4000);
  BOOST_REQUIRE(sec.rows.size() == 6u);  // four laws at mu = 0, then mu_k = 0.5 and the control 0.4
  for (int k = 0; k < 4; ++k) {
    BOOST_TEST(sec.rows[k].value == 0.0, sec.rows[k].setting);  // exactly zero, not small
    BOOST_TEST(sec.rows[k].as_expected, sec.rows[k].setting << ": " << sec.rows[k].value_text);
  }
  BOOST_TEST(sec.rows[4].outcome == "same bits", sec.rows[4].value_text);
  BOOST_TEST(sec.rows[4].as_expected, sec.rows[4].value_text);  // includes: some contacts slipped
  BOOST_TEST(sec.rows[5].outcome == "bits differ", sec.rows[5].value_text);  // the control can tell
}

BOOST_AUTO_TEST_CASE(grid_and_all_pairs_agree_for_size_ratio_10) {
  const StabilitySection sec = stability_size_ratio({10.0}, 400, 4000);
  BOOST_REQUIRE(sec.rows.size() == 2u);  // the comparison and the cost
  BOOST_TEST(sec.rows[0].outcome == "same bits", sec.rows[0].value_text);
  BOOST_TEST(sec.rows[0].as_expected, sec.rows[0].value_text);  // includes: contacts formed, lists rebuilt
}

BOOST_AUTO_TEST_SUITE_END()
