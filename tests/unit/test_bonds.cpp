// Bonds (the flexible chain, thesis 5.5.2): the law alone, the scene keys and their messages,
// the builder's chain, the exclusion of bonded pairs from the contact law, the time-step limit,
// the ramp of a group's gravity, and a checkpoint that carries the bonds.
#include "test_support.hpp"
#include <boost/test/unit_test.hpp>

#include "contact/bond_spring.hpp"
#include "run/simulation.hpp"
#include "scene/scene_toml.hpp"
#include "world/bond_stage.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"

#include <cmath>
#include <cstring>
#include <string>

using namespace dem2d;
using dem2d::test::contains;
using dem2d::test::error_of;
using dem2d::test::TmpDir;

namespace {

// Three chain grains on a floor below a free grain; the chain touches itself (d0 = 2 r).
const char* chain_scene = R"(
title = "chain"
[[materials]]
name = "sand"
kn = 1.2e7
ks = 9.6e6
nu_n = 41.38
nu_s = 33.1
mu_s = 0.5
[[groups]]
name = "sand"
[[groups]]
name = "chain"
gravity = [0.0, -100.0]
[grains]
list = [ { x = 0.0015, y = 0.0025, r = 0.0005 } ]
[bonds]
kn = 1.2e6
ks = 9.6e5
nu_n = 41.38
nu_s = 33.1
kr = 0.5
[[bonds.chains]]
group = "chain"
n = 3
r = 0.0005
start = [0.0005, 0.0015]
[[walls]]
name = "floor"
a = [-0.01, 0.0]
b = [0.01, 0.0]
kn = 1.2e7
[[stages]]
name = "settle"
duration = 0.002
set = { "groups.chain.gravity" = [0.0, -1000.0] }
ramp = ["groups.chain.gravity"]
[[stages]]
name = "hold"
duration = 0.001
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = chain_scene;
  const auto p = s.find(from);
  BOOST_REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(bonds)

BOOST_AUTO_TEST_CASE(law_gives_the_three_springs_and_dashpots) {
  BondParams p;  // Table 5.2
  double ds = 1e-6;
  BondKinematics k{-2e-6, 0.01, 0.02, 1e-3, 1e-6};  // stretched by 2 um, closing, sliding, bent
  const BondLoad l = bond_load(p, k, ds);
  BOOST_TEST(ds == 1e-6 + 0.02 * 1e-6);  // eq. 3.7
  // stretched: the normal force pulls (negative), the dashpot of the closing speed pushes
  BOOST_TEST(l.fn == 1.2e6 * -2e-6 + 41.38 * 0.01, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(l.ft == -9.6e5 * ds - 33.10 * 0.02, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(l.mi == -0.5e-3, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(bond_energy(p, -2e-6, 1e-6, 1e-3) == 0.5 * (1.2e6 * 4e-12 + 9.6e5 * 1e-12 + 0.5 * 1e-6),
             boost::test_tools::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(chain_is_built_after_the_other_grains_and_bonded_in_a_row) {
  const Scene s = parse_scene(chain_scene, "chain.toml");
  BOOST_TEST(s.bonds.chains.size() == 1u);
  const World w = build_world(s);
  BOOST_REQUIRE(w.n_grains() == 4u);
  BOOST_TEST(w.g.x[1] == 0.0005);
  BOOST_TEST(w.g.x[3] == 0.0025, boost::test_tools::tolerance(1e-15));
  BOOST_REQUIRE(w.bonds.size() == 2u);
  BOOST_TEST(w.bonds.i[0] == 1); BOOST_TEST(w.bonds.j[0] == 2);
  BOOST_TEST(w.bonds.i[1] == 2); BOOST_TEST(w.bonds.j[1] == 3);
  BOOST_TEST(w.bonds.rest[0] == 0.001, boost::test_tools::tolerance(1e-12));
  // bonded pairs are not contact candidates; the free grain's pairs with the chain are
  for (std::size_t p = 0; p < w.pairs.size(); ++p) {
    const auto key = std::make_pair(w.pairs.i[p], w.pairs.j[p]);
    BOOST_TEST(!(key == std::make_pair(index_t(1), index_t(2)) || key == std::make_pair(index_t(2), index_t(3))));
  }
  bool free_with_chain = false;
  for (std::size_t p = 0; p < w.pairs.size(); ++p) free_with_chain |= w.pairs.i[p] == 0;
  BOOST_TEST(free_with_chain);
}

BOOST_AUTO_TEST_CASE(on_top_lays_the_chain_above_the_highest_grain) {
  const Scene s = parse_scene(with("start = [0.0005, 0.0015]", "on_top = true\nx0 = 0.0\nlift = 1e-4"), "c.toml");
  const World w = build_world(s);
  // the free grain's top is 0.0025 + 0.0005; the chain's centres one radius and the lift above
  BOOST_TEST(w.g.y[1] == 0.003 + 0.0005 + 1e-4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w.g.y[3] == w.g.y[1]);
  BOOST_TEST(w.g.x[2] == 0.001, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(bad_bond_keys_name_the_key_the_value_and_what_is_expected) {
  const std::string e1 = error_of([] { parse_scene(with("kn = 1.2e6\n", "kn = -1.0\n"), "c.toml"); });
  BOOST_TEST(contains(e1, "key 'bonds.kn' = -1: expected a positive normal bond stiffness"), e1);
  const std::string e2 = error_of([] { parse_scene(with("kr = 0.5\n", "kr = 0.5\nlist = [[0, 7]]\n"), "c.toml"); });
  BOOST_TEST(contains(e2, "'bonds.list[0]' = [0, 7]: expected grain indices from 0 to 3"), e2);
  const std::string e3 = error_of([] { parse_scene(with("kr = 0.5\n", "kr = 0.5\nlist = [[0, 1], [1, 0]]\n"), "c.toml"); });
  BOOST_TEST(contains(e3, "bonded twice"), e3);
  const std::string e4 = error_of([] { parse_scene(with("kr = 0.5\n", "k_r = 0.5\n"), "c.toml"); });
  BOOST_TEST(contains(e4, "unknown key 'bonds.k_r'"), e4);
  BOOST_TEST(contains(e4, "did you mean 'kr'?"), e4);
  const std::string e5 = error_of([] { parse_scene(with("n = 3\n", "n = 1\n"), "c.toml"); });
  BOOST_TEST(contains(e5, "key 'bonds.chains[0].n' = 1: expected a number of grains >= 2"), e5);
  const std::string e6 = error_of([] { parse_scene(with("start = [0.0005, 0.0015]", "on_top = true"), "c.toml"); });
  BOOST_TEST(contains(e6, "needs key 'x0'"), e6);
  const std::string e7 = error_of([] { parse_scene(with("ramp = [\"groups.chain.gravity\"]", "ramp = [\"gravity\"]"), "c.toml"); });
  BOOST_TEST(contains(e7, "expected a key of this stage's set (groups.chain.gravity)"), e7);
  const std::string e8 = error_of([] { parse_scene(with("r = 0.0005\nstart", "r = 0.0005\nspacing = 0.0009\nstart"), "c.toml"); });
  BOOST_TEST(contains(e8, "expected a centre distance >= 2 r"), e8);
}

BOOST_AUTO_TEST_CASE(time_step_limit_includes_the_bond_oscillators) {
  // a stiff bending spring on light grains is the fastest oscillator of the scene
  Scene s = parse_scene(with("kr = 0.5\n", "kr = 50.0\n"), "c.toml");
  const World w = build_world(s);
  const TimeStepInfo ts = choose_time_step(w, s.time_step);
  BOOST_TEST(contains(ts.limiting, "bond shear + bending"), ts.limiting);
  const double m = 2600 * pi * 0.0005 * 0.0005, I = 0.5 * m * 0.0005 * 0.0005;
  const double w2 = 2 * (6 * 9.6e5 / m + 2 * 50.0 / I), gamma = 2 * 6 * 33.1 / m;
  const double zeta = gamma / (2 * std::sqrt(w2));
  BOOST_TEST(ts.dt_critical == scheme_limit_accumulated_spring(std::sqrt(w2), zeta), boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(ramp_raises_the_group_gravity_linearly_and_ends_at_its_target) {
  const Scene s = parse_scene(chain_scene, "chain.toml");
  RunOptions o;
  o.quiet = true;
  o.write_file = false;
  Simulation sim(s, o);
  double mid = 0, free_g = 1;
  sim.run([&](const World& w) {
    if (std::abs(w.t - 0.001) < 0.5 * w.dt) { mid = w.body_ay[1]; free_g = w.body_ay[0]; }
  });
  // half way through the 2 ms ramp from -100 to -1000
  BOOST_TEST(mid == -550.0, boost::test_tools::tolerance(2e-3));
  BOOST_TEST(free_g == 0.0);  // the other group keeps its own (none)
  BOOST_TEST(sim.world().body_ay[3] == -1000.0);
}

BOOST_AUTO_TEST_CASE(bonded_pair_feels_no_contact_force_when_pressed) {
  // two bonded grains pressed together by 1 um: only the bond's normal spring pushes
  Scene s = parse_scene(R"(
duration = 0
[[materials]]
name = "m"
kn = 1.2e7
[grains]
list = [ [0.0, 0.0, 0.0005], [0.000999, 0.0, 0.0005] ]
[bonds]
kn = 1.2e6
list = [[0, 1]]
)", "p.toml");
  World w = build_world(s);
  w.bonds.rest[0] = 0.001;  // rest at touching: the pair is 1 um shorter than that
  with_model(w, [&](auto m) { Stepper<decltype(m)>::forces(w); });
  BOOST_TEST(w.g.fx[0] == -1.2e6 * 1e-6, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(w.g.fx[1] == 1.2e6 * 1e-6, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(checkpoint_carries_the_bonds_and_resumes_to_the_same_bits) {
  TmpDir tmp("dem2d_bonds_");
  const Scene s = parse_scene(chain_scene, "chain.toml");
  World straight;
  {
    RunOptions o;
    o.quiet = true;
    o.write_file = false;
    Simulation sim(s, o);
    sim.run();
    straight = sim.world();
  }
  const std::string file = tmp.file("cut.h5");
  {
    RunOptions o;
    o.quiet = true;
    o.out_file = file;
    o.stop_at_step = 700;  // inside the ramp
    Simulation sim(s, o);
    BOOST_REQUIRE(sim.run().interrupted);
  }
  RunOptions o;
  o.quiet = true;
  o.out_file = file;
  Simulation r = Simulation::resume_with_scene(s, file, o);
  r.run();
  const World& w = r.world();
  BOOST_TEST(w.step == straight.step);
  BOOST_TEST(std::memcmp(w.g.y.data(), straight.g.y.data(), w.n_grains() * sizeof(double)) == 0);
  BOOST_TEST(std::memcmp(w.bonds.ds.data(), straight.bonds.ds.data(), w.bonds.size() * sizeof(double)) == 0);
  BOOST_TEST(std::memcmp(w.g.theta.data(), straight.g.theta.data(), w.n_grains() * sizeof(double)) == 0);
}

BOOST_AUTO_TEST_SUITE_END()
