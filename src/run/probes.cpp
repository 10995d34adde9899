#include "run/probes.hpp"
#include "run/step_count.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d {

std::vector<std::string> probe_columns(ProbeKind k) {
  switch (k) {
    case ProbeKind::grain: return {"t", "x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "torque", "rot_accum"};
    case ProbeKind::contact: return {"t", "fn", "ft", "slip", "delta", "ds", "nx", "ny", "roll_torque", "in_contact"};
    case ProbeKind::wall: return {"t", "ax", "ay", "bx", "by", "angle", "fx", "fy", "fn", "px", "py", "n_contacts", "vx", "vy", "work"};
    case ProbeKind::energy: return {"t", "kinetic", "elastic", "potential", "wall_work", "dissipated", "total"};
    case ProbeKind::contacts: return {"t", "n_contacts", "n_wall_contacts", "n_sliding", "rebuilds", "coordination"};
  }
  return {};
}

std::vector<Probe> make_probes(const Scene& s, const World& w) {
  std::vector<Probe> out;
  for (const auto& ps : s.probes) {
    Probe p;
    p.spec = ps;
    const double every = ps.every > 0 ? ps.every : s.output.every;
    p.every_steps = every > 0 ? steps_of(every, w.dt, ps.every > 0 ? "probes." + ps.name + ".every" : "output.every") : 1;
    p.columns = probe_columns(ps.kind);
    auto check_grain = [&](index_t g) {
      if (g < 0 || std::size_t(g) >= w.n_grains())
        throw InputError(fmt::format("{}: probe '{}': grain {} does not exist (the scene has {} grains)",
                                     s.source_file, ps.name, g, w.n_grains()));
    };
    if (!ps.wall.empty()) {
      for (std::size_t q = 0; q < w.walls.size(); ++q) if (w.walls[q].name == ps.wall) p.wall = int(q);
      if (p.wall < 0) throw InputError(fmt::format("{}: probe '{}': no wall named '{}'", s.source_file, ps.name, ps.wall));
    }
    if (ps.kind == ProbeKind::grain) {
      if (ps.grains.size() != 1) throw InputError(fmt::format("{}: probe '{}': a grain probe names one grain", s.source_file, ps.name));
      check_grain(ps.grains[0]);
    }
    if (ps.kind == ProbeKind::contact) {
      if (!(ps.grains.size() == 2 || (ps.grains.size() == 1 && p.wall >= 0)))
        throw InputError(fmt::format("{}: probe '{}': a contact probe names two grains, or one grain and a wall",
                                     s.source_file, ps.name));
      for (auto g : ps.grains) check_grain(g);
    }
    if (ps.kind == ProbeKind::wall && p.wall < 0)
      throw InputError(fmt::format("{}: probe '{}': a wall probe names a wall", s.source_file, ps.name));
    out.push_back(p);
  }
  return out;
}

long find_pair(const World& w, index_t i, index_t j) {
  if (i > j) std::swap(i, j);
  const auto key = pair_key(i, j);
  long lo = 0, hi = long(w.pairs.size());
  while (lo < hi) {
    const long mid = (lo + hi) / 2;
    const auto k = pair_key(w.pairs.i[std::size_t(mid)], w.pairs.j[std::size_t(mid)]);
    if (k < key) lo = mid + 1; else hi = mid;
  }
  return (lo < long(w.pairs.size()) && pair_key(w.pairs.i[std::size_t(lo)], w.pairs.j[std::size_t(lo)]) == key) ? lo : -1;
}

long find_wall_pair(const World& w, index_t grain, int wall) {
  for (std::size_t p = 0; p < w.wgrain.size(); ++p)
    if (w.wgrain[p] == grain && w.wwall[p] == wall) return long(p);
  return -1;
}

void probe_row(const Probe& p, const World& w, double energy0, std::vector<double>& row) {
  row.clear();
  row.push_back(w.t);
  const Grains& g = w.g;
  switch (p.spec.kind) {
    case ProbeKind::grain: {
      const auto k = std::size_t(p.spec.grains[0]);
      const double h = 0.5 * w.dt;  // velocities at the integer step (world.cpp)
      row.insert(row.end(), {g.x[k], g.y[k], g.theta[k], g.vx[k] + h * g.fx[k] * g.inv_mx[k],
                             g.vy[k] + h * g.fy[k] * g.inv_my[k], g.omega[k] + h * g.torque[k] * g.inv_i[k],
                             g.fx[k], g.fy[k], g.torque[k], g.rot_accum[k]});
      break;
    }
    case ProbeKind::contact: {
      const bool pair = p.spec.grains.size() == 2;
      const long q = pair ? find_pair(w, p.spec.grains[0], p.spec.grains[1]) : find_wall_pair(w, p.spec.grains[0], p.wall);
      if (q < 0) { row.insert(row.end(), {0, 0, 0, 0, 0, 0, 0, 0, 0}); break; }
      const auto u = std::size_t(q);
      const PairState s = pair ? w.pair_state(u) : w.wall_state(u);
      const std::vector<double>& hist = pair ? w.cg.ds : w.cw.ds;
      const double ds = hist.empty() ? 0.0 : hist[u];
      // report forces on the lower-index grain as named first
      const double sgn = (pair && p.spec.grains[0] > p.spec.grains[1]) ? -1.0 : 1.0;
      row.insert(row.end(), {s.fn, sgn * s.ft, double(s.slipping), s.delta, ds, sgn * s.nx, sgn * s.ny,
                             sgn * s.torque, double(s.delta > 0)});
      break;
    }
    case ProbeKind::wall: {
      const Wall& wl = w.walls[std::size_t(p.wall)];
      const Vec2 pa = wl.point_of_application();
      row.insert(row.end(), {wl.a.x(), wl.a.y(), wl.b.x(), wl.b.y(), wl.angle, wl.force.x(), wl.force.y(),
                             wl.normal_force(), pa.x(), pa.y(), double(wl.n_contacts), wl.velocity.x(),
                             wl.velocity.y(), wl.work});
      break;
    }
    case ProbeKind::energy: {
      const double k = w.kinetic_energy(), e = w.elastic_energy(), u = w.potential_energy();
      const double total = k + e + u;
      row.insert(row.end(), {k, e, u, w.work_walls, energy0 + w.work_walls - total, total});
      break;
    }
    case ProbeKind::contacts: {
      std::size_t sl = 0;
      for (std::size_t q = 0; q < w.pairs.size(); ++q) sl += w.cg.slip[q] != 0;  // set only where touching
      const std::size_t nc = w.count_contacts();
      row.insert(row.end(), {double(nc), double(w.count_wall_contacts()), double(sl), double(w.rebuilds),
                             w.n_grains() ? 2.0 * double(nc) / double(w.n_grains()) : 0.0});
      break;
    }
  }
}

}  // namespace dem2d
