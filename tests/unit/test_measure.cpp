// Micromechanical measurements (src/measure/) on hand-built contact sets whose stress,
// fabric, coordination and wall loads are known in closed form.
#include <boost/test/unit_test.hpp>

#include "measure/contact_orientation.hpp"
#include "measure/fabric_tensor.hpp"
#include "measure/packing.hpp"
#include "measure/stress_tensor.hpp"
#include "measure/wall_pressure.hpp"

#include <cmath>
#include <vector>

using namespace dem2d;
using namespace dem2d::measure;

namespace {

constexpr double deg = pi / 180.0;

Vec2 unit(double angle_deg) { return Vec2(std::cos(angle_deg * deg), std::sin(angle_deg * deg)); }

// Grain-grain contact i -> j with centres xi and xi + branch; point midway (equal radii).
ContactRecord grain_contact(index_t i, index_t j, const Vec2& xi, const Vec2& branch, double fn,
                            double ft = 0.0) {
  ContactRecord c;
  c.i = i;
  c.j = j;
  c.branch = branch;
  c.normal = branch.normalized();
  c.point = xi + 0.5 * branch;
  c.fn = fn;
  c.ft = ft;
  return c;
}

ContactRecord wall_contact(index_t i, index_t wall, const Vec2& xi, const Vec2& point,
                           double fn, double ft = 0.0) {
  ContactRecord c;
  c.i = i;
  c.j = -wall - 1;
  c.point = point;
  c.branch = point - xi;
  c.normal = c.branch.normalized();
  c.fn = fn;
  c.ft = ft;
  return c;
}

// Sets fn, ft so that the force on grain i is F (fn = -F.n, ft = F.s, s = (-n_y, n_x)).
void set_force_on_i(ContactRecord& c, const Vec2& f) {
  const Vec2 s(-c.normal.y(), c.normal.x());
  c.fn = -f.dot(c.normal);
  c.ft = f.dot(s);
}

// Periodic square lattice of N x N grains, spacing d: each grain has a contact to its right
// and upper neighbour (with wrap), so every grain has 4 contacts.
std::vector<ContactRecord> square_lattice(int n, double d, double f) {
  std::vector<ContactRecord> cs;
  for (int jy = 0; jy < n; ++jy)
    for (int ix = 0; ix < n; ++ix) {
      const index_t k = jy * n + ix;
      const Vec2 x(ix * d, jy * d);
      cs.push_back(grain_contact(k, jy * n + (ix + 1) % n, x, Vec2(d, 0), f));
      cs.push_back(grain_contact(k, ((jy + 1) % n) * n + ix, x, Vec2(0, d), f));
    }
  return cs;
}

// Periodic hexagonal lattice, nx columns, ny rows (ny even), spacing d: contacts at 0, 60 and
// 120 degrees from every grain, so every grain has 6 contacts.
std::vector<ContactRecord> hex_lattice(int nx, int ny, double d, double f) {
  std::vector<ContactRecord> cs;
  auto id = [&](int ix, int jy) { return ((jy + ny) % ny) * nx + (ix + nx) % nx; };
  for (int jy = 0; jy < ny; ++jy)
    for (int ix = 0; ix < nx; ++ix) {
      const Vec2 x((ix + 0.5 * (jy % 2)) * d, jy * std::sqrt(3.0) / 2 * d);
      const int odd = jy % 2;
      cs.push_back(grain_contact(id(ix, jy), id(ix + 1, jy), x, d * unit(0), f));
      cs.push_back(grain_contact(id(ix, jy), id(ix + odd, jy + 1), x, d * unit(60), f));
      cs.push_back(grain_contact(id(ix, jy), id(ix - 1 + odd, jy + 1), x, d * unit(120), f));
    }
  return cs;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(measure)

// Sums of a few dozen terms of order 1: 1e-12 relative leaves ~1e4 ulp of rounding room.
constexpr double tol = 1e-12;

BOOST_AUTO_TEST_CASE(single_contact_at_30_degrees) {
  // i at the origin, j at l n with n at 30 deg. The force by i on j is fn n - ft s, so by
  // eq. 4.7 sigma_ab = (fn n_a - ft s_a) l n_b / A.
  const double l = 0.8, fn = 10.0, ft = 3.0, area = 2.0;
  const double c = std::cos(30 * deg), s = std::sin(30 * deg);
  const ContactRecord rec = grain_contact(0, 1, Vec2::Zero(), l * Vec2(c, s), fn, ft);
  const std::vector<ContactRecord> cs{rec};

  const Mat2 sig = average_stress(cs, area);
  const double fx = fn * c + ft * s, fy = fn * s - ft * c;  // s = (-sin, cos)
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 0), fx * l * c / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 1), fx * l * s / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 0), fy * l * c / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 1), fy * l * s / area, tol);
  const Mat2 sym = average_stress(cs, area, true, true);
  BOOST_CHECK_CLOSE_FRACTION(sym(0, 1), 0.5 * (fx * s + fy * c) * l / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(sym(1, 0), sym(0, 1), tol);

  // Without friction: sigma = fn l n n^T / A, uniaxial, s1 = fn l / A along 30 deg, s2 = 0,
  // and a uniaxial state mobilises 90 degrees.
  std::vector<ContactRecord> cs0{rec};
  cs0[0].ft = 0.0;
  const StressInvariants inv = invariants(average_stress(cs0, area));
  BOOST_CHECK_CLOSE_FRACTION(inv.s1, fn * l / area, tol);
  BOOST_CHECK_SMALL(inv.s2, tol * fn * l / area);
  BOOST_CHECK_CLOSE_FRACTION(inv.p, 0.5 * fn * l / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(inv.q, fn * l / area, tol);
  BOOST_CHECK_CLOSE_FRACTION(inv.angle_deg, 30.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(mobilised_friction_deg(inv.s1, 0.0), 90.0, tol);

  // Fabric of one contact is n n^T.
  const Mat2 phi = fabric_tensor(cs);
  BOOST_CHECK_CLOSE_FRACTION(phi(0, 0), c * c, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(1, 1), s * s, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(0, 1), c * s, tol);
  BOOST_CHECK_CLOSE_FRACTION(anisotropy_ratio(phi), 3.0, tol);  // cot^2 30 = 3
  BOOST_CHECK_CLOSE_FRACTION(fabric_anisotropy(phi), 2.0, tol);  // Phi_1 = 1, Phi_2 = 0

  // 30 deg sits on a bin edge of the 10-deg rose; 35 deg and its opposite 215 deg do not.
  std::vector<ContactRecord> cr{grain_contact(0, 1, Vec2::Zero(), unit(35), 4.0),
                                grain_contact(2, 3, Vec2::Zero(), unit(215), 2.0)};
  const Rose r = rose(cr);
  BOOST_REQUIRE_EQUAL(r.count.size(), 18u);
  BOOST_CHECK_EQUAL(r.count[3], 2u);
  BOOST_CHECK_CLOSE_FRACTION(r.bin_lo_deg[3], 30.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(r.mean_fn[3], 3.0, tol);
  BOOST_CHECK_EQUAL(r.mean_fn[4], 0.0);
}

BOOST_AUTO_TEST_CASE(principal_stresses_and_friction) {
  // sigma = [[3, 1], [1, 1]]: p = 2, R = sqrt(1 + 1) -> s1,2 = 2 +- sqrt 2; the s1 direction
  // is atan2(2, 2)/2 = 22.5 deg. Hand value asin((s1 - s3)/(s1 + s3)) = asin(1/2) = 30 deg.
  Mat2 sig;
  sig << 3.0, 1.0, 1.0, 1.0;
  const StressInvariants inv = invariants(sig);
  BOOST_CHECK_CLOSE_FRACTION(inv.s1, 2.0 + std::sqrt(2.0), tol);
  BOOST_CHECK_CLOSE_FRACTION(inv.s2, 2.0 - std::sqrt(2.0), tol);
  BOOST_CHECK_CLOSE_FRACTION(inv.q, 2.0 * std::sqrt(2.0), tol);
  BOOST_CHECK_CLOSE_FRACTION(inv.angle_deg, 22.5, tol);
  // Negative shear turns s1 to 180 - 22.5 (the angle stays in [0, 180)).
  sig(0, 1) = sig(1, 0) = -1.0;
  BOOST_CHECK_CLOSE_FRACTION(invariants(sig).angle_deg, 157.5, tol);
  // Vertical major stress: 90 deg.
  sig << 1.0, 0.0, 0.0, 4.0;
  BOOST_CHECK_CLOSE_FRACTION(invariants(sig).angle_deg, 90.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(mobilised_friction_deg(3.0, 1.0), 30.0, tol);
  BOOST_CHECK(std::isnan(mobilised_friction_deg(0.0, 0.0)));
}

BOOST_AUTO_TEST_CASE(square_lattice_isotropic) {
  // Per grain: 2 contacts (one horizontal, one vertical) of branch d, area d^2, so
  // sigma_xx = sigma_yy = f d / d^2 = f / d, no shear. Fabric diag(1/2, 1/2), Z = 4.
  const int n = 6;
  const double d = 0.01, f = 250.0;
  const auto cs = square_lattice(n, d, f);
  const Mat2 sig = average_stress(cs, n * n * d * d);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 0), f / d, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 1), f / d, tol);
  BOOST_CHECK_SMALL(sig(0, 1), tol * f / d);
  BOOST_CHECK_SMALL(sig(1, 0), tol * f / d);

  // The same stress from a sub-box of K x K cells: its edges at d/4 offsets avoid the contact
  // points (multiples of d/2), so it holds K^2 horizontal and K^2 vertical contacts.
  const int k = 3;
  const Box box{0.25 * d, (0.25 + k) * d, 0.25 * d, (0.25 + k) * d};
  const auto inside = contacts_in(cs, box);
  BOOST_CHECK_EQUAL(inside.size(), static_cast<std::size_t>(2 * k * k));
  const Mat2 sig_box = average_stress(inside, box.area());
  BOOST_CHECK_CLOSE_FRACTION(sig_box(0, 0), f / d, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig_box(1, 1), f / d, tol);

  const Mat2 phi = fabric_tensor(cs);
  BOOST_CHECK_CLOSE_FRACTION(phi.trace(), 1.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(0, 0), 0.5, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(1, 1), 0.5, tol);
  BOOST_CHECK_SMALL(phi(0, 1), tol);
  BOOST_CHECK_CLOSE_FRACTION(anisotropy_ratio(phi), 1.0, tol);
  BOOST_CHECK_SMALL(fabric_anisotropy(phi), tol);

  const Coordination z = coordination(cs, n * n);
  BOOST_CHECK_EQUAL(z.n_contacts, static_cast<std::size_t>(2 * n * n));
  BOOST_CHECK_CLOSE_FRACTION(z.z, 4.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(z.z_mechanical, 4.0, tol);
  BOOST_CHECK_EQUAL(z.n_rattlers, 0u);

  // Rose: half the normals at 0 deg (bin 0), half at 90 deg (bin 9); bins sum to Nc.
  const Rose r = rose(cs);
  std::size_t total = 0;
  for (auto v : r.count) total += v;
  BOOST_CHECK_EQUAL(total, cs.size());
  BOOST_CHECK_EQUAL(r.count[0], static_cast<std::size_t>(n * n));
  BOOST_CHECK_EQUAL(r.count[9], static_cast<std::size_t>(n * n));
}

BOOST_AUTO_TEST_CASE(hexagonal_lattice_isotropic) {
  // Per grain: 3 contacts at 0, 60, 120 deg with sum n n^T = (3/2) I, area (sqrt3/2) d^2:
  // sigma = f d (3/2) / ((sqrt3/2) d^2) I = sqrt3 f / d I. Fabric (1/3)(3/2) I = I/2, Z = 6.
  const int nx = 6, ny = 4;
  const double d = 0.02, f = 40.0;
  const auto cs = hex_lattice(nx, ny, d, f);
  const double area = nx * d * ny * std::sqrt(3.0) / 2 * d;
  const Mat2 sig = average_stress(cs, area);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 0), std::sqrt(3.0) * f / d, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 1), std::sqrt(3.0) * f / d, tol);
  BOOST_CHECK_SMALL(sig(0, 1), tol * f / d);
  const StressInvariants inv = invariants(sig);
  BOOST_CHECK_SMALL(inv.q, tol * f / d);
  BOOST_CHECK_SMALL(mobilised_friction_deg(inv.s1, inv.s2), 1e-9);  // asin near 0: ~q/p

  const Mat2 phi = fabric_tensor(cs);
  BOOST_CHECK_CLOSE_FRACTION(phi.trace(), 1.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(0, 0), 0.5, tol);
  BOOST_CHECK_CLOSE_FRACTION(phi(1, 1), 0.5, tol);
  BOOST_CHECK_SMALL(phi(0, 1), tol);
  BOOST_CHECK_CLOSE_FRACTION(anisotropy_ratio(phi), 1.0, tol);

  const Coordination z = coordination(cs, nx * ny);
  BOOST_CHECK_CLOSE_FRACTION(z.z, 6.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(z.z_mechanical, 6.0, tol);
  BOOST_CHECK_EQUAL(z.n_rattlers, 0u);
}

BOOST_AUTO_TEST_CASE(walled_packing_in_equilibrium) {
  // 3 x 3 grains of radius r on a square lattice of spacing 2r inside the box [0, 6r]^2 with
  // walls 0 bottom, 1 right, 2 top, 3 left. Every face of every grain carries the traction of
  // the uniform stress S = [[Px, tau], [tau, Py]] (compression +): a face of outward normal
  // m and length 2r receives the force -2r S m. That balances forces and moments on each
  // grain (checked below), and the walls then carry exactly S. Eq. 4.7 over the box must give
  // S and the wall tractions (wall force / wall length), to rounding.
  const double r = 0.005, px = 120e3, py = 200e3, tau = 30e3;
  Mat2 stress;
  stress << px, tau, tau, py;
  const double side = 6 * r;
  auto centre = [&](int ix, int jy) { return Vec2((2 * ix + 1) * r, (2 * jy + 1) * r); };
  auto id = [](int ix, int jy) { return static_cast<index_t>(jy * 3 + ix); };
  auto face_force = [&](const Vec2& m) { return Vec2(-2 * r * stress * m); };

  std::vector<ContactRecord> cs;
  for (int jy = 0; jy < 3; ++jy)
    for (int ix = 0; ix < 3; ++ix) {
      const Vec2 x = centre(ix, jy);
      if (ix < 2) {
        auto c = grain_contact(id(ix, jy), id(ix + 1, jy), x, Vec2(2 * r, 0), 0.0);
        set_force_on_i(c, face_force(c.normal));
        cs.push_back(c);
      }
      if (jy < 2) {
        auto c = grain_contact(id(ix, jy), id(ix, jy + 1), x, Vec2(0, 2 * r), 0.0);
        set_force_on_i(c, face_force(c.normal));
        cs.push_back(c);
      }
      auto add_wall = [&](index_t w, const Vec2& p) {
        auto c = wall_contact(id(ix, jy), w, x, p, 0.0);
        set_force_on_i(c, face_force(c.normal));
        cs.push_back(c);
      };
      if (jy == 0) add_wall(0, Vec2(x.x(), 0.0));
      if (ix == 2) add_wall(1, Vec2(side, x.y()));
      if (jy == 2) add_wall(2, Vec2(x.x(), side));
      if (ix == 0) add_wall(3, Vec2(0.0, x.y()));
    }
  BOOST_REQUIRE_EQUAL(cs.size(), 12u + 12u);
  for (const auto& c : cs) BOOST_REQUIRE(c.fn > 0.0);  // all contacts in compression

  // Precondition: each grain is in force and moment balance; fill Grains fx, fy with the sums.
  Grains g;
  g.resize(9);
  std::vector<double> torque(9, 0.0);
  for (const auto& c : cs) {
    const Vec2 f = c.force_on_i();
    const Vec2 arm_i = c.point - centre(c.i % 3, c.i / 3);
    g.fx[c.i] += f.x();
    g.fy[c.i] += f.y();
    torque[c.i] += arm_i.x() * f.y() - arm_i.y() * f.x();
    if (!c.is_wall()) {
      const Vec2 arm_j = c.point - centre(c.j % 3, c.j / 3);
      g.fx[c.j] -= f.x();
      g.fy[c.j] -= f.y();
      torque[c.j] -= arm_j.x() * f.y() - arm_j.y() * f.x();
    }
  }
  const double fscale = 2 * r * py;
  for (int k = 0; k < 9; ++k) {
    BOOST_REQUIRE_SMALL(g.fx[k], tol * fscale);
    BOOST_REQUIRE_SMALL(g.fy[k], tol * fscale);
    BOOST_REQUIRE_SMALL(torque[k], tol * fscale * r);
  }
  BOOST_CHECK_SMALL(unbalanced_force_ratio(g, cs), tol);

  const Box box{0.0, side, 0.0, side};
  BOOST_CHECK_EQUAL(contacts_in(cs, box).size(), cs.size());  // closed box keeps wall contacts
  const Mat2 sig = average_stress(contacts_in(cs, box), box.area());

  // Wall tractions: right wall (normal +x) gives (sigma_xx, sigma_yx), top wall (normal +y)
  // gives (sigma_xy, sigma_yy).
  const WallLoad right = wall_load(cs, 1, Vec2(side, 0), Vec2(side, side));
  const WallLoad top = wall_load(cs, 2, Vec2(0, side), Vec2(side, side));
  BOOST_CHECK_EQUAL(right.n_contacts, 3u);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 0), right.force.x() / side, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 0), right.force.y() / side, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 1), top.force.x() / side, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 1), top.force.y() / side, tol);
  BOOST_CHECK_CLOSE_FRACTION(right.normal_force / side, px, tol);
  BOOST_CHECK_CLOSE_FRACTION(top.normal_force / side, py, tol);
  // and the imposed stress itself
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 0), px, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 1), py, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(0, 1), tau, tol);
  BOOST_CHECK_CLOSE_FRACTION(sig(1, 0), tau, tol);
  // Uniform traction: the right wall's resultant acts at its middle.
  BOOST_CHECK_CLOSE_FRACTION(right.point.y(), 0.5 * side, tol);

  // Grain-grain contacts alone: per row 2 contacts of branch 2r -> 4r of the width 6r, so
  // sigma_xx = (2/3) Px; the walls carry the rest through their half-branches.
  const Mat2 bulk = average_stress(cs, box.area(), false);
  BOOST_CHECK_CLOSE_FRACTION(bulk(0, 0), px * 2.0 / 3.0, tol);

  // Coordination: 12 grain-grain contacts over 9 grains; all grains held (corner grains by
  // two grains plus two walls).
  const Coordination z = coordination(cs, 9);
  BOOST_CHECK_CLOSE_FRACTION(z.z, 24.0 / 9.0, tol);
  BOOST_CHECK_EQUAL(z.n_rattlers, 0u);
}

BOOST_AUTO_TEST_CASE(orientation_bands_and_rose_sum) {
  // Normals at 5, 85, 175 (folds to 5) and 265 (folds to 85) deg; a wall contact at 5 deg
  // must not count.
  std::vector<ContactRecord> cs;
  for (double a : {5.0, 85.0, 175.0, 265.0})
    cs.push_back(grain_contact(0, 1, Vec2::Zero(), unit(a), 1.0));
  cs.push_back(wall_contact(0, 0, Vec2::Zero(), unit(5), 1.0));
  BOOST_CHECK_EQUAL(count_in_band(cs, 0, 10), 2u);
  BOOST_CHECK_EQUAL(count_in_band(cs, 80, 90), 2u);
  BOOST_CHECK_EQUAL(count_in_band(cs, 10, 80), 0u);

  // 37 contacts at angles k * 17.3 deg (none on a 10-deg edge): every bin holds the contacts
  // whose folded angle lies in it, and the bins sum to the contact count.
  std::vector<ContactRecord> many;
  std::vector<std::size_t> expect(18, 0);
  for (int k = 0; k < 37; ++k) {
    const double a = k * 17.3;
    many.push_back(grain_contact(0, 1, Vec2::Zero(), unit(a), 1.0 + k));
    ++expect[static_cast<int>(std::fmod(a, 180.0) / 10.0)];
  }
  many.push_back(wall_contact(0, 0, Vec2::Zero(), unit(45), 1.0));  // excluded by default
  const Rose r = rose(many);
  std::size_t total = 0;
  for (int k = 0; k < 18; ++k) {
    BOOST_CHECK_EQUAL(r.count[k], expect[k]);
    total += r.count[k];
  }
  BOOST_CHECK_EQUAL(total, 37u);
  const Rose rw = rose(many, 18, true);
  BOOST_CHECK_EQUAL(rw.count[4], expect[4] + 1);
  // 6 bins of 30 deg also sum to 37.
  const Rose r6 = rose(many, 6);
  std::size_t total6 = 0;
  for (auto v : r6.count) total6 += v;
  BOOST_CHECK_EQUAL(total6, 37u);
  BOOST_CHECK_THROW(rose(many, 0), InputError);
}

BOOST_AUTO_TEST_CASE(porosity_of_lattices) {
  // Square lattice, spacing d = 2r: each d x d cell holds one disk -> n = 1 - pi/4,
  // e = n/(1 - n) = 4/pi - 1. Box edges half a spacing from the centres.
  const int n = 5;
  const double r = 0.003, d = 2 * r;
  Grains g;
  g.resize(n * n);
  for (int jy = 0; jy < n; ++jy)
    for (int ix = 0; ix < n; ++ix) {
      g.x[jy * n + ix] = ix * d;
      g.y[jy * n + ix] = jy * d;
      g.set_disk(jy * n + ix, r, 2600.0);
    }
  const Box box{-0.5 * d, (n - 0.5) * d, -0.5 * d, (n - 0.5) * d};
  const double por = porosity(g, box);
  BOOST_CHECK_CLOSE_FRACTION(por, 1.0 - pi / 4.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(void_ratio(por), 4.0 / pi - 1.0, tol);

  // Hexagonal lattice: one disk per (sqrt3/2) d^2 -> n = 1 - pi / (2 sqrt3).
  const int nx = 6, ny = 4;
  const double h = std::sqrt(3.0) / 2 * d;
  Grains gh;
  gh.resize(nx * ny);
  for (int jy = 0; jy < ny; ++jy)
    for (int ix = 0; ix < nx; ++ix) {
      gh.x[jy * nx + ix] = (ix + 0.5 * (jy % 2)) * d;
      gh.y[jy * nx + ix] = jy * h;
      gh.set_disk(jy * nx + ix, r, 2600.0);
    }
  const Box hbox{-0.25 * d, (nx - 0.25) * d, -0.5 * h, (ny - 0.5) * h};
  BOOST_CHECK_CLOSE_FRACTION(porosity(gh, hbox), 1.0 - pi / (2.0 * std::sqrt(3.0)), tol);
  BOOST_CHECK_THROW(porosity(g, Box{0, 0, 0, 1}), InputError);
}

BOOST_AUTO_TEST_CASE(coordination_with_rattlers) {
  // Grains 0-1-2 form a triangle (3 contacts); grain 3 touches only grain 0; grain 4 touches
  // nothing; grain 5 touches one grain (2) and a wall, so it is held. N = 6, Nc = 5:
  // Z = 10/6. Rattlers 3 and 4. Contact ends on held grains: 0:3, 1:2, 2:3, 5:1 -> 9 over 4.
  std::vector<ContactRecord> cs{
      grain_contact(0, 1, Vec2::Zero(), Vec2(1, 0), 1.0),
      grain_contact(1, 2, Vec2::Zero(), Vec2(0, 1), 1.0),
      grain_contact(2, 0, Vec2::Zero(), Vec2(-1, 0), 1.0),
      grain_contact(0, 3, Vec2::Zero(), Vec2(0, -1), 1.0),
      grain_contact(2, 5, Vec2::Zero(), Vec2(1, 1), 1.0),
      wall_contact(5, 0, Vec2::Zero(), Vec2(0, -1), 1.0)};
  const Coordination z = coordination(cs, 6);
  BOOST_CHECK_EQUAL(z.n_contacts, 5u);
  BOOST_CHECK_CLOSE_FRACTION(z.z, 10.0 / 6.0, tol);
  BOOST_CHECK_EQUAL(z.n_rattlers, 2u);
  BOOST_CHECK_CLOSE_FRACTION(z.z_mechanical, 9.0 / 4.0, tol);
  // Without the wall and grain 5: Thornton's (2 Nc - N1)/(N - N0 - N1) = (8 - 1)/(5 - 2).
  cs.resize(4);
  BOOST_CHECK_CLOSE_FRACTION(coordination(cs, 5).z_mechanical, 7.0 / 3.0, tol);
  BOOST_CHECK_THROW(coordination(cs, 3), InputError);  // contact names grain 3 of 3
}

BOOST_AUTO_TEST_CASE(strains_unbalance_and_energy) {
  // h0 = 2, w0 = 1 -> h = 1.8, w = 1.05: axial 0.1, lateral -0.05 (extension),
  // volumetric 1 - 1.89/2 = 0.055.
  const Strains e = strains(2.0, 1.0, 1.8, 1.05);
  BOOST_CHECK_CLOSE_FRACTION(e.axial, 0.1, tol);
  BOOST_CHECK_CLOSE_FRACTION(e.lateral, -0.05, tol);
  BOOST_CHECK_CLOSE_FRACTION(e.volumetric, 0.055, tol);
  BOOST_CHECK_THROW(strains(0.0, 1.0, 1.0, 1.0), InputError);

  // Two grains, contact forces |f| = 2 (fn) and 5 (fn 3, ft 4): mean 3.5. Grain net forces
  // |(3, 4)| = 5 and 0: mean 2.5 -> ratio 2.5/3.5.
  Grains g;
  g.resize(2);
  g.fx[0] = 3.0;
  g.fy[0] = 4.0;
  std::vector<ContactRecord> cs{grain_contact(0, 1, Vec2::Zero(), Vec2(1, 0), 2.0),
                                grain_contact(0, 1, Vec2::Zero(), Vec2(0, 1), 3.0, 4.0)};
  BOOST_CHECK_CLOSE_FRACTION(unbalanced_force_ratio(g, cs), 2.5 / 3.5, tol);
  // A third grain with no contact (and no force) lowers the plain mean to 5/3 over 3.5 but
  // not the loaded one, which counts grains 0 and 1 only.
  g.resize(3);  // (resize zeroes every field)
  g.fx[0] = 3.0;
  g.fy[0] = 4.0;
  BOOST_CHECK_CLOSE_FRACTION(unbalanced_force_ratio(g, cs), (5.0 / 3.0) / 3.5, tol);
  BOOST_CHECK_CLOSE_FRACTION(unbalanced_force_ratio_loaded(g, cs), 2.5 / 3.5, tol);
  g.resize(2);

  // Disk r = 0.01, rho = 2000: m = 0.2 pi, I = m r^2 / 2. v = (3, 4) -> 1/2 m 25;
  // omega = 10 -> 1/2 I 100.
  g.set_disk(0, 0.01, 2000.0);
  g.set_disk(1, 0.02, 2000.0);
  g.vx[0] = 3.0;
  g.vy[0] = 4.0;
  g.omega[0] = 10.0;
  const double m = 2000.0 * pi * 1e-4;
  BOOST_CHECK_CLOSE_FRACTION(kinetic_energy(g), 0.5 * m * 25.0 + 0.5 * (0.5 * m * 1e-4) * 100.0,
                             tol);
}

BOOST_AUTO_TEST_CASE(layer_pressures_on_a_wall) {
  // Right wall (index 1) between y0 = 0 and y1 = 1 in 4 layers of 0.25: contacts at y = 0.1
  // (fn 2), 0.2 (fn 3), 0.6 (fn 5), 1.0 (fn 7, top edge -> top layer); ignored: another wall,
  // a grain-grain contact, a point above y1.
  const Vec2 xg(0.9, 0.0);
  std::vector<ContactRecord> cs{
      wall_contact(0, 1, xg, Vec2(1.0, 0.1), 2.0), wall_contact(1, 1, xg, Vec2(1.0, 0.2), 3.0),
      wall_contact(2, 1, xg, Vec2(1.0, 0.6), 5.0), wall_contact(3, 1, xg, Vec2(1.0, 1.0), 7.0),
      wall_contact(4, 3, xg, Vec2(0.0, 0.6), 100.0),
      grain_contact(5, 6, Vec2(0.5, 0.5), Vec2(0.1, 0.0), 100.0),
      wall_contact(7, 1, xg, Vec2(1.0, 1.2), 100.0)};
  const auto p = layer_pressures(cs, 1, 0.0, 1.0, 4);
  BOOST_REQUIRE_EQUAL(p.size(), 4u);
  BOOST_CHECK_CLOSE_FRACTION(p[0], 5.0 / 0.25, tol);
  BOOST_CHECK_EQUAL(p[1], 0.0);
  BOOST_CHECK_CLOSE_FRACTION(p[2], 5.0 / 0.25, tol);
  BOOST_CHECK_CLOSE_FRACTION(p[3], 7.0 / 0.25, tol);
  BOOST_CHECK_THROW(layer_pressures(cs, 1, 1.0, 0.0, 4), InputError);
  BOOST_CHECK_THROW(layer_pressures(cs, 1, 0.0, 1.0, 0), InputError);
}

BOOST_AUTO_TEST_CASE(wall_load_point_of_application) {
  // Bottom wall from (0,0) to (1,0); grains above push down: fn 1 at x = 0.2, fn 3 at x = 0.6.
  // Resultant 4 down at x = (0.2 + 1.8)/4 = 0.5. Tangential forces along the wall have no arm
  // about points on it, so they shift the resultant but not its point. The force on the wall
  // is -(force on i) = (-ft, -fn) for n = (0, -1), s = (1, 0).
  auto build = [](double rot_deg) {
    const double c = std::cos(rot_deg * deg), s = std::sin(rot_deg * deg);
    Mat2 q;
    q << c, -s, s, c;
    std::vector<ContactRecord> cs;
    auto add = [&](double x, double fn, double ft) {
      ContactRecord k = wall_contact(0, 0, q * Vec2(x, 0.01), q * Vec2(x, 0.0), fn, ft);
      cs.push_back(k);
    };
    add(0.2, 1.0, 0.5);
    add(0.6, 3.0, -0.2);
    cs.push_back(grain_contact(2, 3, Vec2::Zero(), Vec2(0.0, 0.1), 50.0));  // not a wall
    return std::make_pair(cs, q);
  };
  const auto [cs, q] = build(0.0);
  const WallLoad w = wall_load(cs, 0, Vec2(0, 0), Vec2(1, 0));
  BOOST_CHECK_EQUAL(w.n_contacts, 2u);
  BOOST_CHECK_CLOSE_FRACTION(w.force.y(), -4.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(w.force.x(), -0.3, tol);
  BOOST_CHECK_CLOSE_FRACTION(w.normal_force, 4.0, tol);
  BOOST_CHECK_CLOSE_FRACTION(w.point.x(), 0.5, tol);
  BOOST_CHECK_SMALL(w.point.y(), tol);

  // The same loads on a wall turned by 35 deg: everything turns with it.
  const auto [cr, qr] = build(35.0);
  const WallLoad wr = wall_load(cr, 0, Vec2(0, 0), qr * Vec2(1, 0));
  const Vec2 pe = qr * Vec2(0.5, 0.0), fe = qr * Vec2(-0.3, -4.0);
  BOOST_CHECK_CLOSE_FRACTION(wr.point.x(), pe.x(), tol);
  BOOST_CHECK_CLOSE_FRACTION(wr.point.y(), pe.y(), tol);
  BOOST_CHECK_CLOSE_FRACTION(wr.force.x(), fe.x(), tol);
  BOOST_CHECK_CLOSE_FRACTION(wr.force.y(), fe.y(), tol);
  BOOST_CHECK_CLOSE_FRACTION(wr.normal_force, 4.0, tol);
  BOOST_CHECK_THROW(wall_load(cs, 0, Vec2(1, 1), Vec2(1, 1)), InputError);
}

BOOST_AUTO_TEST_CASE(invalid_area_is_refused) {
  const std::vector<ContactRecord> cs{grain_contact(0, 1, Vec2::Zero(), Vec2(1, 0), 1.0)};
  BOOST_CHECK_THROW(average_stress(cs, 0.0), InputError);
  BOOST_CHECK_THROW(average_stress(cs, -1.0), InputError);
}

BOOST_AUTO_TEST_SUITE_END()
