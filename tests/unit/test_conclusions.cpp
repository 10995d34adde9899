// The thesis's conclusions as checks (validation/conclusions/thesis_conclusions.hpp): each
// verdict follows its stated criterion from the numbers of the summaries, in either direction,
// and a reading whose studies did not run is "not run", not "holds".
#include "test_support.hpp"
#include "validation/conclusions/thesis_conclusions.hpp"
#include "validation/wall/rankine.hpp"
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <map>

using namespace dem2d;
using dem2d::test::contains;
namespace fs = std::filesystem;

namespace {

void write_summary(const fs::path& dir, const std::map<std::string, double>& m,
                   const std::map<std::string, bool>& checks = {}) {
  fs::create_directories(dir);
  std::ofstream f(dir / "summary.json");
  f << "{\"study\": \"x\", \"size\": \"full\", \"metrics\": [";
  bool first = true;
  for (const auto& [k, v] : m) {
    f << (first ? "" : ",") << "{\"name\": \"" << k << "\", \"value\": " << v << "}";
    first = false;
  }
  f << "], \"checks\": [";
  first = true;
  for (const auto& [k, p] : checks) {
    f << (first ? "" : ",") << "{\"name\": \"" << k << "\", \"pass\": " << (p ? "true" : "false") << "}";
    first = false;
  }
  f << "]}\n";
}

// A reading whose numbers are the thesis's own (phi 30, phi_c 20, K_p 3, K_a 0.4, phi_BUCT 25).
void thesis_like(const fs::path& root) {
  write_summary(root / "biaxial", {{"phi_peak", 30.0}, {"phi_c", 20.0}});
  write_summary(root / "oedometer", {{"k0_plateau", 0.46}, {"cycles_k0_nc_spread", 0.01},
                                     {"cycle1_k0_unload_50kPa", 0.80}, {"cycle3_k0_unload_50kPa", 0.84},
                                     {"zeng_ni_a", 0.9}, {"zeng_ni_b", 0.8}, {"zeng_ni_rms", 0.02},
                                     {"n_0_10_100kPa", 700}, {"n_80_90_100kPa", 950}, {"n_0_10_end", 800},
                                     {"n_80_90_end", 760}, {"k0_end_unloading", 1.3}});
  write_summary(root / "wall", {{"k_ramp_15_30kPa", 0.5}, {"layer_1_rest", 12}, {"layer_2_rest", 18},
                                {"layer_3_rest", 16}, {"layer_4_rest", 12}, {"layer_5_rest", 13},
                                {"kp_peak", 3.0}, {"passive_peak_s_over_h", 0.035}, {"ka", 0.4}});
  write_summary(root / "stress_path", {{"phi_buct", 25.0}, {"phi_cbct_peak", 30.0}, {"phi_cbct_c", 20.0}},
                {{"buct_no_distinct_peak_a", true}, {"buct_dilates_throughout_a", true}});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(thesis_conclusions)

BOOST_AUTO_TEST_CASE(the_thesis_numbers_make_every_conclusion_hold_and_ours_can_break_them) {
  const fs::path root = fs::temp_directory_path() / "dem2d_conclusions_test";
  fs::remove_all(root);
  thesis_like(root);
  // the calibrated reading: K_p far from Rankine, K_a matching Rankine with phi_peak, BUCT out
  // of range, a linear at-rest profile, the NC K0 far below Jaky
  write_summary(root / "calibrated" / "biaxial", {{"phi_peak", 35.0}, {"phi_c", 24.0}});
  write_summary(root / "calibrated" / "oedometer", {{"k0_plateau", 0.30}, {"cycles_k0_nc_spread", 0.01},
                                                    {"cycle1_k0_unload_50kPa", 0.80}, {"cycle3_k0_unload_50kPa", 0.84},
                                                    {"zeng_ni_rms", 0.02}, {"n_0_10_100kPa", 950},
                                                    {"n_80_90_100kPa", 700}, {"n_0_10_end", 960},
                                                    {"n_80_90_end", 690}, {"k0_end_unloading", 1.3}});
  write_summary(root / "calibrated" / "wall", {{"k_ramp_15_30kPa", 0.5}, {"layer_1_rest", 10}, {"layer_2_rest", 11},
                                               {"layer_3_rest", 12}, {"layer_4_rest", 13}, {"layer_5_rest", 14},
                                               {"kp_peak", 5.0}, {"ka", wall::rankine_ka(35.0)}});
  write_summary(root / "calibrated" / "stress_path", {{"phi_buct", 36.0}, {"phi_cbct_peak", 35.0}, {"phi_cbct_c", 24.0}},
                {{"buct_no_distinct_peak_a", false}, {"buct_dilates_throughout_a", true}});
  const auto cs = conclusions::evaluate(root.string());
  BOOST_TEST_REQUIRE(cs.size() == 6u);
  for (const auto& c : cs) {
    BOOST_TEST_REQUIRE(c.verdicts.size() == 2u);
    BOOST_TEST(c.verdicts[0].reading == "thesis");
    BOOST_TEST(c.verdicts[0].state == "holds", "conclusion " << c.number << ": " << c.verdicts[0].numbers << " / "
                                                              << c.verdicts[0].why);
    BOOST_TEST(c.verdicts[1].state == "does not hold", "conclusion " << c.number << ": " << c.verdicts[1].numbers);
    BOOST_TEST(!c.verdicts[1].why.empty());
  }
  BOOST_TEST(contains(cs[3].verdicts[1].why, "differs from Rankine"));
  BOOST_TEST(contains(cs[4].verdicts[1].why, "phi_peak"));
  BOOST_TEST(contains(cs[5].verdicts[1].why, "not between"));
  // a reading that did not run is not run
  fs::remove_all(root / "calibrated" / "wall");
  const auto cs2 = conclusions::evaluate(root.string());
  BOOST_TEST(cs2[3].verdicts[1].state == "not run");
  BOOST_TEST(conclusions::write_conclusions(root.string()) == 6);
  BOOST_TEST(fs::file_size(root / "conclusions.md") > 1000u);
  fs::remove_all(root);
}

BOOST_AUTO_TEST_SUITE_END()
