// The solver's promises that are not physics: all-pairs and the grid give the same bits,
// the same input gives the same bits (any thread count), a resumed run equals an
// uninterrupted one, and a scene of one grain builds no grid.
#include "io/h5_file.hpp"
#include "run/simulation.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <omp.h>

using namespace dem2d;

namespace {

// A pile of n grains dropped into a box, stick-slip + shifted-normal rolling (the thesis model).
Scene pile_scene(int n, double duration) {
  Scene s;
  s.source_file = "(test)";
  MaterialSpec m;
  m.name = "sand";
  m.contact.normal = {1.2e7, 41.38};
  m.contact.tangential = {9.6e6, 33.10, 0.5, 0.4};
  m.contact.rolling = {0.0, 0.5};
  s.materials.push_back(m);
  GroupSpec g;
  g.name = "g"; g.material = "sand";
  s.groups.push_back(g);
  s.tangential = TangentialLawKind::stick_slip;
  s.rolling = RollingLawKind::shifted_normal;
  s.gravity = Vec2(0, -9.81 * 1000);  // strong gravity settles the pile in few steps
  const int cols = int(std::sqrt(double(n))) + 1;
  const double d = 2.2e-3;
  for (int k = 0; k < n; ++k) {
    GrainSpec gs;
    const int i = k % cols, j = k / cols;
    gs.r = 0.5e-3 + 0.45e-3 * std::fmod(0.618034 * k, 1.0);  // deterministic polydispersity
    gs.x = d * (i + 0.5) + 0.2e-3 * (j % 2);
    gs.y = d * (j + 0.5);
    gs.vx = 0.01 * std::sin(1.7 * k);
    s.grains.inline_grains.push_back(gs);
  }
  const double w = d * cols;
  auto wall = [&](const char* name, Vec2 a, Vec2 b) {
    WallSpec ws;
    ws.name = name; ws.a = a; ws.b = b; ws.contact = m.contact;
    s.walls.push_back(ws);
  };
  wall("bottom", Vec2(-0.001, 0), Vec2(w + 0.001, 0));
  wall("left", Vec2(0, 0), Vec2(0, 1.5 * w));
  wall("right", Vec2(w, 0), Vec2(w, 1.5 * w));
  StageSpec st;
  st.name = "fall";
  st.end.duration = duration;
  s.stages.push_back(st);
  s.time_step.eps = 0.1;
  return s;
}

World run_steps(Scene s, NeighbourKind method, long long steps) {
  s.neighbour = method;
  World w = build_world(s);
  with_model(w, [&](auto model) {
    using S = Stepper<decltype(model)>;
    for (long long k = 0; k < steps; ++k) S::step(w, [](const World&) {});
  });
  return w;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void check_same_state(const World& a, const World& b) {
  BOOST_TEST(same_bits(a.g.x, b.g.x));
  BOOST_TEST(same_bits(a.g.y, b.g.y));
  BOOST_TEST(same_bits(a.g.vx, b.g.vx));
  BOOST_TEST(same_bits(a.g.omega, b.g.omega));
  BOOST_TEST(same_bits(a.g.fx, b.g.fx));
  BOOST_TEST(same_bits(a.g.torque, b.g.torque));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(world)

BOOST_AUTO_TEST_CASE(grid_and_all_pairs_give_identical_bits) {
  const Scene s = pile_scene(300, 1.0);
  const World a = run_steps(s, NeighbourKind::all_pairs, 3000);
  const World b = run_steps(s, NeighbourKind::cell_grid, 3000);
  BOOST_TEST(a.count_contacts() > 200u);  // the pile has formed contacts
  BOOST_TEST(a.rebuilds > 1);             // and the lists were rebuilt on the way
  check_same_state(a, b);
}

// A rebuild writes into the storage the pair arrays already have (core/reuse.hpp: fresh pages
// cost 11 us each on the machine this was written on), and carries the spring history over
// through the scratch it swaps with: rebuilt again at the same positions, the list, its
// storage and its history are what they were.
BOOST_AUTO_TEST_CASE(rebuild_reuses_the_pair_storage_and_carries_the_history) {
  std::vector<double> v;
  assign_reusing(v, 800, 1.0);
  BOOST_TEST(v.size() == 800u);
  BOOST_TEST(v.capacity() >= 900u);  // headroom of n / 8 for the next, slightly longer list
  World w = run_steps(pile_scene(300, 1.0), NeighbourKind::cell_grid, 1500);
  rebuild_pairs(w);  // the list of the present positions (the last was built at x_ref)
  const std::size_t np = w.pairs.size();
  BOOST_TEST(np > 300u);
  std::size_t loaded = 0;
  for (double d : w.cg.ds) loaded += d != 0.0;
  BOOST_TEST(loaded > 100u);  // springs are loaded, so the carry-over is tested
  std::size_t rolled = 0;
  for (double th : w.cg.theta) rolled += th != 0.0;
  BOOST_TEST(rolled > 100u);  // rolling springs are loaded too
  const std::vector<double> ds = w.cg.ds, wds = w.cw.ds, th = w.cg.theta, wth = w.cw.theta;
  const std::vector<index_t> pi = w.pairs.i, pj = w.pairs.j;
  const PairForce* force = w.cg.force.data();
  for (int k = 0; k < 3; ++k) {  // an odd count: the history ends in the scratch's buffer
    rebuild_pairs(w);
    BOOST_TEST(w.pairs.i == pi);
    BOOST_TEST(w.pairs.j == pj);
    BOOST_TEST(w.cg.force.data() == force);
    BOOST_TEST(same_bits(w.cg.ds, ds));
    BOOST_TEST(same_bits(w.cw.ds, wds));
    BOOST_TEST(same_bits(w.cg.theta, th));
    BOOST_TEST(same_bits(w.cw.theta, wth));
  }
}

BOOST_AUTO_TEST_CASE(same_input_same_bits_on_one_and_two_threads) {
  // large enough that the loops run in parallel (parallel_worth)
  const Scene s = pile_scene(4000, 1.0);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const World a = run_steps(s, NeighbourKind::cell_grid, 1500);
  const World a2 = run_steps(s, NeighbourKind::cell_grid, 1500);
  omp_set_num_threads(2);
  const World b = run_steps(s, NeighbourKind::cell_grid, 1500);
  omp_set_num_threads(saved);
  BOOST_TEST(a.count_contacts() > 1000u);
  // grain-wall contacts too: stage 3 runs them in the pair loop's parallel region
  std::size_t on_walls = 0;
  for (double fn : a.cw.fn) on_walls += fn > 0.0;
  BOOST_TEST(on_walls > 20u);
  check_same_state(a, a2);
  check_same_state(a, b);
}

// A step nobody observes runs stages 4, 5 and 6 in one pass along the grains
// (Stepper::finish_step). Steps observed one by one and steps
// observed one in seven give the same bits, on one and on two threads, for the plain and the
// thesis model; what the observer sees on the steps it is called is the same too.
BOOST_AUTO_TEST_CASE(unobserved_steps_give_the_bits_of_observed_ones) {
  const int saved = omp_get_max_threads();
  for (bool rolling : {false, true}) {
    Scene s = pile_scene(4000, 1.0);
    if (!rolling) { s.tangential = TangentialLawKind::visco_elastic; s.rolling = RollingLawKind::none; }
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      World a = build_world(s), b = build_world(s);
      BOOST_TEST(a.has_rolling() == rolling);
      std::vector<double> seen_a, seen_b;
      with_model(a, [&](auto model) {
        using S = Stepper<decltype(model)>;
        for (long long k = 0; k < 1500; ++k) {
          const bool due = k % 7 == 0;
          S::step(a, [&](const World& w) { if (due) seen_a.push_back(w.g.fx[17] + w.g.torque[4000 - 17]); });
          S::step(b, [&](const World& w) { seen_b.push_back(w.g.fx[17] + w.g.torque[4000 - 17]); }, due);
        }
      });
      BOOST_TEST(a.count_contacts() > 1000u);
      BOOST_TEST(a.rebuilds > 1);
      BOOST_TEST(seen_b.size() == std::size_t(1500 / 7 + 1));
      BOOST_TEST(same_bits(seen_a, seen_b));
      check_same_state(a, b);
    }
  }
  omp_set_num_threads(saved);
}

BOOST_AUTO_TEST_CASE(one_grain_scene_builds_no_grid) {
  Scene s = pile_scene(1, 0.01);
  const World w = build_world(s);
  BOOST_TEST(int(w.method) == int(NeighbourKind::all_pairs));
  BOOST_TEST(w.grid.cells() == 0u);
  // the frictionless model without rolling keeps no history arrays
  s.tangential = TangentialLawKind::coulomb;
  s.rolling = RollingLawKind::none;
  const World c = build_world(s);
  BOOST_TEST(c.cw.ds.empty());
  BOOST_TEST(c.cw.troll.empty());
}

BOOST_AUTO_TEST_CASE(resumed_run_ends_with_the_same_bits) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "dem2d_test_resume";
  fs::create_directories(dir);
  Scene s = pile_scene(200, 0.0);
  s.stages[0].end.duration = 2000 * 1e-9;  // replaced below once dt is known
  {
    const World w = build_world(s);
    s.stages[0].end.duration = 1500 * w.dt;
    StageSpec second;
    second.name = "friction_change";
    second.end.duration = 1500 * w.dt;
    second.changes.push_back({"materials.sand.mu_s", {0.3}});
    second.changes.push_back({"materials.sand.mu_k", {0.3}});
    s.stages.push_back(second);
  }
  ProbeSpec p;
  p.name = "energy"; p.kind = ProbeKind::energy;
  s.probes.push_back(p);
  s.output.every = 0.0;
  RunOptions o;
  o.quiet = true;
  o.scene_text = "";  // resume reads the scene back from the file: give it the text
  // the scene as TOML is what --resume needs; here we resume through the API with the scene in memory
  o.out_file = (dir / "full.h5").string();
  {
    Simulation a(s, o);
    a.run();
  }
  RunOptions ob = o;
  ob.out_file = (dir / "cut.h5").string();
  ob.stop_at_step = 2200;  // in the second stage
  {
    Simulation b(s, ob);
    const auto sum = b.run();
    BOOST_TEST(sum.interrupted);
  }
  {
    RunOptions oc = o;
    oc.out_file = ob.out_file;
    Simulation c = Simulation::resume_with_scene(s, ob.out_file, oc);
    c.run();
  }
  auto fa = h5::File::open_ro(o.out_file);
  auto fb = h5::File::open_ro(ob.out_file);
  const auto sa = fa.children("/snapshots"), sb = fb.children("/snapshots");
  BOOST_REQUIRE(!sa.empty());
  BOOST_TEST(sa.size() == sb.size());
  const std::string last = "/snapshots/" + sa.back();
  for (const char* f : {"/x", "/y", "/vx", "/vy", "/omega", "/theta"})
    BOOST_TEST(same_bits(fa.read_doubles(last + f), fb.read_doubles(last + f)), "snapshot field " << f);
  const auto ra = h5::read_series(fa, "/series/energy"), rb = h5::read_series(fb, "/series/energy");
  BOOST_TEST(ra.rows.size() == rb.rows.size());
  BOOST_TEST(ra.rows.size() == 3001u);
  bool all_same = ra.rows.size() == rb.rows.size();
  for (std::size_t k = 0; all_same && k < ra.rows.size(); ++k) all_same = same_bits(ra.rows[k], rb.rows[k]);
  BOOST_TEST(all_same);
}

BOOST_AUTO_TEST_CASE(stage_change_of_a_group_gravity_touches_only_that_group) {
  Scene s = pile_scene(10, 0.01);
  s.gravity = Vec2::Zero();
  GroupSpec chain;
  chain.name = "chain"; chain.material = "sand";
  s.groups.push_back(chain);
  for (int k = 5; k < 10; ++k) s.grains.inline_grains[std::size_t(k)].group = "chain";
  World w = build_world(s);
  BOOST_TEST(w.body_ax.empty());  // no gravity anywhere: no body-force term
  apply_change(w, s, SettingChange{"groups.chain.gravity", {0.0, -15000.0}});
  BOOST_REQUIRE(w.body_ay.size() == 10u);
  for (int k = 0; k < 10; ++k) BOOST_TEST(w.body_ay[std::size_t(k)] == (k >= 5 ? -15000.0 : 0.0));
}

BOOST_AUTO_TEST_SUITE_END()
