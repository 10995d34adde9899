#include "world/bond_stage.hpp"
#include "contact/bond_spring.hpp"
#include "core/grains.hpp"
#include <algorithm>
#include <cmath>
#include <numeric>

namespace dem2d {

void Bonds::make(const std::vector<std::pair<index_t, index_t>>& pairs, const Grains& g) {
  std::vector<std::pair<index_t, index_t>> p;
  p.reserve(pairs.size());
  for (const auto& [a, b] : pairs) p.emplace_back(std::min(a, b), std::max(a, b));
  std::sort(p.begin(), p.end());
  const std::size_t n = p.size();
  i.resize(n); j.resize(n); rest.resize(n); theta0.resize(n);
  ds.assign(n, 0.0); shortening.assign(n, 0.0); bend.assign(n, 0.0); fn.assign(n, 0.0); ft.assign(n, 0.0); mi.assign(n, 0.0);
  for (std::size_t b = 0; b < n; ++b) {
    const index_t a = p[b].first, c = p[b].second;
    i[b] = a; j[b] = c;
    rest[b] = std::hypot(g.x[c] - g.x[a], g.y[c] - g.y[a]);
    theta0[b] = g.theta[a] - g.theta[c];
  }
}

std::vector<std::uint64_t> Bonds::keys() const {
  std::vector<std::uint64_t> k(size());
  for (std::size_t b = 0; b < size(); ++b) k[b] = pair_key(i[b], j[b]);
  return k;
}

int add_bond_forces(World& w) {
  Bonds& B = w.bonds;
  Grains& g = w.g;
  const HotGrain* hot = w.hot.data();
  int bad = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    const index_t i = B.i[b], j = B.j[b];
    const HotGrain& a = hot[i];
    const HotGrain& c = hot[j];
    const double dx = c.x - a.x, dy = c.y - a.y;
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d;  // from i to j
    const double rvx = a.vx - c.vx, rvy = a.vy - c.vy;
    BondKinematics k;
    k.shortening = B.rest[b] - d;
    k.vn = rvx * nx + rvy * ny;
    k.vs = -rvx * ny + rvy * nx + a.r * a.w + c.r * c.w;  // eq. 2.13, as the contact kernel
    k.theta = (g.theta[i] - g.theta[j]) - B.theta0[b];
    k.dt = w.dt;
    const BondLoad l = bond_load(B.params, k, B.ds[b]);
    B.shortening[b] = k.shortening; B.bend[b] = k.theta;
    B.fn[b] = l.fn; B.ft[b] = l.ft; B.mi[b] = l.mi;
    // force on i: -Fn n + Ft s, on j the opposite; Ft turns both grains the same way (eq. 2.14)
    const double fx = -l.fn * nx - l.ft * ny, fy = -l.fn * ny + l.ft * nx;
    g.fx[i] += fx; g.fy[i] += fy; g.torque[i] += a.r * l.ft + l.mi;
    g.fx[j] -= fx; g.fy[j] -= fy; g.torque[j] += c.r * l.ft - l.mi;
    bad |= int(!std::isfinite(fx + fy + l.mi));
  }
  return bad;
}

void drop_bonded_pairs(const Bonds& b, PairList& pairs) {
  if (b.empty()) return;
  const std::vector<std::uint64_t> keys = b.keys();
  std::size_t out = 0, q = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::uint64_t k = pair_key(pairs.i[p], pairs.j[p]);
    while (q < keys.size() && keys[q] < k) ++q;
    if (q < keys.size() && keys[q] == k) continue;
    pairs.i[out] = pairs.i[p]; pairs.j[out] = pairs.j[p];
    ++out;
  }
  pairs.i.resize(out); pairs.j.resize(out);
}

double bond_elastic_energy(const World& w) {
  const Bonds& B = w.bonds;
  double e = 0.0;
  // the state the last bond stage saw (t_k), as the contacts' energy uses their last state
  for (std::size_t b = 0; b < B.size(); ++b) e += bond_energy(B.params, B.shortening[b], B.ds[b], B.bend[b]);
  return e;
}

}  // namespace dem2d
