// The JSON files through nlohmann::json (validation/study/json_file.hpp): committed baselines,
// summary.json and run stamp read back with the bits of their text, numbers written and read
// back with their bits (NaN as null), and errors naming the file, the line and the member.
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"
#include "validation/audit/baseline_file.hpp"
#include "validation/study/json_file.hpp"
#include "validation/study/run_plan.hpp"
#include "validation/study/summary_reader.hpp"

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <utility>

using namespace dem2d;
using namespace dem2d::study;
using dem2d::test::contains;
using dem2d::test::error_of;

namespace {

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string source_file(const std::string& rel) {
  std::ifstream f(std::string(DEM2D_SOURCE_DIR) + "/" + rel);
  BOOST_REQUIRE_MESSAGE(f, "cannot open " + rel);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A number token of the file's text as strtod reads it (null: NaN).
double token(const std::string& t) { return t == "null" ? no_value : std::strtod(t.c_str(), nullptr); }

// name -> the tokens of the two members after "name" (by the pattern), straight from the text.
std::map<std::string, std::pair<std::string, std::string>> tokens(const std::string& text, const std::string& pattern) {
  std::map<std::string, std::pair<std::string, std::string>> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out[(*it)[1].str()] = {(*it)[2].str(), (*it)[3].str()};
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(json_files)

BOOST_AUTO_TEST_CASE(a_committed_baseline_reads_with_the_bits_of_its_text) {
  for (const std::string rel : {"data/baselines/biaxial.full.json", "data/baselines/verification.json"}) {
    const std::string text = source_file(rel);
    const audit::Baseline b = audit::read_baseline(std::string(DEM2D_SOURCE_DIR) + "/" + rel);
    const auto t = tokens(text, R"re("name":\s*"([^"]*)",\s*"value":\s*([^,\s]+),\s*"unit":\s*"[^"]*",\s*"band":\s*([^,\s]+))re");
    BOOST_TEST_CONTEXT(rel) {
      BOOST_TEST(b.quantities.size() > 20u);
      BOOST_TEST(t.size() == b.quantities.size());
      for (const auto& q : b.quantities) {
        const auto it = t.find(q.name);
        BOOST_REQUIRE_MESSAGE(it != t.end(), q.name + " not found in the text");
        BOOST_TEST(same_bits(q.value, token(it->second.first)), q.name << ": " << it->second.first);
        BOOST_TEST(same_bits(q.band, token(it->second.second)), q.name << " band: " << it->second.second);
      }
    }
  }
  // an ensemble band's sd and samples, a verification row's reference and tolerance
  const audit::Baseline e = audit::read_baseline(std::string(DEM2D_SOURCE_DIR) + "/data/baselines/biaxial.full.json");
  const audit::Quantity* s = e.find("sigma1_peak_s3_50kPa");
  BOOST_REQUIRE(s);
  BOOST_TEST(s->band_kind == "ensemble_sd");
  BOOST_TEST(s->sd == 2.42904);
  BOOST_TEST(s->samples == 5);
  const audit::Baseline v = audit::read_baseline(std::string(DEM2D_SOURCE_DIR) + "/data/baselines/verification.json");
  int with_tolerance = 0;
  for (const auto& q : v.quantities) with_tolerance += std::isfinite(q.tolerance) && std::isfinite(q.reference);
  BOOST_TEST(with_tolerance > 10);
}

BOOST_AUTO_TEST_CASE(a_committed_summary_reads_with_the_bits_of_its_text) {
  // an ensemble's summary (extra members: seeds, runs, sd, ci95, values), thesis values null
  // where the thesis gives none, integers where the writer wrote them
  const std::string rel = "reports/biaxial/summary.json";
  const std::string text = source_file(rel);
  const Report r = read_summary(std::string(DEM2D_SOURCE_DIR) + "/" + rel);
  const auto t = tokens(text, R"re("name":\s*"([^"]*)",\s*"value":\s*([^,\s]+),\s*"thesis":\s*([^,\s]+))re");
  BOOST_TEST(r.study == "biaxial");
  BOOST_TEST(r.size == "full");
  BOOST_TEST(r.metrics.size() > 50u);
  BOOST_TEST(t.size() == r.metrics.size());
  int nulls = 0;
  for (const auto& m : r.metrics) {
    const auto it = t.find(m.name);
    BOOST_REQUIRE_MESSAGE(it != t.end(), m.name + " not found in the text");
    BOOST_TEST(same_bits(m.value, token(it->second.first)), m.name << ": " << it->second.first);
    BOOST_TEST(same_bits(m.thesis, token(it->second.second)), m.name << " thesis: " << it->second.second);
    nulls += it->second.second == "null";
  }
  BOOST_TEST(nulls > 0);
  std::smatch g;
  BOOST_REQUIRE(std::regex_search(text, g, std::regex(R"re("grains":\s*(\d+))re")));
  BOOST_TEST(r.grains == std::stoul(g[1].str()));
  BOOST_TEST(!r.checks.empty());
  BOOST_TEST(!r.items.empty());
  // the same file through the ensemble's own members
  const Json j = read_json_file(std::string(DEM2D_SOURCE_DIR) + "/" + rel);
  BOOST_TEST(number_of(j, "samples", rel) >= 2);
  BOOST_TEST(array_of(j, "runs", rel).size() == std::size_t(number_of(j, "samples", rel)));
}

BOOST_AUTO_TEST_CASE(numbers_read_back_with_their_bits_and_nan_as_null) {
  const std::vector<double> xs = {0.1 + 0.2, 1.0 / 3.0, -0.0, 5e-324, DBL_MAX, -3.1918940113744e-14, 1e21, 30.0, 153};
  Json a = Json::array();
  for (double x : xs) a.push_back(x);
  a.push_back(no_value);
  a.push_back(HUGE_VAL);
  const std::string text = json_text(a);
  BOOST_TEST(contains(text, "null"));
  const Json b = parse_json(text, "(test)");
  BOOST_REQUIRE(b.size() == xs.size() + 2);
  for (std::size_t k = 0; k < xs.size(); ++k) BOOST_TEST(same_bits(as_number(b[k]), xs[k]), k << ": " << b[k].dump());
  BOOST_TEST(std::isnan(as_number(b[xs.size()])));
  BOOST_TEST(std::isnan(as_number(b[xs.size() + 1])));
  BOOST_TEST(six_digits(2.0 / 3.0) == 0.666667);
  BOOST_TEST(std::isnan(six_digits(no_value)));
}

BOOST_AUTO_TEST_CASE(typed_reads_name_the_member) {
  const Json o = parse_json(R"({"n": 2, "s": "text", "z": null, "a": [1, "x"], "b": true})", "o.json");
  BOOST_TEST(number_of(o, "n", "o.json") == 2.0);
  BOOST_TEST(std::isnan(number_of(o, "z", "o.json")));
  BOOST_TEST(contains(error_of([&] { number_of(o, "s", "o.json"); }), "o.json: \"s\" is a string; expected a number"));
  BOOST_TEST(contains(error_of([&] { number_of(o, "q", "o.json"); }), "o.json: no \"q\"; expected a number"));
  BOOST_TEST(number_or(o, "q", 7.0) == 7.0);
  BOOST_TEST(std::isnan(number_or(o, "s", 7.0)));
  BOOST_TEST(string_of(o, "s", "o.json") == "text");
  BOOST_TEST(string_or(o, "n", "fallback") == "fallback");
  BOOST_TEST(contains(error_of([&] { string_of(o, "b", "o.json"); }), "\"b\" is a boolean; expected a string"));
  BOOST_TEST(array_of(o, "a", "o.json").size() == 2u);
  BOOST_TEST(contains(error_of([&] { array_of(o, "q", "o.json"); }), "\"q\" is absent; expected an array"));
  BOOST_TEST(member(o, "q") == nullptr);
  BOOST_TEST(member(Json::array(), "n") == nullptr);
  BOOST_TEST(as_string(o["a"][1]) == "x");
  BOOST_TEST(as_string(o["a"][0]).empty());
  // a syntax error: the file and the line
  const std::string e = error_of([] { parse_json("{\n  \"a\": 1,\n}\n", "cut.json"); });
  BOOST_TEST(contains(e, "cut.json: line 3: syntax error"), e);
  BOOST_TEST(contains(error_of([] { read_json_file("/nonexistent/none.json"); }), "no such file"));
  // strings round-trip whatever they hold
  const std::string odd = "a \"quoted\" back\\slash, tab\t, newline\n, bell\x07, é";
  BOOST_TEST(parse_json(json_text(Json(odd)), "(test)").get<std::string>() == odd);
}

BOOST_AUTO_TEST_CASE(a_committed_stamp_of_one_line_is_still_read) {
  // reports/calibrated/laws/run.json, written on one line before stamps went through nlohmann
  const RunSpec r{"laws", "laws", "full", 0, std::string(DEM2D_SOURCE_DIR) + "/reports/calibrated/laws"};
  BOOST_TEST(run_present(r));
  BOOST_TEST(stamped_pass(r));
  BOOST_TEST(run_complete(r, "e6bc193442a4 exe ac2628f8bef39132 set materials.sand.psi=0.17"));
  BOOST_TEST(!run_complete(r, "another key"));
  BOOST_TEST(!run_present({"laws", "laws", "smoke", 0, r.out}));  // another size
  BOOST_TEST(!run_present({"laws", "laws", "full", 1, r.out}));   // another seed
}

BOOST_AUTO_TEST_SUITE_END()
