// Each law's parameter group owns its rows and its rules (contact/contact_param_groups.hpp):
// the table is the groups' rows gathered in the order of docs/scenes.md, once each; every
// row's range refuses what its message says it refuses; the tangential rule mu_k <= mu_s
// (thesis eq. 3.8) names both keys and values; and the scene reader and the sample recipe
// refuse through the same validate_contact, with the same text.
#include "test_support.hpp"
#include "contact/contact_param_groups.hpp"
#include "contact/contact_param_table.hpp"
#include "sample/isotropic_compression.hpp"
#include "scene/scene_toml.hpp"

#include <boost/test/unit_test.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace dem2d;

namespace {

using dem2d::test::contains;
using dem2d::test::error_of;

struct Group {
  const char* name;
  ContactLaw law;
  const std::vector<ContactParamRow>& rows;
};
std::vector<Group> groups() {
  return {{"normal", ContactLaw::normal, normal_param_rows()},
          {"tangential", ContactLaw::tangential, tangential_param_rows()},
          {"rolling", ContactLaw::rolling, rolling_param_rows()}};
}

// The contact keys in the order docs/scenes.md's [[materials]] table lists them.
std::vector<std::string> documented_keys() {
  std::ifstream in(std::string(DEM2D_SOURCE_DIR) + "/docs/scenes.md");
  BOOST_REQUIRE(in.good());
  std::vector<std::string> keys;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto e = line.find('`', 3);
    const std::string key = line.substr(3, e - 3);
    if (find_contact_param(key) && std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    if (key == "rolling_stiffness") break;  // the end of the [[materials]] contact keys
  }
  return keys;
}

// Valid in every row and rule: kn > 0, rolling_stiffness > 0 (its default), and mu_k = 0, so
// that any mu_s in its range keeps mu_k <= mu_s and only the rows speak.
ContactParams valid_params() {
  ContactParams p;
  p.normal = {1.2e7, 41.38};
  p.tangential = {9.6e6, 33.10, 0.4, 0.0};
  return p;
}

const char* minimal_grains = "[grains]\nlist = [[0, 0, 0.001]]\n";

}  // namespace

BOOST_AUTO_TEST_SUITE(contact_param_rows)

BOOST_AUTO_TEST_CASE(table_is_the_groups_rows_in_the_documented_order_with_unique_keys) {
  const auto& table = contact_param_table();
  const std::vector<std::string> doc = {"kn",   "ks",   "nu_n",           "nu_s", "mu_s",
                                        "mu_k", "rolling_damping", "psi",  "rolling_stiffness"};
  BOOST_TEST(contact_param_keys() == doc, boost::test_tools::per_element());
  BOOST_TEST(documented_keys() == doc, boost::test_tools::per_element());

  std::set<std::string> keys;
  for (const auto& row : table) keys.insert(row.key);
  BOOST_TEST(keys.size() == table.size());

  std::size_t total = 0;
  for (const auto& g : groups()) {
    total += g.rows.size();
    std::size_t last = 0;  // each group's rows keep their group's order in the table
    for (std::size_t k = 0; k < g.rows.size(); ++k) {
      const ContactParamRow& gr = g.rows[k];
      BOOST_TEST((gr.law == g.law), g.name << ": " << gr.key);
      const ContactParamRow* tr = find_contact_param(gr.key);
      BOOST_REQUIRE_MESSAGE(tr, g.name << ": " << gr.key << " is not in the table");
      BOOST_TEST((tr->field == gr.field && tr->law == gr.law && tr->lower == gr.lower &&
                  tr->lower_open == gr.lower_open && tr->mix == gr.mix),
                 gr.key);
      BOOST_TEST(std::strcmp(tr->unit, gr.unit) == 0, gr.key);
      BOOST_TEST(std::strcmp(tr->expected, gr.expected) == 0, gr.key);
      const std::size_t at = std::size_t(tr - table.data());
      if (k > 0) BOOST_TEST(at > last, g.name << ": " << gr.key << " before the group's previous row");
      last = at;
    }
  }
  BOOST_TEST(total == table.size());
}

BOOST_AUTO_TEST_CASE(each_row_range_rejects_its_boundary_and_nan_as_its_message_says) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : contact_param_table()) {
    const double above = std::nextafter(row.lower, 1.0), below = std::nextafter(row.lower, -1.0);
    BOOST_TEST(!row.in_range(nan), row.key);
    BOOST_TEST(row.in_range(above), row.key);
    BOOST_TEST(!row.in_range(below), row.key);
    BOOST_TEST(row.in_range(row.lower) == !row.lower_open, row.key);
    BOOST_TEST(row.lower == 0.0, row.key);
    // the message says which: "a positive ..." for lower_open, ">= 0" for a closed bound
    const std::string expected = row.expected;
    BOOST_TEST((row.lower_open ? contains(expected, "positive") : contains(expected, ">= 0")),
               row.key << ": " << expected);
    BOOST_TEST((row.lower_open ? !contains(expected, ">= 0") : !contains(expected, "positive")),
               row.key << ": " << expected);

    // validate_contact refuses the same values with the row's message
    auto with = [&](double v) {
      ContactParams p = valid_params();
      row.ref(p) = v;
      return error_of([&] { validate_contact(p, "materials.m"); });
    };
    BOOST_TEST(with(nan) == fmt::format("materials.m: {} = nan: expected {}", row.key, row.expected));
    BOOST_TEST(with(below) == fmt::format("materials.m: {} = {}: expected {}", row.key, below, row.expected));
    BOOST_TEST(with(row.lower) ==
                   (row.lower_open ? fmt::format("materials.m: {} = 0: expected {}", row.key, row.expected) : ""),
               row.key);
    BOOST_TEST(with(above) == "", row.key);
  }
  BOOST_TEST(error_of([] { validate_contact(valid_params(), "materials.m"); }) == "");
}

BOOST_AUTO_TEST_CASE(validate_rejects_mu_k_above_mu_s_naming_both_and_accepts_equal) {
  TangentialParams t = valid_params().tangential;
  t.mu_s = 0.4;
  t.mu_k = 0.5;
  const std::string m = validate(t);
  BOOST_TEST(m == "mu_k = 0.5 > mu_s = 0.4: the kinetic friction coefficient must not exceed the static one");
  t.mu_k = 0.4;
  BOOST_TEST(validate(t) == "");
  t.mu_s = t.mu_k = 0.0;  // the frictionless compression (thesis 3.7)
  BOOST_TEST(validate(t) == "");

  ContactParams p = valid_params();
  p.tangential.mu_s = 0.4;
  p.tangential.mu_k = 0.5;
  const std::string e = error_of([&] { validate_contact(p, "walls.w"); });
  BOOST_TEST(e == "walls.w: " + m, e);
  p.tangential.mu_k = 0.4;
  BOOST_TEST(error_of([&] { validate_contact(p, "walls.w"); }) == "");
  // the normal and rolling groups tie none of their keys together
  BOOST_TEST(validate(p.normal) == "");
  BOOST_TEST(validate(p.rolling) == "");
}

BOOST_AUTO_TEST_CASE(scene_reader_runs_the_group_validate) {
  ContactParams p = valid_params();
  p.normal.kn = 1e7;
  p.tangential.mu_s = 0.4;
  p.tangential.mu_k = 0.5;
  const std::string rule = error_of([&] { validate_contact(p, "materials.sand"); });
  BOOST_REQUIRE(!rule.empty());

  const std::string material = error_of([] {
    parse_scene(std::string("duration = 1\n[[materials]]\nname = \"sand\"\nkn = 1e7\nmu_s = 0.4\nmu_k = 0.5\n") +
                    minimal_grains,
                "scene.toml");
  });
  BOOST_TEST(material.rfind("scene.toml: " + rule + " (line ", 0) == 0u, material);

  // a wall's own table, and an interaction's
  const std::string base = std::string("duration = 1\n[[materials]]\nname = \"sand\"\nkn = 1e7\nmu_s = 0.4\n") + minimal_grains;
  const std::string wall = error_of([&] {
    parse_scene(base + "[[walls]]\nname = \"w\"\na = [-1, 0]\nb = [1, 0]\nkn = 1e7\nmu_s = 0.2\nmu_k = 0.3\n", "scene.toml");
  });
  BOOST_TEST(contains(wall, "scene.toml: walls.w: mu_k = 0.3 > mu_s = 0.2: the kinetic friction coefficient"), wall);
  const std::string pair = error_of([&] {
    parse_scene(base + "[[materials]]\nname = \"clay\"\nkn = 1e7\nmu_s = 0.6\n"
                       "[[interactions]]\nmaterials = [\"sand\", \"clay\"]\nmu_k = 0.6\n",
                "scene.toml");
  });
  // mu_s of the pair is the mean 0.5 of the two materials' (docs/scenes.md, [[interactions]])
  BOOST_TEST(contains(pair, "interactions[0] (sand-clay): mu_k = 0.6 > mu_s = 0.5: the kinetic friction coefficient"),
             pair);

  // the sample recipe's contact values go through the same check
  sample::Recipe r;
  r.contact.tangential.mu_s = 0.4;
  r.contact.tangential.mu_k = 0.5;
  const std::string recipe = error_of([&] { sample::validate(r); });
  BOOST_TEST(recipe == "recipe: " + rule.substr(std::string("materials.sand: ").size()), recipe);
  r.contact.tangential.mu_k = 0.4;
  BOOST_TEST(error_of([&] { sample::validate(r); }) == "");
}

BOOST_AUTO_TEST_SUITE_END()
