// Sample preparation by isotropic compression (thesis 3.7: 10 kPa, mu = 0, g = 0): the
// state reached is static and isotropic at the target stress, its packing is that of a
// dense frictionless disk assembly, and the file holds the sample and the recipe that
// remakes it bit for bit.
#include <boost/test/unit_test.hpp>

#include "io/h5_file.hpp"
#include "measure/packing.hpp"
#include "measure/stress_tensor.hpp"
#include "measure/wall_pressure.hpp"
#include "sample/isotropic_compression.hpp"
#include "sample/sample_file.hpp"
#include "world/build_world.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>

using namespace dem2d;
using namespace dem2d::sample;

namespace {

// A 2 x 2 cm sample of d in [1, 2] mm: about 210 grains, a few seconds.
Recipe small_recipe() {
  Recipe r;
  r.width = 0.02;
  r.height = 0.02;
  r.dmin = 1e-3;
  r.dmax = 2e-3;
  r.pressure = 10e3;
  r.seed = 7;
  return r;
}

const Prepared& small_sample() {
  static const Prepared p = compress_isotropic(small_recipe(), false);
  return p;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::string tmp_path(const char* name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "dem2d_test_prepare";
  fs::create_directories(dir);
  return (dir / name).string();
}

const Vec2 inward[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

}  // namespace

BOOST_AUTO_TEST_SUITE(prepare)

BOOST_AUTO_TEST_CASE(walls_carry_the_target_stress_in_static_equilibrium) {
  const Prepared& p = small_sample();
  const Recipe& r = p.recipe;
  BOOST_TEST(p.grains.size() > 150u);
  BOOST_TEST(p.grains.size() < 300u);
  BOOST_REQUIRE(p.walls.size() == 4u);
  // Wall stresses measured again from the contact list (the force each grain exerts on the
  // wall, over the separation of the two walls across it), not from the servo's own sum.
  const double width = p.walls[wall_right].a.x() - p.walls[wall_left].a.x();
  const double height = p.walls[wall_top].a.y() - p.walls[wall_bottom].a.y();
  for (int k = 0; k < 4; ++k) {
    const auto load = measure::wall_load(p.contacts, k, p.walls[k].a, p.walls[k].b);
    const double length = (k == wall_left || k == wall_right) ? height : width;
    const double sigma = -load.force.dot(inward[k]) / length;
    BOOST_TEST_MESSAGE("wall " << box_wall_name(k) << ": " << sigma << " Pa on " << load.n_contacts << " contacts");
    // The criterion: within stress_tolerance (1 %) of the target.
    BOOST_TEST(std::abs(sigma - r.pressure) <= r.stress_tolerance * r.pressure);
    // Same forces summed in another order: round-off only.
    BOOST_TEST(std::abs(sigma - p.wall_stress[k]) <= 1e-9 * r.pressure);
  }
  // Unbalanced force ratio over the grains that touch something (rattlers without contact
  // carry exactly no force at g = 0 and are left out, as in the criterion).
  std::vector<char> touched(p.grains.size(), 0);
  double fc = 0;
  for (const auto& c : p.contacts) {
    touched[c.i] = 1;
    if (!c.is_wall()) touched[c.j] = 1;
    fc += std::hypot(c.fn, c.ft);
  }
  double fu = 0;
  std::size_t nt = 0;
  for (std::size_t k = 0; k < p.grains.size(); ++k)
    if (touched[k]) { fu += std::hypot(p.grains.fx[k], p.grains.fy[k]); ++nt; }
  const double ratio = (fu / nt) / (fc / p.contacts.size());
  BOOST_TEST_MESSAGE("unbalanced force ratio " << ratio);
  BOOST_TEST(ratio < r.unbalanced_tolerance);
  // Frictionless contacts: no tangential force at all (mu = 0 caps it at 0).
  double ft_max = 0;
  for (const auto& c : p.contacts) ft_max = std::max(ft_max, std::abs(c.ft));
  BOOST_TEST(ft_max == 0.0);
  // The Love-Weber average stress (thesis eq. 4.7) over the box equals the boundary term
  // (1/A) sum x_c (x) f_c of the wall forces for grains in equilibrium
  // (measure/stress_tensor.hpp); with frictionless walls its xx part is the side walls' load
  // times the width over the area, i.e. their stress, and yy that of the top and bottom: the
  // target within 1 % (the walls' tolerance) plus 1 % for the residual unbalanced forces
  // (< 1e-3 of the mean contact force on each of ~ 200 grains, with lever arms up to the box
  // size). The xy part is not bounded by the walls: it is (1/A) sum y_c f_x over the side
  // walls, i.e. how far apart the two side walls' loads act, which the ~ 12 contacts per
  // wall leave to chance; it is only reported.
  const Mat2 s = measure::average_stress(p.contacts, width * height);
  BOOST_TEST_MESSAGE("average stress xx " << s(0, 0) << " yy " << s(1, 1) << " xy " << s(0, 1));
  BOOST_TEST(std::abs(s(0, 0) - r.pressure) <= 0.02 * r.pressure);
  BOOST_TEST(std::abs(s(1, 1) - r.pressure) <= 0.02 * r.pressure);
}

BOOST_AUTO_TEST_CASE(dense_frictionless_packing) {
  const Prepared& p = small_sample();
  const Grains& g = p.grains;
  const double width = p.walls[wall_right].a.x() - p.walls[wall_left].a.x();
  const double height = p.walls[wall_top].a.y() - p.walls[wall_bottom].a.y();
  double solid = 0;
  for (double r : g.r) solid += pi * r * r;
  const double n = 1 - solid / (width * height);
  BOOST_TEST_MESSAGE("porosity " << n << ", box " << width * 1e3 << " x " << height * 1e3 << " mm, "
                                 << g.size() << " grains");
  BOOST_TEST(std::abs(n - p.porosity) < 1e-12);
  BOOST_TEST(std::abs(p.void_ratio - n / (1 - n)) < 1e-12);
  // Frictionless polydisperse disks jam near solid fraction 0.84 (porosity 0.16, O'Hern et
  // al. 2003; Voivret et al. 2007 for this size span); the loose layer along the four walls
  // of a box only ~13 diameters wide adds a few hundredths. 0.14-0.22 holds a dense 2D
  // disk packing and excludes both a crystal (0.09) and a loose one (> 0.25).
  BOOST_TEST(n > 0.14);
  BOOST_TEST(n < 0.22);
  // The box ends near the size asked (the grains fill 0.84 of it): within the error of that
  // guess of the porosity, a few per cent.
  BOOST_TEST(std::abs(width / p.recipe.width - 1) < 0.05);
  BOOST_TEST(std::abs(height / p.recipe.height - 1) < 0.05);

  // Coordination. Z = 2 Nc / N as stored:
  std::size_t ngg = 0;
  for (const auto& c : p.contacts) ngg += !c.is_wall();
  BOOST_TEST(std::abs(p.coordination - 2.0 * ngg / g.size()) < 1e-12);
  // Isostaticity (Alexander 1998; O'Hern et al. 2003): a jammed frictionless packing has as
  // many contacts as degrees of freedom, Nc = 2 N' in 2D, N' the grains that are held.
  // Rattlers are removed over and over: a frictionless disk needs d + 1 = 3 contacts to be held,
  // and removing one may free a neighbour. Wall contacts are constraints like any other, so
  // z = 2 (Nc_grain-grain + Nc_wall) / N' is 4 at the jamming point; at 10 kPa the overlaps
  // (delta / d ~ 1e-3) add ~0.1 (Z - 4 ~ 3.5 (phi - phi_J)^0.5, O'Hern et al. 2003). [3.9, 4.4]
  // tells this from a frictional packing (Z near 3) and from an ordered one (Z near 6).
  std::vector<int> count(g.size(), 0);
  std::vector<char> held(g.size(), 1);
  for (const auto& c : p.contacts) {
    ++count[c.i];
    if (!c.is_wall()) ++count[c.j];
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < g.size(); ++k)
      if (held[k] && count[k] < 3) {
        held[k] = 0;
        changed = true;
        for (const auto& c : p.contacts) {
          if (c.is_wall()) continue;
          if (std::size_t(c.i) == k && held[c.j]) --count[c.j];
          if (std::size_t(c.j) == k && held[c.i]) --count[c.i];
        }
      }
  }
  std::size_t n_held = 0, constraints = 0;
  for (std::size_t k = 0; k < g.size(); ++k) n_held += held[k];
  for (const auto& c : p.contacts)
    constraints += held[c.i] && (c.is_wall() || held[c.j]);
  const double z_iso = 2.0 * double(constraints) / double(n_held);
  BOOST_TEST_MESSAGE("z (walls counted, " << g.size() - n_held << " rattlers removed) = " << z_iso
                     << "; Z = " << p.coordination << ", Z_mech (Thornton) = " << p.coordination_mech);
  BOOST_TEST(z_iso > 3.9);
  BOOST_TEST(z_iso < 4.4);
}

BOOST_AUTO_TEST_CASE(save_then_load_is_exact) {
  const Prepared& p = small_sample();
  const std::string path = tmp_path("sample.h5");
  save_sample(path, p);
  BOOST_TEST(std::filesystem::exists(tmp_path("sample.xdmf")));
  const Prepared q = load_sample(path);
  const Grains &a = p.grains, &b = q.grains;
  for (auto m : {&Grains::x, &Grains::y, &Grains::r, &Grains::vx, &Grains::vy, &Grains::omega, &Grains::theta,
                 &Grains::rot_accum, &Grains::fx, &Grains::fy, &Grains::torque, &Grains::mass, &Grains::inertia,
                 &Grains::inv_mx, &Grains::inv_my, &Grains::inv_i})
    BOOST_TEST(same_bits(a.*m, b.*m));
  BOOST_TEST(a.group == b.group);
  BOOST_TEST(same_bits(p.diameters, q.diameters));
  BOOST_REQUIRE(q.contacts.size() == p.contacts.size());
  bool contacts_same = true;
  for (std::size_t c = 0; c < p.contacts.size(); ++c) {
    const auto &x = p.contacts[c], &y = q.contacts[c];
    contacts_same = contacts_same && x.i == y.i && x.j == y.j && x.fn == y.fn && x.ft == y.ft &&
                    x.normal == y.normal && x.point == y.point && x.branch == y.branch && x.delta == y.delta &&
                    x.slipping == y.slipping;
  }
  BOOST_TEST(contacts_same);
  BOOST_REQUIRE(q.walls.size() == 4u);
  for (int k = 0; k < 4; ++k) {
    BOOST_TEST(q.walls[k].name == p.walls[k].name);
    BOOST_TEST(q.walls[k].a == p.walls[k].a);
    BOOST_TEST(q.walls[k].b == p.walls[k].b);
    BOOST_TEST(q.walls[k].force == p.walls[k].force);
    BOOST_TEST(q.walls[k].servo.max_speed == p.walls[k].servo.max_speed);
  }
  BOOST_TEST(q.porosity == p.porosity);
  BOOST_TEST(q.void_ratio == p.void_ratio);
  BOOST_TEST(q.coordination == p.coordination);
  BOOST_TEST(q.coordination_mech == p.coordination_mech);
  BOOST_TEST(q.ks_distance == p.ks_distance);
  BOOST_TEST(q.steps == p.steps);
  BOOST_TEST(q.sim_time == p.sim_time);
  BOOST_TEST(q.wall_stress == p.wall_stress);
  // every recipe field
  const Recipe &r = p.recipe, &s = q.recipe;
  BOOST_TEST(s.width == r.width); BOOST_TEST(s.height == r.height);
  BOOST_TEST(s.dmin == r.dmin); BOOST_TEST(s.dmax == r.dmax); BOOST_TEST(s.a == r.a); BOOST_TEST(s.b == r.b);
  BOOST_TEST(s.pressure == r.pressure); BOOST_TEST(s.seed == r.seed); BOOST_TEST(s.placement == r.placement);
  BOOST_TEST(s.initial_solid_fraction == r.initial_solid_fraction);
  BOOST_TEST(s.target_solid_fraction == r.target_solid_fraction);
  BOOST_TEST(s.density == r.density); BOOST_TEST(s.eps == r.eps);
  BOOST_TEST(s.unbalanced_tolerance == r.unbalanced_tolerance);
  BOOST_TEST(s.stress_tolerance == r.stress_tolerance); BOOST_TEST(s.max_time == r.max_time);
  BOOST_TEST(s.inertial_number == r.inertial_number);
  BOOST_TEST(s.contact.normal.kn == r.contact.normal.kn); BOOST_TEST(s.contact.normal.nu_n == r.contact.normal.nu_n);
  BOOST_TEST(s.contact.tangential.ks == r.contact.tangential.ks);
  BOOST_TEST(s.contact.tangential.nu_s == r.contact.tangential.nu_s);
  BOOST_TEST(s.contact.tangential.mu_s == r.contact.tangential.mu_s);
  BOOST_TEST(s.contact.tangential.mu_k == r.contact.tangential.mu_k);

  // A scene's grains.file reads the sample through build_world's reader.
  std::vector<GrainSpec> specs;
  read_grains_snapshot(path, -1, specs, "g");
  BOOST_REQUIRE(specs.size() == a.size());
  bool same = true;
  for (std::size_t k = 0; k < specs.size(); ++k)
    same = same && specs[k].x == a.x[k] && specs[k].y == a.y[k] && specs[k].r == a.r[k] && specs[k].vx == a.vx[k];
  BOOST_TEST(same);
  // git commit and kind are recorded
  auto f = h5::File::open_ro(path);
  BOOST_TEST(f.attr_string("/", "file_kind") == "sample");
  BOOST_TEST(!f.attr_string("/", "git_commit").empty());
}

BOOST_AUTO_TEST_CASE(the_recipe_in_the_file_remakes_the_sample_bit_for_bit) {
  const Prepared& p = small_sample();
  const std::string path = tmp_path("remake.h5");
  save_sample(path, p);
  const Recipe r = read_recipe_attributes(path);
  const Prepared again = compress_isotropic(r, false);
  BOOST_TEST(same_bits(again.grains.x, p.grains.x));
  BOOST_TEST(same_bits(again.grains.y, p.grains.y));
  BOOST_TEST(same_bits(again.grains.r, p.grains.r));
  BOOST_TEST(again.steps == p.steps);
  // same_recipe: the recipe read back equals the one that made the sample; any one stored
  // field changed (a number, the contact stiffness, the seed, the placement) makes it differ
  BOOST_TEST(same_recipe(r, p.recipe));
  Recipe k = r;
  k.contact.normal.kn *= 1.0 + 1e-15;
  BOOST_TEST(!same_recipe(k, p.recipe));
  Recipe t = r;
  t.target_solid_fraction = 0.83;
  BOOST_TEST(!same_recipe(t, p.recipe));
  Recipe s = r;
  s.seed += 1;
  BOOST_TEST(!same_recipe(s, p.recipe));
  Recipe q = r;
  q.placement = q.placement == "grid" ? "random" : "grid";
  BOOST_TEST(!same_recipe(q, p.recipe));
}

BOOST_AUTO_TEST_CASE(gives_up_after_max_time_and_says_so) {
  Recipe r = small_recipe();
  r.max_time = 1e-3;  // far too short for the walls to close the initial gap
  std::string msg;
  try {
    compress_isotropic(r, false);
  } catch (const InputError& e) {
    msg = e.what();
  }
  BOOST_TEST(msg.find("no static equilibrium after max_time") != std::string::npos);
  BOOST_TEST(msg.find("unbalanced") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(recipe_files_name_bad_keys_and_values) {
  const Recipe r = parse_recipe_toml("width = 0.03\nseed = 4\nplacement = \"random\"\nmu_s = 0.0\n", "t.toml");
  BOOST_TEST(r.width == 0.03);
  BOOST_TEST(r.seed == 4u);
  BOOST_TEST(r.placement == "random");
  BOOST_TEST(r.height == Recipe{}.height);  // untouched keys keep the defaults
  auto message = [](const std::string& text) {
    try {
      parse_recipe_toml(text, "t.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  BOOST_TEST(message("presure = 1e4\n").find("did you mean 'pressure'") != std::string::npos);
  BOOST_TEST(message("placement = \"hexagonal\"\n").find("'grid' or 'random'") != std::string::npos);
  BOOST_TEST(message("dmin = 3e-3\n").find("dmin") != std::string::npos);
  BOOST_TEST(message("seed = 1.5\n").find("seed") != std::string::npos);
  BOOST_TEST(message("mu_k = 0.3\n").find("mu_k") != std::string::npos);  // mu_k above mu_s = 0
}

BOOST_AUTO_TEST_SUITE_END()
