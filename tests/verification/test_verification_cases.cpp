// Every verification case at its default step under Boost.Test: one test per case, each
// row checked against its analytic reference and stated tolerance.
#define BOOST_TEST_MODULE dem2d_verification
#include "verification/case.hpp"
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>
#include <chrono>

namespace bdata = boost::unit_test::data;
using dem2d::verify::all_cases;

namespace {
std::vector<std::string> case_names() {
  std::vector<std::string> n;
  for (const auto& c : all_cases()) n.push_back(c.name);
  return n;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(verification)

BOOST_AUTO_TEST_CASE(every_case_is_present) {
  // the twelve cases of verification/all_cases.cpp: a case lost from the link fails here
  BOOST_TEST(all_cases().size() == 12u);
}

BOOST_DATA_TEST_CASE(case_at_default_step, bdata::make(case_names()), name) {
  const auto* c = dem2d::verify::find_case(name);
  BOOST_REQUIRE(c);
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = c->run(dem2d::verify::Options{});
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BOOST_TEST_MESSAGE(name << ": " << rows.size() << " checks in " << el << " s");
  BOOST_TEST(!rows.empty());
  for (const auto& r : rows)
    BOOST_CHECK_MESSAGE(r.pass, name << " / " << r.quantity << ": value " << r.value << " reference " << r.reference
                                     << " error " << r.error << " > tolerance " << r.tolerance);
}

BOOST_AUTO_TEST_SUITE_END()
