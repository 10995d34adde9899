// Scene files: defaults, the four shipped scenes (parse + geometry), and the messages
// people get for mistakes (key path, value, expected, closest valid key, line).
#include "test_support.hpp"
#include <boost/test/unit_test.hpp>

#include "scene/closest_key.hpp"
#include "scene/scene_toml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

using namespace dem2d;

namespace {

using dem2d::test::contains;
using dem2d::test::error_of;


const char* minimal = R"(
duration = 1.5
[[materials]]
name = "sand"
kn = 1.0e7
mu_s = 0.3
[grains]
list = [ { x = 0.0, y = 0.0, r = 0.001 } ]
)";

std::string scene_path(const std::string& file) {
  return std::string(DEM2D_SOURCE_DIR) + "/data/scenes/" + file;
}

double dist_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Overlap (> 0) or gap (< 0) of grain i with wall w.
double wall_overlap(const Scene& s, std::size_t i, std::size_t w) {
  const GrainSpec& g = s.grains.inline_grains[i];
  return g.r - dist_to_segment(Vec2(g.x, g.y), s.walls[w].a, s.walls[w].b);
}
double pair_overlap(const Scene& s, std::size_t i, std::size_t j) {
  const GrainSpec& a = s.grains.inline_grains[i];
  const GrainSpec& b = s.grains.inline_grains[j];
  return a.r + b.r - std::hypot(a.x - b.x, a.y - b.y);
}
std::size_t wall_index(const Scene& s, const std::string& name) {
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    if (s.walls[w].name == name) return w;
  BOOST_FAIL("no wall " + name);
  return 0;
}
double mass(const Scene& s, std::size_t i) {
  const GrainSpec& g = s.grains.inline_grains[i];
  return s.materials.front().density * pi * g.r * g.r;
}

// Every initial overlap is at most what the grain's own weight needs (m |g| / kn, the static
// overlap on a floor, +0.1 % for the rounding of the written decimals) or 1e-12 m.
void check_no_initial_overlap(const Scene& s) {
  const double kn = s.materials.front().contact.normal.kn;
  for (std::size_t i = 0; i < s.grains.inline_grains.size(); ++i) {
    const double allowed = std::max(1e-12, 1.001 * mass(s, i) * s.gravity.norm() / kn);
    for (std::size_t w = 0; w < s.walls.size(); ++w) BOOST_TEST(wall_overlap(s, i, w) <= allowed);
    for (std::size_t j = i + 1; j < s.grains.inline_grains.size(); ++j)
      BOOST_TEST(pair_overlap(s, i, j) <= 1e-12);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(scene_toml)

BOOST_AUTO_TEST_CASE(closest_key_suggests_typos_only) {
  // Hand-counted distances: one deletion, one transposition, case ignored, three edits.
  BOOST_TEST(edit_distance("mu_kk", "mu_k") == 1u);
  BOOST_TEST(edit_distance("nk", "kn") == 1u);
  BOOST_TEST(edit_distance("KN", "kn") == 0u);
  BOOST_TEST(edit_distance("kitten", "sitting") == 3u);
  const std::vector<std::string> keys = {"name", "density", "kn", "ks", "mu_s", "mu_k"};
  BOOST_TEST(closest_key("mu_kk", keys) == "mu_k");
  BOOST_TEST(closest_key("densty", keys) == "density");
  BOOST_TEST(closest_key("dens", keys) == "density");  // prefix
  BOOST_TEST(closest_key("colour", keys) == "");       // nothing close
  BOOST_TEST(closest_key("z", {"x", "y"}) == "");      // a full replacement is no typo
}

BOOST_AUTO_TEST_CASE(minimal_scene_gets_the_documented_defaults) {
  const Scene s = parse_scene(minimal, "min.toml");
  BOOST_TEST(s.source_file == "min.toml");
  BOOST_TEST(s.title == "");
  BOOST_TEST(s.gravity.norm() == 0.0);
  BOOST_TEST((s.tangential == TangentialLawKind::visco_elastic));
  BOOST_TEST((s.rolling == RollingLawKind::none));
  BOOST_TEST(s.clip_normal);
  BOOST_TEST((s.neighbour == NeighbourKind::automatic));
  BOOST_TEST(s.skin == 0.0);
  BOOST_REQUIRE(s.materials.size() == 1u);
  const MaterialSpec& m = s.materials[0];
  BOOST_TEST(m.density == 2600.0);
  BOOST_TEST(m.contact.normal.kn == 1.0e7);
  BOOST_TEST(m.contact.normal.nu_n == 0.0);
  BOOST_TEST(m.contact.tangential.ks == 0.0);
  BOOST_TEST(m.contact.tangential.nu_s == 0.0);
  BOOST_TEST(m.contact.tangential.mu_s == 0.3);
  BOOST_TEST(m.contact.tangential.mu_k == 0.3);  // mu_k defaults to mu_s
  BOOST_TEST(m.contact.rolling.damping == 0.0);
  BOOST_TEST(m.contact.rolling.psi == 0.5);
  BOOST_REQUIRE(s.groups.size() == 1u);  // the implicit group
  BOOST_TEST(s.groups[0].name == "default");
  BOOST_TEST(s.groups[0].material == "sand");
  BOOST_TEST(!s.groups[0].lock_rotation);
  BOOST_TEST(!s.groups[0].velocity.has_value());
  BOOST_REQUIRE(s.grains.inline_grains.size() == 1u);
  BOOST_TEST(s.grains.inline_grains[0].group == "default");
  BOOST_TEST(s.grains.inline_grains[0].r == 0.001);
  BOOST_TEST(s.grains.inline_grains[0].vx == 0.0);
  BOOST_TEST(s.grains.snapshot_file == "");
  BOOST_TEST(s.grains.snapshot_index == -1);
  BOOST_TEST(s.walls.empty());
  BOOST_TEST(s.time_step.dt == 0.0);
  BOOST_TEST(s.time_step.eps == 0.02);
  BOOST_TEST(!s.time_step.force);
  BOOST_REQUIRE(s.stages.size() == 1u);  // from the top-level duration
  BOOST_TEST(s.stages[0].name == "main");
  BOOST_TEST(s.stages[0].end.duration == 1.5);
  BOOST_TEST(s.stages[0].end.quantity == "");
  BOOST_TEST(s.probes.empty());
  BOOST_TEST(s.output.file == "out.h5");
  BOOST_TEST(s.output.every == 0.0);
  BOOST_TEST(s.max_overlap_fraction == 0.5);
  BOOST_TEST(s.flat_parameters.at("materials.sand.kn") == "1e7");
  BOOST_TEST(s.flat_parameters.at("grains.list[0].r") == "0.001");
  BOOST_TEST(s.flat_parameters.at("duration") == "1.5");
}

BOOST_AUTO_TEST_CASE(walls_servo_listed_contacts_stages_probes) {
  const Scene s = parse_scene(R"(
gravity = [0, -9.81]
[model]
tangential = "stick_slip"
[neighbour]
method = "listed"
contacts = [[0, 1]]
[[materials]]
name = "a"
kn = 2e7
mu_s = 0.5
mu_k = 0.4
[[materials]]
name = "b"
kn = 1e7
[[interactions]]
materials = ["a", "b"]
mu_s = 0.2
[[groups]]
name = "g"
material = "b"
velocity = [1e-3, 0]
[grains]
list = [ [0.0, 0.0, 0.001], { x = 0.003, y = 0.0, r = 0.002, group = "g" } ]
[[walls]]
name = "top"
a = [-1, 1]
b = [1, 1]
material = "a"
ks = 5
motion = "servo"
servo = { target_stress = 1e4, direction = [0, -2], between = ["l", "r"] }
[[walls]]
name = "l"
a = [-1, 0]
b = [-1, 1]
kn = 3e7
[[walls]]
name = "r"
a = [1, 0]
b = [1, 1]
kn = 3e7
motion = "translate"
velocity = [[0, 0, 0], [0.5, 1e-4, 0]]
[[stages]]
name = "one"
until = { quantity = "walls.top.position_y", below = 0.9, max_duration = 2 }
set = { "walls.top.servo.target_stress" = 2e4, walls.r.velocity = [0, 0], gravity = [0, 0] }
[[stages]]
duration = 1
set = { "materials.a.mu_s" = 0.3, "materials.a.mu_k" = 0.3 }
[[probes]]
kind = "contact"
grain = 1
wall = "top"
[[probes]]
name = "e"
kind = "energy"
every = 1e-3
)",
                              "full.toml");
  BOOST_TEST(s.gravity.y() == -9.81);
  BOOST_TEST((s.tangential == TangentialLawKind::stick_slip));
  BOOST_REQUIRE(s.listed_contacts.size() == 1u);
  BOOST_TEST(s.listed_contacts[0].first == 0);
  BOOST_TEST(s.listed_contacts[0].second == 1);
  // Interaction: keys not given are the mean of the two materials; mu_s given sets mu_k.
  BOOST_REQUIRE(s.interactions.size() == 1u);
  BOOST_TEST(s.interactions[0].contact.normal.kn == 1.5e7);
  BOOST_TEST(s.interactions[0].contact.tangential.mu_s == 0.2);
  BOOST_TEST(s.interactions[0].contact.tangential.mu_k == 0.2);
  BOOST_TEST(s.grains.inline_grains[0].group == "g");  // compact form: the first group
  BOOST_TEST(s.grains.inline_grains[1].r == 0.002);
  BOOST_TEST(s.groups[0].velocity->x() == 1e-3);
  // A wall copies its material's contact keys, then its own keys override them.
  const WallSpec& top = s.walls[0];
  BOOST_TEST(top.contact.normal.kn == 2e7);
  BOOST_TEST(top.contact.tangential.ks == 5.0);
  BOOST_TEST(top.contact.tangential.mu_k == 0.4);
  BOOST_TEST((top.motion == WallMotionKind::servo));
  BOOST_TEST(top.servo.direction.y() == -1.0);  // normalised from [0, -2]
  BOOST_TEST(top.servo.alpha == 0.5);
  BOOST_TEST(top.servo.between.size() == 2u);
  BOOST_REQUIRE(s.walls[2].velocity.size() == 2u);
  BOOST_TEST(s.walls[2].velocity[1].t_start == 0.5);
  BOOST_TEST(s.walls[2].velocity[1].velocity.x() == 1e-4);
  BOOST_REQUIRE(s.stages.size() == 2u);
  BOOST_TEST(s.stages[0].end.quantity == "walls.top.position_y");
  BOOST_TEST((s.stages[0].end.compare == Compare::below));
  BOOST_TEST(s.stages[0].end.value == 0.9);
  BOOST_TEST(s.stages[0].end.max_duration == 2.0);
  BOOST_TEST(s.stages[0].end.duration == 0.0);
  BOOST_REQUIRE(s.stages[0].changes.size() == 3u);
  // Quoted dotted keys and unquoted (nested) ones give the same paths.
  std::vector<std::string> keys;
  for (const auto& ch : s.stages[0].changes) keys.push_back(ch.key());
  std::sort(keys.begin(), keys.end());
  BOOST_TEST(keys[0] == "gravity");
  BOOST_TEST(keys[1] == "walls.r.velocity");
  BOOST_TEST(keys[2] == "walls.top.servo.target_stress");
  BOOST_TEST(s.stages[1].name == "stage2");
  BOOST_TEST(s.probes[0].name == "contact_0");
  BOOST_TEST(s.probes[0].wall == "top");
  BOOST_TEST(s.probes[1].every == 1e-3);
}

BOOST_AUTO_TEST_CASE(single_grain_driven_scene) {
  const Scene s = load_scene(scene_path("single_grain_driven.toml"));
  BOOST_REQUIRE(s.grains.inline_grains.size() == 1u);
  BOOST_TEST((s.tangential == TangentialLawKind::stick_slip));
  BOOST_TEST(s.groups[0].lock_rotation);
  BOOST_TEST(s.groups[0].lock_x);
  BOOST_TEST(!s.groups[0].lock_y);
  check_no_initial_overlap(s);
  const std::size_t floor = wall_index(s, "floor");
  // Rests on the floor at the static overlap m g / kn (written to 10 digits: 1e-6 relative).
  const ContactParams& c = s.walls[floor].contact;
  const double fn = mass(s, 0) * 9.81;
  BOOST_TEST(wall_overlap(s, 0, floor) == fn / c.normal.kn, boost::test_tools::tolerance(1e-6));
  // Table 3.2 on the grain-floor contact.
  BOOST_TEST(c.normal.kn == 1.2e7);
  BOOST_TEST(c.tangential.ks == 9.6e6);
  BOOST_TEST(c.tangential.mu_s == 0.5);
  BOOST_TEST(c.tangential.mu_k == 0.45);
  // The floor is still while the grain settles, then moves at -1e-5 m/s.
  BOOST_REQUIRE(s.stages.size() == 2u);
  const WallSpec& w = s.walls[floor];
  BOOST_REQUIRE(w.velocity.size() == 2u);
  BOOST_TEST(w.velocity[0].velocity.norm() == 0.0);
  BOOST_TEST(w.velocity[1].t_start == s.stages[0].end.duration);
  BOOST_TEST(w.velocity[1].velocity.x() == -1e-5);
  // The drive holds the first rise plus at least 3 teeth (thesis eqs. 3.5-3.8).
  const double v = 1e-5;
  const double rise = c.tangential.mu_s * fn / c.tangential.ks / v;
  const double tooth = 2.0 * (c.tangential.mu_s - c.tangential.mu_k) * fn / c.tangential.ks / v;
  BOOST_TEST((s.stages[1].end.duration - rise) / tooth >= 3.0);
  BOOST_TEST((s.neighbour == NeighbourKind::listed));
  BOOST_TEST(s.listed_contacts.empty());  // one grain: no grain-grain pair to search
}

BOOST_AUTO_TEST_CASE(two_grains_tray_scene) {
  const Scene s = load_scene(scene_path("two_grains_tray.toml"));
  BOOST_REQUIRE(s.grains.inline_grains.size() == 2u);
  check_no_initial_overlap(s);
  const std::size_t floor = wall_index(s, "floor"), left = wall_index(s, "left"),
                    right = wall_index(s, "right");
  const double r = s.grains.inline_grains[0].r;
  const double L = s.walls[right].a.x() - s.walls[left].a.x();
  BOOST_TEST(L < 4 * r);
  // Normal forces alone cannot hold grain 1: 4r - L is below eps_min = 3W/(kn th) + r th^2 at
  // its minimum th = (3W / (2 r kn))^(1/3) (small-angle balance, see the scene's comment).
  const double W = mass(s, 0) * 9.81, kn = s.materials[0].contact.normal.kn;
  const double th = std::cbrt(3 * W / (2 * r * kn));
  BOOST_TEST(4 * r - L < 3 * W / (kn * th) + r * th * th);
  // Positions touch to 1e-12 m (the file's decimals); the grains are 0 < gap < 1e-5 m apart.
  BOOST_TEST(std::abs(wall_overlap(s, 0, right)) < 1e-12);
  BOOST_TEST(std::abs(wall_overlap(s, 1, floor)) < 1e-12);
  BOOST_TEST(std::abs(wall_overlap(s, 1, left)) < 1e-12);
  BOOST_TEST(-pair_overlap(s, 0, 1) > 0.0);
  BOOST_TEST(-pair_overlap(s, 0, 1) < 1e-5);
  BOOST_TEST(s.grains.inline_grains[0].y > s.grains.inline_grains[1].y);  // index 0 is grain 1
  BOOST_TEST(s.stages.size() == 1u);
  BOOST_TEST(s.stages[0].end.duration == 3.0);
  BOOST_TEST(s.gravity.y() == -9.81);
}

BOOST_AUTO_TEST_CASE(grain_tilting_plate_scene) {
  const Scene s = load_scene(scene_path("grain_tilting_plate.toml"));
  check_no_initial_overlap(s);
  const std::size_t plate = wall_index(s, "plate");
  const WallSpec& w = s.walls[plate];
  BOOST_TEST((w.motion == WallMotionKind::rotate));
  BOOST_TEST(w.pivot.x() == s.grains.inline_grains[0].x);  // pivot under the grain
  BOOST_TEST(s.groups[0].lock_rotation);
  BOOST_REQUIRE(s.stages.size() == 3u);
  const double mu_s = w.contact.tangential.mu_s, mu_k = w.contact.tangential.mu_k;
  BOOST_TEST(s.stages[1].end.quantity == "walls.plate.angle");
  BOOST_TEST((s.stages[1].end.compare == Compare::above));
  BOOST_TEST(s.stages[1].end.value == std::atan(mu_s), boost::test_tools::tolerance(1e-14));
  BOOST_REQUIRE(s.stages[1].changes.size() == 1u);
  BOOST_TEST(s.stages[1].changes[0].values[0] > 0.0);
  BOOST_TEST(s.stages[2].changes[0].key() == "walls.plate.omega");
  BOOST_TEST(s.stages[2].changes[0].values[0] == 0.0);
  // The plate is long enough for the steady sliding of the hold stage:
  // a = g (sin b - (2 mu_k - mu_s) cos b) from the grain's start at the pivot.
  const double b = std::atan(mu_s);
  const double a = 9.81 * (std::sin(b) - (2 * mu_k - mu_s) * std::cos(b));
  const double t = s.stages[2].end.duration;
  BOOST_TEST(0.5 * (w.b - w.a).norm() > 0.5 * a * t * t);
}

BOOST_AUTO_TEST_CASE(three_grains_plate_scene) {
  const Scene s = load_scene(scene_path("three_grains_plate.toml"));
  BOOST_REQUIRE(s.grains.inline_grains.size() == 3u);
  check_no_initial_overlap(s);
  const auto& g = s.grains.inline_grains;
  // Symmetric, contact angle 45 deg above horizontal (K0 = F = cot^2 = 1 at the start).
  BOOST_TEST(g[0].x == -g[1].x);
  BOOST_TEST(g[2].x == 0.0);
  BOOST_TEST(std::atan2(g[2].y - g[0].y, g[2].x - g[0].x) == pi / 4, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(std::abs(pair_overlap(s, 0, 2)) < 1e-12);
  BOOST_TEST(std::abs(pair_overlap(s, 1, 2)) < 1e-12);
  BOOST_TEST(pair_overlap(s, 0, 1) < 0.0);  // only two grain-grain contacts
  const std::size_t left = wall_index(s, "left"), right = wall_index(s, "right"),
                    floor = wall_index(s, "floor"), top = wall_index(s, "top");
  BOOST_TEST(std::abs(wall_overlap(s, 0, left)) < 1e-12);
  BOOST_TEST(std::abs(wall_overlap(s, 1, right)) < 1e-12);
  BOOST_TEST(std::abs(wall_overlap(s, 0, floor)) < 1e-12);
  BOOST_TEST(std::abs(wall_overlap(s, 2, top)) < 1e-12);
  BOOST_TEST(s.materials[0].contact.tangential.mu_s == 0.0);
  for (const auto& w : s.walls) BOOST_TEST(w.contact.tangential.mu_s == 0.0);
  BOOST_TEST((s.walls[left].motion == WallMotionKind::fixed));
  BOOST_TEST((s.walls[top].motion == WallMotionKind::servo));
  BOOST_TEST(s.walls[top].servo.direction.y() == -1.0);
  // 10 kPa, up to 100 kPa, back to 10 kPa.
  BOOST_TEST(s.walls[top].servo.target_stress == 1e4);
  double peak = 0;
  for (const auto& st : s.stages)
    for (const auto& ch : st.changes) peak = std::max(peak, ch.values[0]);
  BOOST_TEST(peak == 1e5);
  BOOST_TEST(s.stages.back().changes[0].values[0] == 1e4);
  // The rough case is one override away.
  const Scene rough = load_scene(scene_path("three_grains_plate.toml"),
                                 {"materials.grain.mu_s=0.02", "materials.grain.mu_k=0.02"});
  BOOST_TEST(rough.materials[0].contact.tangential.mu_s == 0.02);
  BOOST_TEST(rough.walls[left].contact.tangential.mu_s == 0.0);
}

BOOST_AUTO_TEST_CASE(unknown_key_names_the_closest_key) {
  const std::string msg = error_of([] {
    parse_scene("duration = 1\n[[materials]]\nname = \"sand\"\nkn = 1e7\nmu_kk = 0.2\n"
                "[grains]\nlist = [[0, 0, 0.001]]\n",
                "scene.toml");
  });
  BOOST_TEST(contains(msg, "scene.toml: unknown key 'materials.sand.mu_kk' (did you mean 'mu_k'?)"), msg);
  BOOST_TEST(contains(msg, "line 5"), msg);
  // Unknown top-level table, and a misspelt enumeration word.
  BOOST_TEST(contains(error_of([] { parse_scene(std::string(minimal) + "[outptu]\nfile = \"a.h5\"\n", "s.toml"); }),
                      "unknown key 'outptu' (did you mean 'output'?)"));
  const std::string law = error_of([] {
    parse_scene(std::string(minimal) + "[model]\ntangential = \"stik_slip\"\n", "s.toml");
  });
  BOOST_TEST(contains(law, "key 'model.tangential' = \"stik_slip\": expected one of"), law);
  BOOST_TEST(contains(law, "(did you mean 'stick_slip'?)"), law);
}

BOOST_AUTO_TEST_CASE(negative_radius_names_key_and_value) {
  const std::string msg = error_of([] {
    parse_scene("duration = 1\n[[materials]]\nname = \"sand\"\nkn = 1e7\n[grains]\nlist = [\n"
                "{x = 0, y = 0, r = 0.001}, {x = 1, y = 0, r = 0.001}, {x = 2, y = 0, r = 0.001},\n"
                "{x = 3, y = 0, r = -0.001}]\n",
                "scene.toml");
  });
  BOOST_TEST(contains(msg, "scene.toml: key 'grains.list[3].r' = -0.001: expected a positive radius in metres"), msg);
}

BOOST_AUTO_TEST_CASE(mu_k_above_mu_s_names_both) {
  const std::string msg = error_of([] {
    parse_scene("duration = 1\n[[materials]]\nname = \"sand\"\nkn = 1e7\nmu_s = 0.5\nmu_k = 0.6\n"
                "[grains]\nlist = [[0, 0, 0.001]]\n",
                "scene.toml");
  });
  BOOST_TEST(contains(msg, "scene.toml: materials.sand: mu_k = 0.6 > mu_s = 0.5: the kinetic friction "
                           "coefficient must not exceed the static one"),
             msg);
}

BOOST_AUTO_TEST_CASE(wrong_types_and_ranges_say_what_was_expected) {
  const std::string t = error_of([] {
    parse_scene(std::string(minimal) + "[time_step]\ndt = \"small\"\n", "s.toml");
  });
  BOOST_TEST(contains(t, "key 'time_step.dt' = \"small\": expected a number, not a string"), t);
  const std::string g = error_of([] { parse_scene("gravity = [0, -9.81, 0]\n" + std::string(minimal), "s.toml"); });
  BOOST_TEST(contains(g, "key 'gravity' = [0, -9.81, 0]: expected an array of two numbers"), g);
  const std::string kn = error_of([] {
    parse_scene("duration = 1\n[[materials]]\nname = \"s\"\nkn = 0\n[grains]\nlist = [[0, 0, 0.001]]\n", "s.toml");
  });
  BOOST_TEST(contains(kn, "key 'materials.s.kn' = 0: expected a positive normal stiffness"), kn);
  const std::string wall = error_of([] {
    parse_scene(std::string(minimal) + "[[walls]]\nname = \"w\"\na = [0, 0]\nb = [0, 0]\nmaterial = \"sand\"\n", "s.toml");
  });
  BOOST_TEST(contains(wall, "walls.w.b"), wall);
  BOOST_TEST(contains(wall, "non-zero length"), wall);
  const std::string probe = error_of([] {
    parse_scene(std::string(minimal) + "[[probes]]\nkind = \"grain\"\ngrain = 1\n", "s.toml");
  });
  BOOST_TEST(contains(probe, "key 'probes[0].grain' = 1: expected a grain index from 0 to 0"), probe);
  const std::string pair = error_of([] {
    parse_scene(std::string(minimal) + "[neighbour]\nmethod = \"listed\"\ncontacts = [[0, \"floor\"]]\n", "s.toml");
  });
  BOOST_TEST(contains(pair, "grain-wall contacts are always tested"), pair);
  const std::string group = error_of([] {
    parse_scene(std::string(minimal) + "[[groups]]\nname = \"g\"\nmaterial = \"snad\"\n", "s.toml");
  });
  BOOST_TEST(contains(group, "(did you mean 'sand'?)"), group);
  const std::string dup = error_of([] {
    parse_scene(std::string(minimal) + "[[walls]]\nname = \"w\"\na = [0, 0]\nb = [1, 0]\nkn = 1\n"
                                       "[[walls]]\nname = \"w\"\na = [0, 0]\nb = [1, 0]\nkn = 1\n",
                "s.toml");
  });
  BOOST_TEST(contains(dup, "key 'walls.w.name' = \"w\": expected a name not used by another wall"), dup);
}

BOOST_AUTO_TEST_CASE(no_stage_is_an_error) {
  const std::string msg = error_of([] {
    parse_scene("[[materials]]\nname = \"s\"\nkn = 1e7\n[grains]\nlist = [[0, 0, 0.001]]\n", "s.toml");
  });
  BOOST_TEST(contains(msg, "no stage"), msg);
}

BOOST_AUTO_TEST_CASE(overrides_change_values_and_reject_unknown_keys) {
  const Scene s = parse_scene(minimal, "min.toml",
                              {"materials.sand.mu_s=0.45", "gravity=[0, -9.81]", "output.file=run.h5",
                               "model.tangential=coulomb", "grains.list[0].r=0.002"});
  BOOST_TEST(s.materials[0].contact.tangential.mu_s == 0.45);
  BOOST_TEST(s.gravity.y() == -9.81);
  BOOST_TEST(s.output.file == "run.h5");  // a bare word is taken as a string
  BOOST_TEST((s.tangential == TangentialLawKind::coulomb));
  BOOST_TEST(s.grains.inline_grains[0].r == 0.002);
  BOOST_TEST(s.flat_parameters.at("materials.sand.mu_s") == "0.45");
  BOOST_TEST(s.flat_parameters.at("gravity") == "[0, -9.81]");
  // dt and eps exclude each other in a file; on the command line the one given wins.
  const Scene dt = parse_scene(std::string(minimal) + "[time_step]\neps = 0.01\n", "min.toml", {"time_step.dt=1e-7"});
  BOOST_TEST(dt.time_step.dt == 1e-7);
  BOOST_TEST(dt.flat_parameters.count("time_step.eps") == 0u);
  const std::string msg = error_of([] { parse_scene(minimal, "min.toml", {"materials.sand.mu_kk=0.2"}); });
  BOOST_TEST(contains(msg, "unknown key 'materials.sand.mu_kk' (did you mean 'mu_k'?)"), msg);
  BOOST_TEST(contains(msg, "--set 'materials.sand.mu_kk=0.2'"), msg);
  const std::string name = error_of([] { parse_scene(minimal, "min.toml", {"materials.snad.kn=1"}); });
  BOOST_TEST(contains(name, "no materials entry named 'snad'"), name);
  BOOST_TEST(contains(name, "(did you mean 'sand'?)"), name);
  // An override is validated like the file: mu_k may not pass mu_s.
  const std::string mu = error_of([] { parse_scene(minimal, "min.toml", {"materials.sand.mu_k=0.4"}); });
  BOOST_TEST(contains(mu, "mu_k = 0.4 > mu_s = 0.3"), mu);
}

BOOST_AUTO_TEST_CASE(stage_set_key_typo_is_caught) {
  const std::string base = std::string(R"(
[[materials]]
name = "sand"
kn = 1e7
mu_s = 0.5
[grains]
list = [[0, 0, 0.001]]
[[walls]]
name = "plate"
a = [-1, 0]
b = [1, 0]
material = "sand"
motion = "rotate"
[[stages]]
name = "tilt"
duration = 1
)");
  const std::string typo = error_of([&] { parse_scene(base + "set = { \"materials.sand.mu_ss\" = 0.4 }\n", "s.toml"); });
  BOOST_TEST(contains(typo, "stage set key 'materials.sand.mu_ss'"), typo);
  BOOST_TEST(contains(typo, "(did you mean 'materials.sand.mu_s'?)"), typo);
  BOOST_TEST(contains(typo, "line 17"), typo);
  const std::string wall = error_of([&] { parse_scene(base + "set = { \"walls.plat.omega\" = 0.1 }\n", "s.toml"); });
  BOOST_TEST(contains(wall, "(did you mean 'walls.plate.omega'?)"), wall);
  // A stage may switch a wall's motion; the word is stored as the WallMotionKind code.
  const Scene fixed = parse_scene(base + "set = { \"walls.plate.motion\" = \"fixed\" }\n", "s.toml");
  BOOST_TEST(fixed.stages[0].changes[0].values[0] == static_cast<double>(WallMotionKind::fixed));
  const std::string word = error_of([&] { parse_scene(base + "set = { \"walls.plate.motion\" = \"fixd\" }\n", "s.toml"); });
  BOOST_TEST(contains(word, "(did you mean 'fixed'?)"), word);
  // ... but servo control needs a direction, which this wall does not have.
  const std::string servo = error_of([&] { parse_scene(base + "set = { \"walls.plate.motion\" = \"servo\" }\n", "s.toml"); });
  BOOST_TEST(contains(servo, "walls.plate: motion = \"servo\" needs a servo direction"), servo);
  const std::string density = error_of([&] { parse_scene(base + "set = { \"materials.sand.density\" = 2000 }\n", "s.toml"); });
  BOOST_TEST(contains(density, "the density cannot change during a run"), density);
  // Lowering mu_s below mu_k in a stage is caught after the stage's changes.
  const std::string mu = error_of([&] { parse_scene(base + "set = { \"materials.sand.mu_s\" = 0.3 }\n", "s.toml"); });
  BOOST_TEST(contains(mu, "mu_k = 0.5 > mu_s = 0.3"), mu);
  // The stage's end quantity is checked for its form.
  const std::string q = error_of([&] {
    std::string text = base;
    text.replace(text.find("duration = 1"), 12, "until = { quantity = \"walls.plate.angel\", above = 0.4 }");
    parse_scene(text, "s.toml");
  });
  BOOST_TEST(contains(q, "(did you mean 'angle'?)"), q);
}

BOOST_AUTO_TEST_CASE(toml_syntax_error_names_the_line) {
  const std::string msg = error_of([] { parse_scene("title = \"x\"\n\n[model\nrolling = \"none\"\n", "bad.toml"); });
  BOOST_TEST(contains(msg, "bad.toml: TOML syntax error at line 3"), msg);
}

// docs/scenes.md must not drift from the reader: its three ```toml examples parse.
BOOST_AUTO_TEST_CASE(documented_examples_parse) {
  std::ifstream in(std::string(DEM2D_SOURCE_DIR) + "/docs/scenes.md");
  BOOST_REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  std::vector<std::string> blocks;
  for (std::size_t at = doc.find("```toml\n"); at != std::string::npos; at = doc.find("```toml\n", at)) {
    const std::size_t begin = at + 8, end = doc.find("```", begin);
    blocks.push_back(doc.substr(begin, end - begin));
    at = end + 3;
  }
  BOOST_REQUIRE(blocks.size() == 3u);
  const Scene chain = parse_scene(blocks[0], "scenes.md bonds example");
  BOOST_REQUIRE(chain.bonds.chains.size() == 1u);
  BOOST_TEST(chain.bonds.chains[0].n == 120);
  BOOST_TEST(chain.stages[0].changes[0].ramp);
  const Scene full = parse_scene(blocks[1], "scenes.md example");
  BOOST_TEST(full.walls.size() == 4u);
  BOOST_TEST(full.stages.size() == 2u);
  BOOST_TEST(full.grains.snapshot_group == "sand");
  BOOST_TEST(full.interactions[0].contact.normal.kn == 1.8e7);  // mean of 1.2e7 and 2.4e7
  const Scene minimal_doc = parse_scene(blocks[2], "scenes.md minimal");
  BOOST_TEST(minimal_doc.stages[0].end.duration == 1.0);
}

BOOST_AUTO_TEST_CASE(missing_file_is_reported) {
  const std::string msg = error_of([] { load_scene("/nonexistent/x.toml"); });
  BOOST_TEST(msg == "cannot open scene file '/nonexistent/x.toml': no such file");
}

BOOST_AUTO_TEST_SUITE_END()
