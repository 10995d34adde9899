// The cell grid finds exactly the pairs of the direct method (neighbour/all_pairs.hpp), also
// when a few grains lie far outside a pile (the grid then spans the pile and clamps them into
// its edge cells instead of growing its cells until the search is quadratic).
#include "neighbour/all_pairs.hpp"
#include "neighbour/cell_grid.hpp"
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>

using namespace dem2d;

namespace {
Grains pile(std::size_t n, unsigned seed) {
  Grains g;
  g.resize(n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t side = std::size_t(std::ceil(std::sqrt(double(n))));
  for (std::size_t k = 0; k < n; ++k) {
    g.r[k] = 0.5e-3 + 0.5e-3 * u(rng);
    g.x[k] = 1.5e-3 * double(k % side) + 0.3e-3 * u(rng);
    g.y[k] = 1.5e-3 * double(k / side) + 0.3e-3 * u(rng);
  }
  return g;
}
bool same_pairs(const PairList& a, const PairList& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.i[k] != b.i[k] || a.j[k] != b.j[k]) return false;
  return true;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(cell_grid)

BOOST_AUTO_TEST_CASE(cell_grid_finds_the_direct_methods_pairs_with_grains_thrown_far_away) {
  for (unsigned seed : {1u, 2u}) {
    Grains g = pile(2500, seed);
    const double skin = 0.1e-3;
    PairList ref, got;
    CellGrid grid;
    find_pairs_all(g, skin, ref);
    grid.find_pairs(g, skin, got);
    BOOST_TEST(ref.size() > 2500u);
    BOOST_TEST(same_pairs(ref, got));
    // three grains far out (100 m, -50 m, and two touching each other 20 m above): the pairs are
    // still the direct method's, and the grid stays at a few cells a grain
    g.x[10] = 100.0; g.y[10] = 0.0;
    g.x[20] = -50.0; g.y[20] = -50.0;
    g.x[30] = 3.0; g.y[30] = 20.0;
    g.x[31] = 3.0 + g.r[30] + g.r[31] - 1e-6; g.y[31] = 20.0;
    find_pairs_all(g, skin, ref);
    grid.find_pairs(g, skin, got);
    BOOST_TEST(same_pairs(ref, got));
    BOOST_TEST(grid.cells() <= 4u * 2500u + 16u);
    // the cells keep their size (2 r_max + skin) instead of growing over the empty space: about
    // one cell per grain of the pile, not a handful of cells in all
    BOOST_TEST(grid.cells() > 1000u);
  }
}

// Grains falling out of a retaining-wall box under gravity spread without bound: here 2 % of
// the pile (more than the 0.1 % the quantile trim leaves out) strung out over kilometres, two
// of them touching. The dense grid would have to grow its cells over the empty space; the
// search switches to the sparse grid and still finds exactly the direct method's pairs.
BOOST_AUTO_TEST_CASE(cell_grid_finds_the_direct_methods_pairs_when_many_grains_have_fallen_far) {
  Grains g = pile(2500, 3);
  const double skin = 0.1e-3;
  for (std::size_t k = 0; k < 50; ++k) {
    g.x[40 * k] = 0.01 * double(k);
    g.y[40 * k] = -20.0 * double(k + 1) * double(k + 1);  // up to 52 km below
  }
  g.x[41] = g.x[40] + g.r[40] + g.r[41] - 1e-6;  // a pair among the fallen grains
  g.y[41] = g.y[40];
  PairList ref, got;
  CellGrid grid;
  find_pairs_all(g, skin, ref);
  grid.find_pairs(g, skin, got);
  BOOST_TEST(grid.sparse());
  BOOST_TEST(ref.size() > 2500u);
  BOOST_TEST(same_pairs(ref, got));
  // the pile alone keeps the dense grid
  Grains p = pile(2500, 3);
  grid.find_pairs(p, skin, got);
  BOOST_TEST(!grid.sparse());
}

BOOST_AUTO_TEST_SUITE_END()
