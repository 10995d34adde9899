#include "world/world.hpp"
#include "world/bond_stage.hpp"
#include "contact/contact_geometry.hpp"

namespace dem2d {

PairState World::pair_state(std::size_t p) const {
  PairState s;
  if (!pairs_evaluated) return s;
  // the packed grains are those of the last contact stage (the next pack rewrites them)
  const HotGrain& a = hot[std::size_t(pairs.i[p])];
  const HotGrain& b = hot[std::size_t(pairs.j[p])];
  const ContactGeometryT<double> geo = contact_geometry(a.x, a.y, b.x, b.y, a.r, b.r);
  s.nx = geo.nx; s.ny = geo.ny;  // the normal also where apart, as a probe reports it
  if (!geo.touch) return s;
  s.delta = geo.delta;
  s.fn = cg.normal_force(p); s.ft = cg.force[p].ft;
  s.torque = cg.torque_i(p);
  s.torque_j = cg.torque_j(p);
  s.slipping = cg.slip[p] != 0;
  return s;
}

PairState World::wall_state(std::size_t q) const {
  const double m = cw.troll.empty() ? 0.0 : cw.troll[q];
  return PairState{cw.delta[q], cw.nx[q], cw.ny[q], cw.fn[q], cw.ft[q], m, -m, cw.slip[q] != 0};
}

std::vector<ContactRecord> World::contact_records(bool include_walls) const {
  std::vector<ContactRecord> out;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const PairState s = pair_state(p);
    if (s.delta <= 0.0) continue;
    ContactRecord c;
    c.i = pairs.i[p]; c.j = pairs.j[p];
    c.normal = Vec2(s.nx, s.ny);
    const Vec2 xi(g.x[c.i], g.y[c.i]), xj(g.x[c.j], g.y[c.j]);
    c.branch = xj - xi;
    // midway through the overlap
    c.point = xi + (g.r[c.i] - 0.5 * s.delta) * c.normal;
    c.delta = s.delta; c.fn = s.fn; c.ft = s.ft;
    c.torque = s.torque;
    c.slipping = s.slipping;
    out.push_back(c);
  }
  if (include_walls)
    for (std::size_t p = 0; p < wgrain.size(); ++p) {
      const PairState s = wall_state(p);
      if (s.delta <= 0.0) continue;
      ContactRecord c;
      c.i = wgrain[p]; c.j = -wwall[p] - 1;
      c.normal = Vec2(s.nx, s.ny);
      c.point = Vec2(wpx[p], wpy[p]);
      c.branch = c.point - Vec2(g.x[c.i], g.y[c.i]);
      c.delta = s.delta; c.fn = s.fn; c.ft = s.ft;
      c.torque = s.torque;
      c.slipping = s.slipping;
      out.push_back(c);
    }
  return out;
}

std::size_t World::count_contacts() const {
  std::size_t n = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) n += pair_state(p).delta > 0.0;
  return n;
}

std::size_t World::count_wall_contacts() const {
  std::size_t n = 0;
  for (double d : cw.delta) n += d > 0.0;
  return n;
}

double World::kinetic_energy() const {
  // At observer time (forces of step k known, velocities at k - 1/2): the velocity at the
  // integer step is the mean of the two half steps, v_k = v_{k-1/2} + a_k dt/2.
  double e = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double vx = g.vx[k] + 0.5 * dt * g.fx[k] * g.inv_mx[k];
    const double vy = g.vy[k] + 0.5 * dt * g.fy[k] * g.inv_my[k];
    const double om = g.omega[k] + 0.5 * dt * g.torque[k] * g.inv_i[k];
    e += 0.5 * g.mass[k] * (vx * vx + vy * vy) + 0.5 * g.inertia[k] * om * om;
  }
  return e;
}

double World::elastic_energy() const {
  double e = 0.0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const double d = pair_state(p).delta;
    if (d <= 0) continue;
    const auto& prm = params(pairs.i[p], pairs.j[p]);
    e += 0.5 * prm.normal.kn * d * d;
    if (!cg.ds.empty()) e += 0.5 * prm.tangential.ks * cg.ds[p] * cg.ds[p];
  }
  for (std::size_t p = 0; p < wgrain.size(); ++p) {
    if (cw.delta[p] <= 0) continue;
    const auto& prm = walls[wwall[p]].params;
    e += 0.5 * prm.normal.kn * cw.delta[p] * cw.delta[p];
    if (!cw.ds.empty()) e += 0.5 * prm.tangential.ks * cw.ds[p] * cw.ds[p];
  }
  if (!bonds.empty()) e += bond_elastic_energy(*this);
  return e;
}

double World::potential_energy() const {
  if (body_ax.empty()) return 0.0;
  double e = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k)
    e -= g.mass[k] * (body_ax[k] * g.x[k] + body_ay[k] * g.y[k]);
  return e;
}

}  // namespace dem2d
