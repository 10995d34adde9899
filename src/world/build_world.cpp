#include "world/build_world.hpp"
#include "contact/contact_param_table.hpp"
#include "io/h5_file.hpp"
#include "world/neighbour_update.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace dem2d {

void read_grains_snapshot(const std::string& file, int index, std::vector<GrainSpec>& out,
                          const std::string& group) {
  auto f = h5::File::open_ro(file);
  auto snaps = f.children("/snapshots");
  if (snaps.empty())
    throw InputError(fmt::format("'{}': no /snapshots group to read grains from", file));
  const int k = index < 0 ? int(snaps.size()) + index : index;
  if (k < 0 || k >= int(snaps.size()))
    throw InputError(fmt::format("'{}': snapshot index {} out of range (the file has {})", file,
                                 index, snaps.size()));
  const std::string base = "/snapshots/" + snaps[std::size_t(k)] + "/";
  // Every per-grain dataset has the length of x (h5::read_doubles_n) and finite values: a
  // shorter one would be read past its end.
  auto x = f.read_doubles(base + "x");
  const std::size_t n = x.size();
  const std::string per = "one per grain, as " + base + "x";
  auto y = h5::read_doubles_n(f, base + "y", n, per), r = h5::read_doubles_n(f, base + "r", n, per);
  std::vector<double> vx, vy, om, th;
  if (f.exists(base + "vx")) vx = h5::read_doubles_n(f, base + "vx", n, per);
  if (f.exists(base + "vy")) vy = h5::read_doubles_n(f, base + "vy", n, per);
  if (f.exists(base + "omega")) om = h5::read_doubles_n(f, base + "omega", n, per);
  if (f.exists(base + "theta")) th = h5::read_doubles_n(f, base + "theta", n, per);
  for (const auto* v : {&x, &y, &r, &vx, &vy, &om, &th}) {
    const char* name = v == &x ? "x" : v == &y ? "y" : v == &r ? "r" : v == &vx ? "vx" : v == &vy ? "vy"
                                                                      : v == &om ? "omega" : "theta";
    h5::require_finite(f, base + name, *v);
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    GrainSpec gsp;
    gsp.x = x[i]; gsp.y = y[i]; gsp.r = r[i];
    if (!vx.empty()) gsp.vx = vx[i];
    if (!vy.empty()) gsp.vy = vy[i];
    if (!om.empty()) gsp.omega = om[i];
    if (!th.empty()) gsp.theta = th[i];
    gsp.group = group;
    out.push_back(gsp);
  }
}

namespace {

int find_index(const std::vector<MaterialSpec>& v, const std::string& name) {
  for (std::size_t k = 0; k < v.size(); ++k) if (v[k].name == name) return int(k);
  return -1;
}
int find_group(const std::vector<GroupSpec>& v, const std::string& name) {
  for (std::size_t k = 0; k < v.size(); ++k) if (v[k].name == name) return int(k);
  return -1;
}

void fill_pair_table(World& w, const Scene& s) {
  const int nm = int(s.materials.size());
  w.n_materials = nm;
  w.pair_params.assign(std::size_t(nm * nm), ContactParams{});
  for (int a = 0; a < nm; ++a)
    for (int b = 0; b < nm; ++b)
      w.pair_params[std::size_t(a * nm + b)] =
          a == b ? s.materials[a].contact : mix_contact(s.materials[a].contact, s.materials[b].contact);
  for (const auto& it : s.interactions) {
    const int a = find_index(s.materials, it.material_a), b = find_index(s.materials, it.material_b);
    if (a < 0 || b < 0) continue;  // the parser has named the bad material already
    w.pair_params[std::size_t(a * nm + b)] = w.pair_params[std::size_t(b * nm + a)] = it.contact;
  }
}

void apply_group_body_force(World& w, const Scene& s) {
  const std::size_t n = w.n_grains();
  bool any = w.gravity.squaredNorm() > 0;
  for (const auto& gr : s.groups) any = any || (gr.gravity && gr.gravity->squaredNorm() > 0);
  if (!any) { w.body_ax.clear(); w.body_ay.clear(); return; }  // no body-force term at all
  w.body_ax.assign(n, w.gravity.x());
  w.body_ay.assign(n, w.gravity.y());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& gr = s.groups[std::size_t(w.g.group[k])];
    if (gr.gravity) { w.body_ax[k] = gr.gravity->x(); w.body_ay[k] = gr.gravity->y(); }
  }
}

}  // namespace

World build_world(const Scene& s, BuildReport* report) {
  World w;
  w.tangential = s.tangential;
  w.rolling = s.rolling;
  w.rolling_lever = s.rolling_lever;
  w.clip_normal = s.clip_normal;
  w.gravity = s.gravity;
  w.max_overlap_fraction = s.max_overlap_fraction;
  if (s.materials.empty()) throw InputError(s.source_file + ": no [[materials]] given");
  if (s.groups.empty()) throw InputError(s.source_file + ": no [[groups]] given");
  if (s.rolling == RollingLawKind::shifted_normal) {
    // the rolling spring k_r = rolling_stiffness * ks * r_eff^2 (contact/rolling_shifted_normal.hpp)
    auto need_spring = [&](const ContactParams& c, const std::string& where) {
      if (c.rolling.psi > 0 && !(c.tangential.ks * c.rolling.stiffness > 0))
        throw InputError(fmt::format("{}: {}: model.rolling = \"shifted_normal\" with psi = {} needs ks > 0 and "
                                     "rolling_stiffness > 0 (the rolling spring is k_r = rolling_stiffness * ks * "
                                     "r_eff^2); got ks = {}, rolling_stiffness = {}",
                                     s.source_file, where, c.rolling.psi, c.tangential.ks, c.rolling.stiffness));
    };
    for (const auto& m : s.materials) need_spring(m.contact, "materials." + m.name);
    for (const auto& it : s.interactions) need_spring(it.contact, "interactions " + it.material_a + "-" + it.material_b);
    for (const auto& wl : s.walls) need_spring(wl.contact, "walls." + wl.name);
  }
  fill_pair_table(w, s);

  std::vector<GrainSpec> specs = s.grains.inline_grains;
  if (!s.grains.snapshot_file.empty())
    read_grains_snapshot(s.grains.snapshot_file, s.grains.snapshot_index, specs,
                         s.grains.snapshot_group.empty() ? s.groups[0].name : s.grains.snapshot_group);
  // chains of bonded grains (the flexible loading chain, thesis 5.5.2): after every other grain
  std::vector<std::pair<index_t, index_t>> bond_pairs = s.bonds.list;
  for (std::size_t c = 0; c < s.bonds.chains.size(); ++c) {
    const ChainSpec& ch = s.bonds.chains[c];
    Vec2 start = ch.start, dir = ch.direction;
    if (ch.on_top) {
      if (specs.empty())
        throw InputError(fmt::format("{}: bonds.chains[{}]: on_top = true needs grains before the chain to lie on",
                                     s.source_file, c));
      double top = -std::numeric_limits<double>::infinity();
      for (const auto& sp : specs) top = std::max(top, sp.y + sp.r);
      start = Vec2(ch.x0, top + ch.r + ch.lift);
      dir = Vec2(1.0, 0.0);
    }
    for (int k = 0; k < ch.n; ++k) {
      GrainSpec g;
      g.x = start.x() + k * ch.spacing * dir.x();
      g.y = start.y() + k * ch.spacing * dir.y();
      g.r = ch.r;
      g.group = ch.group;
      specs.push_back(g);
      if (k > 0) bond_pairs.emplace_back(index_t(specs.size() - 2), index_t(specs.size() - 1));
    }
  }
  const std::size_t n = specs.size();
  for (const auto& [a, b] : bond_pairs)
    if (std::size_t(std::max(a, b)) >= n)
      throw InputError(fmt::format("{}: bonds.list: pair [{}, {}] names a grain beyond the {} the scene has",
                                   s.source_file, a, b, n));
  w.g.resize(n);
  w.material.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& sp = specs[k];
    int gi = sp.group.empty() ? 0 : find_group(s.groups, sp.group);
    if (gi < 0) throw InputError(fmt::format("{}: grain {} names group '{}', which no [[groups]] entry defines",
                                             s.source_file, k, sp.group));
    const auto& gr = s.groups[std::size_t(gi)];
    const int mi = find_index(s.materials, gr.material);
    if (mi < 0) throw InputError(fmt::format("{}: group '{}' names material '{}', which is not defined",
                                             s.source_file, gr.name, gr.material));
    if (!(sp.r > 0)) throw InputError(fmt::format("{}: grain {}: radius {} must be > 0 m", s.source_file, k, sp.r));
    w.g.set_disk(k, sp.r, s.materials[std::size_t(mi)].density);
    w.g.group[k] = gi;
    w.material[k] = mi;
    w.g.x[k] = sp.x; w.g.y[k] = sp.y; w.g.theta[k] = sp.theta;
    w.g.vx[k] = sp.vx; w.g.vy[k] = sp.vy; w.g.omega[k] = sp.omega;
    // constraints become zero inverse mass: no branch in the integrator
    if (gr.velocity) { w.g.vx[k] = gr.velocity->x(); w.g.vy[k] = gr.velocity->y(); w.g.inv_mx[k] = w.g.inv_my[k] = 0; }
    if (gr.lock_x) w.g.inv_mx[k] = 0;
    if (gr.lock_y) w.g.inv_my[k] = 0;
    if (gr.omega) { w.g.omega[k] = *gr.omega; w.g.inv_i[k] = 0; }
    if (gr.lock_rotation) { w.g.inv_i[k] = 0; if (!gr.omega) w.g.omega[k] = 0; }
  }
  apply_group_body_force(w, s);
  if (!bond_pairs.empty()) {
    w.bonds.params = s.bonds.params;
    w.bonds.make(bond_pairs, w.g);  // rest length and rotation as built
  }
  for (auto* v : {&w.ax, &w.ay, &w.alpha}) v->assign(n, 0.0);
  w.hot.resize(n);

  for (const auto& ws : s.walls) {
    Wall wl;
    wl.name = ws.name; wl.a = wl.a0 = ws.a; wl.b = wl.b0 = ws.b;
    wl.params = ws.contact; wl.motion = ws.motion; wl.pieces = ws.velocity;
    wl.pivot = ws.pivot; wl.omega = ws.omega; wl.servo = ws.servo;
    w.walls.push_back(wl);
  }

  // neighbour strategy: a scene of a few grains needs no grid (what a scene does not use costs nothing)
  double rmin = std::numeric_limits<double>::infinity();
  for (double r : w.g.r) rmin = std::min(rmin, r);
  w.skin = s.skin > 0 ? s.skin : (n ? 0.1 * rmin : 0.0);
  w.method = s.neighbour;
  if (w.method == NeighbourKind::automatic) w.method = n <= 64 ? NeighbourKind::all_pairs : NeighbourKind::cell_grid;
  if (w.method == NeighbourKind::listed) {
    for (const auto& pr : s.listed_contacts) {
      if (pr.first < 0 || pr.second < 0 || std::size_t(pr.first) >= n || std::size_t(pr.second) >= n || pr.first == pr.second)
        throw InputError(fmt::format("{}: neighbour.contacts: pair [{}, {}] does not name two grains of the {} given",
                                     s.source_file, pr.first, pr.second, n));
      w.pairs.push(std::min(pr.first, pr.second), std::max(pr.first, pr.second));
    }
    w.pairs.sort();
  }
  if (report)
    report->neighbour = w.method == NeighbourKind::listed ? "listed" : w.method == NeighbourKind::all_pairs ? "all_pairs" : "cell_grid";

  const TimeStepInfo ts = choose_time_step(w, s.time_step);
  w.dt = ts.dt;
  if (!(w.dt > 0)) throw InputError(s.source_file + ": time_step: the step is not positive (dt or eps)");
  if (!std::isfinite(w.dt))
    throw InputError(fmt::format("{}: time_step: dt = eps sqrt(m_min/kn) is {} (eps = {}): a normal stiffness kn of "
                                 "0 or too small for a double; give kn > 0 or time_step.dt",
                                 s.source_file, w.dt, s.time_step.eps));
  // the limit of the engine's scheme (world/time_step.cpp), below the central-difference one
  if (w.dt > ts.dt_critical && !s.time_step.force)
    throw InputError(fmt::format("{}: time_step: dt = {:.6g} s is {:.4g} x the scheme's single-contact critical step "
                                 "{:.6g} s ({}), above which it diverges; lower dt or eps, or set time_step.force = "
                                 "true",
                                 s.source_file, w.dt, w.dt / ts.dt_critical, ts.dt_critical, ts.limiting));
  if (report) report->time_step = ts;
  rebuild_pairs(w);
  return w;
}

void apply_change(World& w, const Scene& s, const SettingChange& c) {
  // what the key names was read once, when the change was made (scene/setting_target.hpp)
  const SettingTarget& t = c.target;
  const std::string& key = t.key;
  auto num = [&](std::size_t k = 0) {
    if (c.values.size() <= k) throw InputError(fmt::format("stage setting '{}': expected {} number(s)", key, k + 1));
    return c.values[k];
  };
  auto contact_field = [&](ContactParams& p) -> double& {
    if (t.row) return t.row->ref(p);
    throw InputError(fmt::format("stage setting '{}': '{}' is not a contact parameter ({})", key, t.field,
                                 fmt::join(contact_param_keys(), ", ")));
  };
  switch (t.scope) {
    case SettingScope::gravity: {
      w.gravity = Vec2(num(0), num(1));
      Scene tmp;  // group gravity overrides stay as the scene gave them
      tmp.groups = s.groups;
      tmp.gravity = w.gravity;
      apply_group_body_force(w, tmp);
      ++w.body_force_version;
      return;
    }
    case SettingScope::group: {
      if (t.field != "gravity") break;
      // a group's own body acceleration (the loading chain's g_c, thesis ch. 5)
      const int gi = find_group(s.groups, t.name);
      if (gi < 0) throw InputError(fmt::format("stage setting '{}': no group '{}'", key, t.name));
      if (w.body_ax.empty()) { w.body_ax.assign(w.n_grains(), w.gravity.x()); w.body_ay.assign(w.n_grains(), w.gravity.y()); }
      for (std::size_t k = 0; k < w.n_grains(); ++k)
        if (w.g.group[k] == gi) { w.body_ax[k] = num(0); w.body_ay[k] = num(1); }
      ++w.body_force_version;
      return;
    }
    case SettingScope::material: {
      if (t.field.find('.') != std::string::npos) break;
      const int m = find_index(s.materials, t.name);
      if (m < 0) throw InputError(fmt::format("stage setting '{}': no material '{}'", key, t.name));
      if (t.field == "density") throw InputError(fmt::format("stage setting '{}': density cannot change during a run", key));
      // every pair that involves this material and was not given explicitly
      const double v = num();
      for (int b = 0; b < w.n_materials; ++b) {
        bool explicit_pair = false;
        for (const auto& it : s.interactions)
          explicit_pair |= (it.material_a == t.name && it.material_b == s.materials[std::size_t(b)].name) ||
                           (it.material_b == t.name && it.material_a == s.materials[std::size_t(b)].name);
        if (explicit_pair && b != m) continue;
        if (b == m) contact_field(w.pair_params[std::size_t(m * w.n_materials + m)]) = v;
        else {
          // recompute the mean with the other material's own value
          ContactParams own = w.pair_params[std::size_t(m * w.n_materials + m)];
          contact_field(own) = v;
          const ContactParams mixed = mix_contact(own, w.pair_params[std::size_t(b * w.n_materials + b)]);
          w.pair_params[std::size_t(m * w.n_materials + b)] = w.pair_params[std::size_t(b * w.n_materials + m)] = mixed;
        }
      }
      return;
    }
    case SettingScope::wall: {
      Wall* wl = nullptr;
      for (auto& x : w.walls) if (x.name == t.name) wl = &x;
      if (!wl) throw InputError(fmt::format("stage setting '{}': no wall '{}'", key, t.name));
      const std::string& f = t.field;
      if (f.compare(0, 6, "servo.") == 0 && t.path.size() == 4) {
        const std::string& g = t.path[3];
        if (g == "target_stress") wl->servo.target_stress = num();
        else if (g == "alpha") wl->servo.alpha = num();
        else if (g == "max_speed") wl->servo.max_speed = num();
        else if (g == "length") wl->servo.length = num();
        else if (g == "direction") wl->servo.direction = Vec2(num(0), num(1)).normalized();
        else throw InputError(fmt::format("stage setting '{}': unknown servo field '{}'", key, g));
        return;
      }
      if (f == "motion") {
        // encoded by the parser: 0 fixed, 1 translate, 2 rotate, 3 servo
        const int m = int(num());
        if (m < 0 || m > 3) throw InputError(fmt::format("stage setting '{}': unknown motion code {}", key, m));
        if (m == 2 && wl->motion != WallMotionKind::rotate) { wl->a0 = wl->a; wl->b0 = wl->b; wl->angle = 0; }
        wl->motion = WallMotionKind(m);
        return;
      }
      if (f == "omega") {
        if (wl->motion != WallMotionKind::rotate) {
          wl->a0 = wl->a; wl->b0 = wl->b; wl->angle = 0; wl->motion = WallMotionKind::rotate;
        }
        // keep the turned geometry: re-base the rotation at the current angle
        wl->omega = num();
        return;
      }
      if (f == "velocity") {
        wl->motion = WallMotionKind::translate;
        wl->pieces = {VelocityPiece{0.0, Vec2(num(0), num(1))}};
        return;
      }
      contact_field(wl->params) = num();
      return;
    }
    default:
      break;
  }
  throw InputError(fmt::format("stage setting '{}': not a key a stage can change "
                               "(gravity, materials.<name>.<param>, walls.<name>.<field>)", key));
}

}  // namespace dem2d
