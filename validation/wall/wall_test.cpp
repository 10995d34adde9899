#include "validation/wall/wall_test.hpp"

#include "measure/packing.hpp"
#include "scene/single_group_scene.hpp"
#include "validation/cell/table_3_3_contact.hpp"
#include "validation/study/stage_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace dem2d::wall {

double chain_load(double g_c, double rho, double r_c) { return pi * r_c * rho * g_c / 2.0; }

namespace {

WallSpec fixed_wall(const std::string& name, const Vec2& a, const Vec2& b, const ContactParams& c) {
  WallSpec w;
  w.name = name;
  w.a = a;
  w.b = b;
  w.contact = c;
  w.motion = WallMotionKind::fixed;
  return w;
}

// the highest backfill grain's top above the floor
double highest_top(const World& w, std::size_t backfill, double yb) {
  double h = -1e300;
  for (std::size_t k = 0; k < backfill; ++k) h = std::max(h, w.g.y[k] + w.g.r[k]);
  return h - yb;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<double> wall_layer_pressures(const World& w, double y0, double y1) {
  std::vector<double> p(std::size_t(n_layers), 0.0);
  const double dy = (y1 - y0) / n_layers;
  for (std::size_t q = 0; q < w.wgrain.size(); ++q) {
    if (w.wwall[q] != wall_moving || !(w.cw.fn[q] > 0)) continue;
    const double y = w.wpy[q];
    if (y < y0 || y > y1) continue;
    const int k = std::min(n_layers - 1, int((y - y0) / dy));
    p[std::size_t(k)] += w.cw.fn[q];
  }
  for (double& v : p) v /= dy;
  return p;
}

Scene wall_scene(const sample::Prepared& smp, const LoadSpec& spec, std::size_t& chain_grains) {
  const sample::Recipe& rc = smp.recipe;
  Scene s = single_group_scene({"(retaining wall)", "retaining wall", "sand", rc.density, cell::table_3_3_contact(),
                                TangentialLawKind::stick_slip, RollingLawKind::shifted_normal,
                                RollingLeverKind::harmonic},
                               smp.grains);
  s.gravity = Vec2(0.0, -spec.gravity);  // the backfill's own weight
  GroupSpec chain;
  chain.name = "chain";
  chain.material = "sand";
  chain.gravity = Vec2(0.0, 0.0);  // g_c, raised by the loading's ramp
  s.groups.push_back(chain);
  const double xl = smp.walls[sample::wall_left].a.x(), xr = smp.walls[sample::wall_right].a.x();
  const double yb = smp.walls[sample::wall_bottom].a.y(), yt = smp.walls[sample::wall_top].a.y();
  const double e = 3.0 * rc.dmax, top = yt + 0.5 * (yt - yb);  // the walls reach well above the surface
  const ContactParams smooth = cell::smooth_wall_contact();
  // Fig. 5.7: the retaining wall from H_b up, below it a fixed segment of the same line
  s.walls.push_back(fixed_wall("retaining_wall", {xl, yb + spec.wall_base_height}, {xl, top}, smooth));
  s.walls.push_back(fixed_wall("wall_base", {xl, yb - e}, {xl, yb + spec.wall_base_height}, smooth));
  s.walls.push_back(fixed_wall("far_wall", {xr, yb - e}, {xr, top}, smooth));
  s.walls.push_back(fixed_wall("floor", {xl - e, yb}, {xr + e, yb}, smooth));
  // the chain: as many grains of r_c as the width holds, straight, just above the highest grain
  ChainSpec ch;
  ch.group = "chain";
  ch.r = chain_radius;
  ch.spacing = 2.0 * chain_radius;
  ch.n = int(std::floor((xr - xl) / ch.spacing * (1.0 - 1e-9)));
  ch.on_top = true;
  ch.x0 = xl + 0.5 * ((xr - xl) - (ch.n - 1) * ch.spacing);  // centred, the ends r_c from the walls or less
  ch.lift = 0.05 * chain_radius;
  s.bonds.chains = {ch};
  s.bonds.params = BondParams{};  // Table 5.2
  s.time_step.eps = spec.eps;
  s.max_overlap_fraction = 0.5;
  chain_grains = std::size_t(ch.n);
  return s;
}

LoadResult run_loading(const sample::Prepared& smp, const LoadSpec& spec, const ScenePatchPtr& patch,
                       const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadResult res;
  res.spec = spec;
  const sample::Recipe& rc = smp.recipe;
  res.grains = smp.grains.size();
  res.density = rc.density;
  res.d_mean = 0.5 * (rc.dmin + rc.dmax);
  res.xl = smp.walls[sample::wall_left].a.x();
  res.xr = smp.walls[sample::wall_right].a.x();
  res.yb = smp.walls[sample::wall_bottom].a.y();
  for (std::size_t k = 0; k < smp.grains.size(); ++k) res.solid_area += pi * smp.grains.r[k] * smp.grains.r[k];
  Scene s = wall_scene(smp, spec, res.chain);
  // the ramp of g_c (thesis 5.5.2: "gradually increasing g_c"), then the rest at the target
  StageSpec ramp{"ramp", {}, {}};
  ramp.end.duration = spec.ramp_time;
  ramp.changes = {SettingChange("groups.chain.gravity", {0.0, -spec.g_c}, true)};
  s.stages = {ramp, StageSpec{"rest", {}, {}}};
  Simulation sim = study::in_memory_simulation(std::move(s), patch);
  World& w = sim.world();
  res.dt = w.dt;
  const double y_layers0 = res.yb + spec.wall_base_height;
  // the rows keep the walls' forces; they become stresses over H once the rest has measured it
  const double h_box = 1.0;
  double acc_h = 0, acc_far = 0, acc_floor = 0, next_q = spec.record_every;
  long long acc_n = 0;
  StageHooks rh;
  rh.observe_every = 10;
  rh.observe = [&](const World& ww) {
    acc_h += ww.walls[wall_moving].force.x() * -1.0;
    acc_far += ww.walls[wall_far].force.x();
    acc_floor += -ww.walls[wall_floor].force.y();
    ++acc_n;
    const double gc = ww.body_ay.empty() ? 0.0 : -ww.body_ay[res.grains];
    const double q = chain_load(gc, rc.density);
    if (q < next_q) return;
    next_q += spec.record_every;
    LoadRow r{};
    r.t = ww.t;
    r.g_c = gc;
    r.q_u = q;
    r.sigma_h = acc_h / double(acc_n) / h_box;
    r.sigma_far = acc_far / double(acc_n) / h_box;
    r.floor = acc_floor / double(acc_n) / (res.xr - res.xl);
    r.k = r.sigma_h / q;
    acc_h = acc_far = acc_floor = 0;
    acc_n = 0;
    res.rows.push_back(r);
    if (progress && res.rows.size() % 10 == 0)
      progress(fmt::format("wall loading: q_u {:.1f} kPa, wall force {:.1f} N/m, {:.1f} s", q / 1e3, r.sigma_h,
                           seconds_since(t0)));
  };
  // the rest: the unbalanced force ratio of the loaded grains below its tolerance (no servo
  // wall here: sample/equilibrium_stage.hpp needs one), tested every 200 steps
  double unbalanced = 1e300, t_rest0 = 0;
  bool rested = false;
  StageHooks rest;
  rest.on_start = [&](World& ww) { t_rest0 = ww.t; };
  // the layer pressures at rest: the mean over the rest's last 200 observations (every 10
  // steps), kept in a ring
  std::vector<std::vector<double>> ring;
  std::size_t ring_next = 0;
  const std::size_t ring_size = 200;
  long long calls = 0;
  rest.observe_every = 10;
  rest.observe = [&](const World& ww) {
    if (calls++ % 20 == 0) {
      unbalanced = measure::unbalanced_force_ratio_loaded(ww.g, ww.contact_records(true));
      rested = unbalanced < spec.unbalanced_tolerance && ww.t - t_rest0 > 2000 * ww.dt;
    }
    const double h0_now = highest_top(ww, res.grains, res.yb);
    auto p = wall_layer_pressures(ww, y_layers0, res.yb + h0_now);
    p.push_back(-ww.walls[wall_moving].force.x());
    p.push_back(ww.walls[wall_far].force.x());
    if (ring.size() < ring_size) ring.push_back(p);
    else ring[ring_next] = p;
    ring_next = (ring_next + 1) % ring_size;
  };
  rest.done = [&]() {
    if (!rested && w.t - t_rest0 > spec.max_rest_time)
      throw InputError(fmt::format("not at rest after max_rest_time = {} s: unbalanced force ratio {:.3g}, expected below "
                                   "{:.3g}; raise max_rest_time or loosen unbalanced_tolerance",
                                   spec.max_rest_time, unbalanced, spec.unbalanced_tolerance));
    return rested;
  };
  study::run_stages(sim, {rh, rest}, "retaining wall loading");
  res.h0 = highest_top(w, res.grains, res.yb);
  res.height = res.h0 - spec.wall_base_height;
  for (auto& r : res.rows) {
    r.sigma_h /= res.height;
    r.sigma_far /= res.height;
    r.k = r.sigma_h / r.q_u;
  }
  AtRest& a = res.rest;
  a.time = w.t - t_rest0;
  a.unbalanced = unbalanced;
  a.q_u = chain_load(spec.g_c, rc.density);
  std::vector<double> mean(std::size_t(n_layers) + 2, 0.0);
  for (const auto& p : ring)
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += p[k] / double(ring.size());
  a.layers.y0 = y_layers0;
  a.layers.y1 = res.yb + res.h0;
  a.layers.pressure.assign(mean.begin(), mean.begin() + n_layers);
  a.sigma_h = mean[std::size_t(n_layers)] / res.height;
  a.sigma_far = mean[std::size_t(n_layers) + 1] / res.height;
  a.k0 = a.sigma_h / a.q_u;
  a.contacts = w.contact_records(false);
  a.world = w;
  res.steps = w.step;
  res.wall_s = seconds_since(t0);
  return res;
}

MoveResult run_move(const sample::Prepared& smp, const LoadResult& load, const MoveSpec& spec,
                    const ScenePatchPtr& patch, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MoveResult res;
  res.spec = spec;
  res.backfill = load.grains;
  std::size_t chain = 0;
  Scene s = wall_scene(smp, load.spec, chain);
  StageSpec mv{"move", {}, {}};
  s.stages = {mv};
  Simulation sim = study::in_memory_simulation(std::move(s), patch);
  World& w = sim.world();
  w = load.rest.world;  // the at-rest state, g_c at its target
  const double H = load.height, L = load.xr - load.xl;
  const double dir = spec.passive ? 1.0 : -1.0;  // +x: into the backfill
  const double x_start = w.walls[wall_moving].a.x();
  std::vector<double> x0 = w.g.x, y0 = w.g.y;
  const double q_u = load.rest.q_u;
  const double inertial = spec.speed / H * load.d_mean * std::sqrt(load.density / q_u);
  {  // the first row: the at-rest state (S = 0)
    MoveRow r0{};
    r0.sigma_h = load.rest.sigma_h;
    r0.k = load.rest.k0;
    r0.h_max = load.h0;
    r0.e = (L * load.h0 - load.solid_area) / load.solid_area;
    r0.inertial = inertial;
    res.rows.push_back(r0);
  }
  StageHooks h;
  h.on_start = [&](World& ww) {
    Wall& wl = ww.walls[wall_moving];
    wl.motion = WallMotionKind::translate;
    wl.pieces = {VelocityPiece{0.0, Vec2(dir * spec.speed, 0.0)}};
    std::fill(ww.g.rot_accum.begin(), ww.g.rot_accum.end(), 0.0);
  };
  double acc = 0, next = spec.record_every;
  long long n = 0;
  std::vector<std::vector<double>> lay_acc(spec.layer_at.size(), std::vector<double>(std::size_t(n_layers), 0.0));
  std::vector<long long> lay_n(spec.layer_at.size(), 0);
  bool done = false;
  h.observe_every = 20;
  h.observe = [&](const World& ww) {
    const double s_now = std::abs(ww.walls[wall_moving].a.x() - x_start);
    const double soh = s_now / H;
    acc += -ww.walls[wall_moving].force.x();  // the grains push the wall on the left towards -x
    ++n;
    for (std::size_t k = 0; k < spec.layer_at.size(); ++k)
      if (std::abs(soh - spec.layer_at[k]) <= spec.record_every) {
        const double hmax = highest_top(ww, res.backfill, load.yb);
        const auto p = wall_layer_pressures(ww, load.yb + load.spec.wall_base_height, load.yb + hmax);
        for (int l = 0; l < n_layers; ++l) lay_acc[k][std::size_t(l)] += p[std::size_t(l)];
        ++lay_n[k];
      }
    if (soh + 1e-12 < next) return;
    next += spec.record_every;
    MoveRow r{};
    r.s = s_now;
    r.s_over_h = soh;
    r.sigma_h = acc / double(n) / H;
    r.k = r.sigma_h / q_u;
    acc = 0;
    n = 0;
    r.h_max = highest_top(ww, res.backfill, load.yb);
    const double ht = 0.5 * (r.h_max + load.h0);
    // thesis 5.7b: e = (V_T - V_S) / V_S, V_T = L H_T - H S_p (passive); the active wall adds H S_a
    const double vt = L * ht - dir * H * s_now;
    r.e = (vt - load.solid_area) / load.solid_area;
    r.inertial = inertial;
    r.kinetic = ww.kinetic_energy();
    res.rows.push_back(r);
    if (progress && res.rows.size() % 10 == 0)
      progress(fmt::format("wall {}: S/H {:.4f}, sigma_h {:.2f} kPa, K {:.3f}, e {:.4f}, {:.1f} s", spec.name, soh,
                           r.sigma_h / 1e3, r.k, r.e, seconds_since(t0)));
    if (soh >= spec.s_max) done = true;
  };
  h.done = [&]() { return done; };
  study::run_stages(sim, {h}, fmt::format("retaining wall {} test", spec.name));
  for (std::size_t k = 0; k < spec.layer_at.size(); ++k) {
    Layers l;
    l.y0 = load.yb + load.spec.wall_base_height;
    l.y1 = load.yb + load.h0;
    for (int j = 0; j < n_layers; ++j)
      l.pressure.push_back(lay_n[k] ? lay_acc[k][std::size_t(j)] / double(lay_n[k]) : std::nan(""));
    res.layers.push_back(l);
  }
  res.final = w.g;
  res.walls = w.walls;
  res.ux.resize(w.n_grains());
  res.uy.resize(w.n_grains());
  double s_end = std::abs(w.walls[wall_moving].a.x() - x_start);
  for (std::size_t k = 0; k < w.n_grains(); ++k) {
    res.ux[k] = w.g.x[k] - x0[k];
    res.uy[k] = w.g.y[k] - y0[k];
    const double u = std::hypot(res.ux[k], res.uy[k]);
    // the moved soil: a backfill grain moved by more than half the wall's displacement (the
    // whole backfill moves by a fraction of it: its elastic compression or extension)
    if (k < res.backfill && u > 0.5 * s_end) res.reach = std::max(res.reach, w.g.x[k] - x_start);
  }
  res.steps = w.step - load.rest.world.step;
  res.wall_s = seconds_since(t0);
  return res;
}

}  // namespace dem2d::wall
