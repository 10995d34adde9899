#include "validation/oedometer/oedometer_test.hpp"

#include "measure/fabric_tensor.hpp"
#include "measure/packing.hpp"
#include "measure/stress_tensor.hpp"
#include "sample/equilibrium_stage.hpp"
#include "scene/single_group_scene.hpp"
#include "validation/study/stage_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace dem2d::oedometer {

const std::vector<std::string>& row_columns() {
  static const std::vector<std::string> c = {
      "t", "target", "leg", "loading", "sxx", "syy", "sxy", "k0", "wall_h", "wall_v", "k0_wall", "ocr",
      "phi_xx", "phi_yy", "phi_xy", "anisotropy", "n_0_10", "n_80_90", "contacts", "coordination",
      "porosity", "eps_v", "inertial_number", "kinetic_energy", "sliding_fraction"};
  return c;
}

std::vector<double> row_values(const Row& r) {
  return {r.t, r.target, double(r.leg), r.loading ? 1.0 : 0.0, r.sxx, r.syy, r.sxy, r.k0, r.wall_h, r.wall_v,
          r.k0_wall, r.ocr, r.phi_xx, r.phi_yy, r.phi_xy, r.anisotropy, r.n_0_10, r.n_80_90, r.contacts,
          r.coordination, r.porosity, r.eps_v, r.inertial_number, r.kinetic_energy, r.sliding_fraction};
}

namespace {

using sample::wall_bottom;
using sample::wall_left;
using sample::wall_right;
using sample::wall_top;

// The cell the four walls enclose (sides along y, plate and bottom along x).
measure::Box cell_of(const std::vector<Wall>& w) {
  return {w[wall_left].a.x(), w[wall_right].a.x(), w[wall_bottom].a.y(), w[wall_top].a.y()};
}
double width_of(const measure::Box& b) { return b.xmax - b.xmin; }
double height_of(const measure::Box& b) { return b.ymax - b.ymin; }

WallSpec fixed_wall(int k, const Vec2& a, const Vec2& b, const ContactParams& c) {
  WallSpec w;
  w.name = sample::box_wall_name(k);
  w.a = a;
  w.b = b;
  w.contact = c;
  w.motion = WallMotionKind::fixed;
  return w;
}

// Wall stresses of the cell from the loads the grains put on the walls: sides over the
// current height, plate and bottom over the width.
void wall_stresses(const std::vector<Wall>& wl, double& h, double& v) {
  const measure::Box b = cell_of(wl);
  h = 0.5 * (wl[wall_right].force.x() - wl[wall_left].force.x()) / height_of(b);
  v = 0.5 * (wl[wall_top].force.y() - wl[wall_bottom].force.y()) / width_of(b);
}

// Love-Weber stress (thesis eq. 4.7) over the cell: the grain-grain and grain-wall contacts
// over the area the walls enclose; symmetric part, the rolling torques make it non-symmetric.
Mat2 love_weber(const std::vector<ContactRecord>& cs, const std::vector<Wall>& wl) {
  return measure::average_stress(cs, cell_of(wl).area(), true, true);
}

RestState rest_state(const World& w, double t, double unbalanced) {
  RestState s;
  s.time = t;
  const std::vector<ContactRecord> cs = w.contact_records(true);
  const Mat2 sig = love_weber(cs, w.walls);
  s.sxx = sig(0, 0);
  s.syy = sig(1, 1);
  s.k0 = s.sxx / s.syy;
  double h = 0, v = 0;
  wall_stresses(w.walls, h, v);
  s.k0_wall = h / v;
  s.anisotropy = measure::anisotropy_ratio(measure::fabric_tensor(cs));
  s.unbalanced = unbalanced;
  std::size_t n = 0;
  for (const auto& c : cs) n += !c.is_wall();
  s.contacts = double(n);
  s.porosity = measure::porosity(w.g, cell_of(w.walls));
  s.rose = measure::rose(cs, 18);
  return s;
}

void validate(const TestSpec& s, const sample::Prepared& p) {
  auto need = [&](bool ok, const char* what, double v, const char* expected) {
    if (!ok) throw InputError(fmt::format("oedometer test '{}': {} = {}; expected {}", s.name, what, v, expected));
  };
  need(s.path.size() >= 2, "number of path nodes", double(s.path.size()), "at least 2");
  for (double p : s.path) need(p > 0, "a path node", p, "> 0 Pa");
  for (std::size_t k = 1; k < s.path.size(); ++k)
    need(s.path[k] != s.path[k - 1], "a path segment of zero length at node", double(k), "distinct nodes");
  need(s.stress_rate > 0, "stress_rate", s.stress_rate, "> 0 Pa/s");
  need(s.record_every > 0, "record_every", s.record_every, "> 0 Pa");
  need(s.eps > 0, "eps", s.eps, "> 0");
  need(p.walls.size() == 4, "number of sample walls", double(p.walls.size()), "4 (left, right, bottom, top)");
}

}  // namespace

TestResult run_test(const sample::Prepared& smp, const TestSpec& spec, const ScenePatchPtr& patch,
                    const Progress& progress) {
  validate(spec, smp);
  const auto wall_start = std::chrono::steady_clock::now();
  const sample::Recipe& rc = smp.recipe;
  TestResult res;
  res.spec = spec;
  res.grains = smp.grains.size();
  res.density = rc.density;
  res.d_mean = 0.5 * (rc.dmin + rc.dmax);  // as the preparation's inertial number

  // --- the cell: fixed smooth sides and bottom, the servo plate (thesis 4.3.1, Fig. 4.3)
  Scene s = single_group_scene({"(oedometer " + spec.name + ")", "oedometer " + spec.name, "sand", rc.density,
                                spec.grain_contact, TangentialLawKind::stick_slip, RollingLawKind::shifted_normal,
                                RollingLeverKind::harmonic},
                               smp.grains);
  const measure::Box c0 = cell_of(smp.walls);
  const double xl = c0.xmin, xr = c0.xmax, yb = c0.ymin, yt = c0.ymax;
  // The sides reach 3 dmax past the plate and the bottom (the plate moves by a few per cent
  // of the height at most); plate and bottom reach 3 dmax past the sides, so the corners stay
  // closed.
  const double e = 3.0 * rc.dmax;
  const double sigma0 = spec.path.front();
  const double cap = spec.plate_inertial_number / (res.d_mean * std::sqrt(rc.density / sigma0)) * (yt - yb);
  s.walls.push_back(fixed_wall(wall_left, {xl, yb - e}, {xl, yt + e}, spec.wall_contact));
  s.walls.push_back(fixed_wall(wall_right, {xr, yb - e}, {xr, yt + e}, spec.wall_contact));
  ContactParams plates = spec.wall_contact;
  if (spec.rough_plates) plates.tangential = spec.grain_contact.tangential;
  s.walls.push_back(fixed_wall(wall_bottom, {xl - e, yb}, {xr + e, yb}, plates));
  s.walls.push_back(sample::box_servo_wall(wall_top, {xl - e, yt}, {xr + e, yt}, plates, sigma0, cap));
  s.time_step.eps = spec.eps;
  s.max_overlap_fraction = 0.5;
  s.stages = {StageSpec{"rest_start", {}, {}}, StageSpec{"path", {}, {}}, StageSpec{"rest_end", {}, {}}};
  Simulation sim = study::in_memory_simulation(std::move(s), patch);
  World& w = sim.world();
  res.dt = w.dt;
  w.walls[wall_top].servo.alpha = sample::servo_gain(spec.wall_contact, w.dt);

  auto rest = [&](const char* what, std::shared_ptr<sample::EquilibriumState> st) {
    sample::EquilibriumCriterion c;
    c.stress_tolerance = spec.stress_tolerance;
    c.unbalanced_tolerance = spec.unbalanced_tolerance;
    c.check_every = 200;
    c.max_time = spec.max_rest_time;
    c.label = fmt::format("oedometer test '{}', {}", spec.name, what);
    c.hint = "raise max_rest_time or loosen the tolerances";
    return sample::equilibrium_stage(c, st);
  };
  auto rest0 = std::make_shared<sample::EquilibriumState>();
  auto rest1 = std::make_shared<sample::EquilibriumState>();
  StageHooks first = rest("rest at the start, friction on", rest0);
  StageHooks last = rest("rest at the end", rest1);

  // --- the path: the plate's target moves along the nodes at the stress rate
  std::vector<double> node_t = {0.0};
  for (std::size_t k = 1; k < spec.path.size(); ++k)
    node_t.push_back(node_t.back() + std::abs(spec.path[k] - spec.path[k - 1]) / spec.stress_rate);
  auto target_at = [&](double t, int& leg) {
    leg = 0;
    while (std::size_t(leg) + 2 < node_t.size() && t > node_t[std::size_t(leg) + 1]) ++leg;
    const std::size_t k = std::size_t(leg);
    const double u = std::clamp((t - node_t[k]) / (node_t[k + 1] - node_t[k]), 0.0, 1.0);
    return spec.path[k] + u * (spec.path[k + 1] - spec.path[k]);
  };
  const double dt_row = spec.record_every / spec.stress_rate;
  double t_start = 0, H0 = 0, syy_max = 0, t_prev = 0, h_prev = 0, acc_h = 0, acc_v = 0, next_row = 0;
  long long acc_n = 0;
  bool path_done = false;
  StageHooks path;
  path.on_start = [&](World& ww) {
    res.initial = rest_state(ww, ww.t - rest0->t_start, rest0->unbalanced);
    const measure::Box b = cell_of(ww.walls);
    res.width = width_of(b);
    res.height0 = H0 = h_prev = height_of(b);
    t_start = t_prev = ww.t;
    syy_max = res.initial.syy;
    next_row = 0;
  };
  // Wall loads every 10 steps (the steps between observations run fused); the rows every
  // record_every of target stress.
  path.observe_every = 10;
  path.observe = [&](const World& ww) {
    double h = 0, v = 0;
    wall_stresses(ww.walls, h, v);
    acc_h += h;
    acc_v += v;
    ++acc_n;
    const double t = ww.t - t_start;
    if (t + 0.5 * ww.dt < next_row) return;
    next_row += dt_row;
    Row r{};
    r.t = t;
    r.target = target_at(t, r.leg);
    r.loading = spec.path[std::size_t(r.leg) + 1] > spec.path[std::size_t(r.leg)];
    const std::vector<ContactRecord> cs = ww.contact_records(true);
    const Mat2 sig = love_weber(cs, ww.walls);
    r.sxx = sig(0, 0);
    r.syy = sig(1, 1);
    r.sxy = sig(0, 1);
    r.k0 = r.sxx / r.syy;
    r.wall_h = acc_h / double(acc_n);
    r.wall_v = acc_v / double(acc_n);
    acc_h = acc_v = 0;
    acc_n = 0;
    r.k0_wall = r.wall_h / r.wall_v;
    syy_max = std::max(syy_max, r.syy);
    r.ocr = syy_max / r.syy;
    const Mat2 phi = measure::fabric_tensor(cs);
    r.phi_xx = phi(0, 0);
    r.phi_yy = phi(1, 1);
    r.phi_xy = phi(0, 1);
    r.anisotropy = measure::anisotropy_ratio(phi);
    r.n_0_10 = double(measure::count_in_band(cs, 0, 10));
    r.n_80_90 = double(measure::count_in_band(cs, 80, 90));
    std::size_t nc = 0, ns = 0;
    for (const auto& c : cs)
      if (!c.is_wall()) { ++nc; ns += c.slipping; }
    r.contacts = double(nc);
    r.coordination = 2.0 * double(nc) / double(ww.n_grains());
    r.sliding_fraction = nc ? double(ns) / double(nc) : 0.0;
    const measure::Box b = cell_of(ww.walls);
    const double h_now = height_of(b);
    r.porosity = measure::porosity(ww.g, b);
    r.eps_v = (H0 - h_now) / H0;
    const double rate = ww.t > t_prev ? std::abs(h_now - h_prev) / (ww.t - t_prev) / h_now : 0.0;
    r.inertial_number = rate * res.d_mean * std::sqrt(rc.density / std::max(r.syy, 1.0));
    t_prev = ww.t;
    h_prev = h_now;
    r.kinetic_energy = ww.kinetic_energy();
    res.rows.push_back(r);
    // a status line every 40 rows (20-40 kPa of path)
    if (progress && res.rows.size() % 40 == 0)
      progress(fmt::format("{}: leg {}, target {:.1f} kPa, sigma_v {:.1f} kPa, K0 {:.3f}, F {:.3f}, {:.1f} s", spec.name, r.leg,
                           r.target / 1e3, r.syy / 1e3, r.k0, r.anisotropy,
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count()));
  };
  path.done = [&]() {
    const double t = w.t - t_start;
    int leg = 0;
    w.walls[wall_top].servo.target_stress = target_at(t, leg);
    if (t >= node_t.back()) path_done = true;
    return path_done;
  };
  study::run_stages(sim, {first, path, last}, fmt::format("oedometer test '{}'", spec.name));
  res.final = rest_state(w, w.t - rest1->t_start, rest1->unbalanced);
  res.steps = w.step;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return res;
}

}  // namespace dem2d::oedometer
