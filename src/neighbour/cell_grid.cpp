#include "neighbour/cell_grid.hpp"
#include <algorithm>
#include <cmath>
#include <vector>

namespace dem2d {

void CellGrid::bin(const Grains& g, double skin) {
  const std::size_t n = g.size();
  double xmin = g.x[0], xmax = g.x[0], ymin = g.y[0], ymax = g.y[0], rmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, g.x[k]); xmax = std::max(xmax, g.x[k]);
    ymin = std::min(ymin, g.y[k]); ymax = std::max(ymax, g.y[k]);
    rmax = std::max(rmax, g.r[k]);
  }
  h_ = 2.0 * rmax + skin;
  h_min_ = h_;
  auto too_many = [&](double x0, double x1, double y0, double y1) {
    return ((x1 - x0) / h_ + 1) * ((y1 - y0) / h_ + 1) > 4.0 * double(n) + 16.0;
  };
  // A few grains thrown far from a pile (one squeezed out of a backfill, say) would stretch
  // the grid over empty space, and the cap below would then make every cell hold thousands of
  // grains: the search turns quadratic. So when the full extent asks for too many cells, the
  // grid spans the grains between the 0.1 % and 99.9 % quantiles of x and y (plus a cell),
  // and the grains outside are clamped into the edge cells. Clamping never moves two grains
  // more than one cell apart along an axis if they were at most one apart, so the stencil
  // still finds every pair (tests/unit/test_cell_grid.cpp). With fewer than 1000 grains no
  // grain is trimmed, and a scene whose full extent fits keeps its grid unchanged.
  if (too_many(xmin, xmax, ymin, ymax) && n >= 1000) {
    const std::size_t k = n / 1000;
    std::vector<double> v;
    auto quantiles = [&](const std::vector<double>& c, double& lo, double& hi) {
      v.assign(c.begin(), c.begin() + std::ptrdiff_t(n));
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
      lo = v[k];
      std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(n - 1 - k), v.end());
      hi = v[n - 1 - k];
    };
    double qx0, qx1, qy0, qy1;
    quantiles(g.x, qx0, qx1);
    quantiles(g.y, qy0, qy1);
    xmin = std::max(xmin, qx0 - h_); xmax = std::min(xmax, qx1 + h_);
    ymin = std::max(ymin, qy0 - h_); ymax = std::min(ymax, qy1 + h_);
  }
  x0_ = xmin; y0_ = ymin;
  nx_ = std::max(1L, long((xmax - xmin) / h_) + 1);
  ny_ = std::max(1L, long((ymax - ymin) / h_) + 1);
  // A cloud of few grains spread far apart would still ask for a huge grid: cap the cell count
  // at a few per grain by enlarging the cells (correct for any cell >= 2 rmax + skin).
  while (double(nx_) * double(ny_) > 4.0 * double(n) + 16.0) {
    h_ *= 2.0;
    nx_ = std::max(1L, long((xmax - xmin) / h_) + 1);
    ny_ = std::max(1L, long((ymax - ymin) / h_) + 1);
  }
  const std::size_t nc = std::size_t(nx_ * ny_);
  resize_reusing(cell_of_, n);
  assign_reusing(start_, nc + 1, index_t{0});
  for (std::size_t k = 0; k < n; ++k) {
    // clamped into the grid on both sides (grains outside a trimmed extent, above)
    const long cx = std::clamp(long(std::floor((g.x[k] - x0_) / h_)), 0L, nx_ - 1);
    const long cy = std::clamp(long(std::floor((g.y[k] - y0_) / h_)), 0L, ny_ - 1);
    cell_of_[k] = index_t(cy * nx_ + cx);
    ++start_[std::size_t(cell_of_[k]) + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  resize_reusing(id_, n); resize_reusing(x_, n); resize_reusing(y_, n); resize_reusing(r_, n);
  assign_range_reusing(fill_, start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {  // ascending k: each cell lists its grains in order
    const index_t s = fill_[cell_of_[k]]++;
    id_[s] = index_t(k); x_[s] = g.x[k]; y_[s] = g.y[k]; r_[s] = g.r[k];
  }
}

void CellGrid::find_pairs(const Grains& g, double skin, PairList& out) {
  out.clear();
  if (g.size() < 2) return;
  bin(g, skin);
  // A dense grid that had to grow its cells far to stay within its cell budget would put many
  // grains in a cell and make the search quadratic: list the occupied cells instead. One or two
  // doublings (a packed pile in a box with room above it, like the benchmark's) stay dense:
  // the counting sort of the dense grid is the faster of the two there.
  sparse_ = h_ > 4.0 * h_min_;
  if (sparse_) {
    find_pairs_sparse(g, skin, out);
    return;
  }
  const double* x = x_.data(); const double* y = y_.data(); const double* r = r_.data();
  const index_t* id = id_.data();
  // Half stencil: same cell (later slots), then E, NW, N, NE.
  static const int sx[4] = {1, -1, 0, 1}, sy[4] = {0, 1, 1, 1};
  auto scan = [&](index_t a, index_t b0, index_t b1) {
    for (index_t b = b0; b < b1; ++b) {
      const double dx = x[b] - x[a], dy = y[b] - y[a];
      const double reach = r[a] + r[b] + skin;
      if (dx * dx + dy * dy < reach * reach) out.push(std::min(id[a], id[b]), std::max(id[a], id[b]));
    }
  };
  for (long cy = 0; cy < ny_; ++cy)
    for (long cx = 0; cx < nx_; ++cx) {
      const long c = cy * nx_ + cx;
      for (index_t a = start_[c]; a < start_[c + 1]; ++a) {
        scan(a, a + 1, start_[c + 1]);
        for (int s = 0; s < 4; ++s) {
          const long ox = cx + sx[s], oy = cy + sy[s];
          if (ox < 0 || ox >= nx_ || oy >= ny_) continue;
          const long o = oy * nx_ + ox;
          scan(a, start_[o], start_[o + 1]);
        }
      }
    }
  out.sort();
}

void CellGrid::find_pairs_sparse(const Grains& g, double skin, PairList& out) {
  const std::size_t n = g.size();
  const double h = h_min_;
  // cell coordinates as 64-bit integers; a coordinate past +-2^60 cells is clamped (such a
  // grain has no neighbour a double could resolve anyway)
  const double lim = 1.15e18;
  auto cell = [&](double v) { return (long long)std::floor(std::clamp(v / h, -lim, lim)); };
  occ_.resize(n);
  for (std::size_t k = 0; k < n; ++k) occ_[k] = {cell(g.y[k]), cell(g.x[k]), index_t(k)};
  std::sort(occ_.begin(), occ_.end(), [](const Occupant& a, const Occupant& b) {
    return a.cy != b.cy ? a.cy < b.cy : a.cx != b.cx ? a.cx < b.cx : a.k < b.k;
  });
  // the slots [first, last) of the cell (cy, cx), or an empty range
  auto range = [&](long long cy, long long cx) {
    auto lo = std::lower_bound(occ_.begin(), occ_.end(), Occupant{cy, cx, 0}, [](const Occupant& a, const Occupant& b) {
      return a.cy != b.cy ? a.cy < b.cy : a.cx < b.cx;
    });
    auto hi = lo;
    while (hi != occ_.end() && hi->cy == cy && hi->cx == cx) ++hi;
    return std::make_pair(lo, hi);
  };
  auto test = [&](index_t a, index_t b) {
    const double dx = g.x[b] - g.x[a], dy = g.y[b] - g.y[a];
    const double reach = g.r[a] + g.r[b] + skin;
    if (dx * dx + dy * dy < reach * reach) out.push(std::min(a, b), std::max(a, b));
  };
  static const int sx[4] = {1, -1, 0, 1}, sy[4] = {0, 1, 1, 1};  // half the stencil, as the dense grid
  for (auto c0 = occ_.begin(); c0 != occ_.end();) {
    auto c1 = c0;
    while (c1 != occ_.end() && c1->cy == c0->cy && c1->cx == c0->cx) ++c1;
    decltype(range(0, 0)) nb[4];
    for (int s = 0; s < 4; ++s) nb[s] = range(c0->cy + sy[s], c0->cx + sx[s]);
    for (auto a = c0; a != c1; ++a) {
      for (auto b = a + 1; b != c1; ++b) test(a->k, b->k);
      for (int s = 0; s < 4; ++s)
        for (auto b = nb[s].first; b != nb[s].second; ++b) test(a->k, b->k);
    }
    c0 = c1;
  }
  out.sort();
}

std::vector<index_t> CellGrid::cell_order(const Grains& g, double skin) {
  if (g.size() == 0) return {};
  bin(g, skin);
  return id_;
}

}  // namespace dem2d
