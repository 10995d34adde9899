#include "validation/biaxial/biaxial_test.hpp"
#include "scene/single_group_scene.hpp"

#include "contact/rolling_shifted_normal.hpp"
#include "measure/packing.hpp"
#include "measure/stress_tensor.hpp"
#include "walls/wall_motion.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include "sample/equilibrium_stage.hpp"
#include "validation/study/stage_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace dem2d::biaxial {

const std::vector<std::string>& row_columns() {
  static const std::vector<std::string> c = {
      "t", "target3", "eps_a", "eps_v", "eps_l", "sigma1", "sigma3", "q", "p", "lw_s1", "lw_s2", "lw_angle",
      "porosity", "coordination", "sliding_fraction", "inertial_number", "kinetic_energy",
      "rotational_energy", "overlap_ratio", "rolling_lever", "rolling_mob_median", "rolling_at_cap",
      "friction_mob_median"};
  return c;
}

std::vector<double> row_values(const Row& r) {
  return {r.t, r.target3, r.eps_a, r.eps_v, r.eps_l, r.sigma1, r.sigma3, r.q, r.p, r.lw_s1, r.lw_s2,
          r.lw_angle, r.porosity, r.coordination, r.sliding_fraction, r.inertial_number,
          r.kinetic_energy, r.rotational_energy, r.overlap_ratio, r.rolling_lever, r.rolling_mob_median,
          r.rolling_at_cap, r.friction_mob_median};
}

namespace {

using sample::wall_bottom;
using sample::wall_left;
using sample::wall_right;
using sample::wall_top;

// The equilibrium criterion is evaluated every this many steps, as in the preparation.
constexpr long long check_every = 200;

struct BoxGeom {
  double xl, xr, yb, yt;
  double w() const { return xr - xl; }
  double h() const { return yt - yb; }
};

BoxGeom box_of(const std::vector<Wall>& w) {
  return {w[wall_left].a.x(), w[wall_right].a.x(), w[wall_bottom].a.y(), w[wall_top].a.y()};
}

// A servo wall at sigma_3 (the alpha is set once dt is known, below).
WallSpec servo_wall(int k, const Vec2& a, const Vec2& b, const TestSpec& s, double cap) {
  ContactParams c = s.wall_contact;
  if (s.rough_platens && (k == wall_bottom || k == wall_top)) c.tangential = s.grain_contact.tangential;
  return sample::box_servo_wall(k, a, b, c, s.sigma3, cap);
}

// |M_i| / (lambda Fn) of every loaded grain-grain contact (lambda of eq. 4.6 with the lever
// the model uses: the harmonic mean radius, or grain i's own).
std::vector<double> rolling_mobilisation(const World& w, const std::vector<ContactRecord>& cs, double psi) {
  std::vector<double> out;
  for (const auto& c : cs) {
    if (c.is_wall() || c.fn <= 0) continue;
    const double ri = w.g.r[std::size_t(c.i)], rj = w.g.r[std::size_t(c.j)];
    const double r = w.rolling_lever == RollingLeverKind::own ? ri : 2.0 * ri * rj / (ri + rj);
    const double cap = shifted_normal_lever(psi, r, c.delta) * c.fn;
    if (cap > 0) out.push_back(std::fabs(c.torque) / cap);
  }
  return out;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(m), v.end());
  return v[m];
}


Snapshot take_snapshot(const World& w, double eps_a, double q) {
  Snapshot s;
  s.eps_a = eps_a;
  s.q = q;
  s.x = w.g.x;
  s.y = w.g.y;
  s.r = w.g.r;
  s.rot_accum = w.g.rot_accum;
  if (w.has_rolling()) s.rolling_mob = rolling_mobilisation(w, w.contact_records(false), w.pair_params[0].rolling.psi);
  const BoxGeom b = box_of(w.walls);
  s.xmin = b.xl; s.xmax = b.xr; s.ymin = b.yb; s.ymax = b.yt;
  return s;
}

void validate(const TestSpec& s, const sample::Prepared& p) {
  auto need = [&](bool ok, const char* what, double v, const char* expected) {
    if (!ok) throw InputError(fmt::format("biaxial test '{}': {} = {}; expected {}", s.name, what, v, expected));
  };
  need(s.sigma3 > 0, "sigma3", s.sigma3, "> 0 Pa");
  need(s.strain_rate > 0, "strain_rate", s.strain_rate, "> 0 1/s");
  need(s.max_axial_strain > 0 && s.max_axial_strain < 0.5, "max_axial_strain", s.max_axial_strain, "in (0, 0.5)");
  need(s.eps > 0, "eps", s.eps, "> 0");
  need(s.record_every > 0 && s.record_every < s.max_axial_strain, "record_every", s.record_every,
       "in (0, max_axial_strain)");
  if (s.path == StressPath::lateral_unloading) {
    need(s.unloading_rate > 0 && std::isfinite(s.unloading_rate), "unloading_rate", s.unloading_rate, "> 0 1/s");
    need(s.lateral_floor >= 0 && s.lateral_floor < 1, "lateral_floor", s.lateral_floor, "in [0, 1)");
    need(s.max_lateral_strain > 0 && s.max_lateral_strain < 0.5, "max_lateral_strain", s.max_lateral_strain,
         "in (0, 0.5)");
  }
  need(p.walls.size() == 4, "number of sample walls", double(p.walls.size()), "4 (left, right, bottom, top)");
  need(p.grains.size() > 0, "number of grains", 0.0, "> 0");
}

}  // namespace

TestResult run_test(const sample::Prepared& smp, const TestSpec& spec, const ScenePatchPtr& patch,
                    const Progress& progress) {
  validate(spec, smp);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const sample::Recipe& rc = smp.recipe;
  TestResult res;
  res.spec = spec;
  res.grains = smp.grains.size();
  res.density = rc.density;
  // Inertial number with the mean of the size range, as the preparation defines it.
  res.d_mean = 0.5 * (rc.dmin + rc.dmax);

  // --- scene: the prepared grains, Table 3.3 friction, four servo walls at sigma_3
  // Table 3.3 with g = 0, stick-slip and shifted-normal rolling resistance
  Scene s = single_group_scene({"(biaxial " + spec.name + ")", "biaxial compression " + spec.name, "sand", rc.density,
                                spec.grain_contact, TangentialLawKind::stick_slip, spec.rolling, spec.lever},
                               smp.grains);
  const BoxGeom b0 = box_of(smp.walls);
  // Lateral walls reach 3 dmax past the platens (which only move inwards); the platens reach
  // one sample width past the lateral walls, which move out as the sample bulges and dilates
  // (by well under a width at 20 % axial strain), so the corners stay closed.
  const double e = 3.0 * rc.dmax, ew = b0.w();
  const double eps_dot_c =
      spec.consolidation_inertial_number / (res.d_mean * std::sqrt(rc.density / spec.sigma3));
  const double cap_side = 0.5 * eps_dot_c * b0.w(), cap_cap = 0.5 * eps_dot_c * b0.h();
  s.walls.push_back(servo_wall(wall_left, {b0.xl, b0.yb - e}, {b0.xl, b0.yt + e}, spec, cap_side));
  s.walls.push_back(servo_wall(wall_right, {b0.xr, b0.yb - e}, {b0.xr, b0.yt + e}, spec, cap_side));
  s.walls.push_back(servo_wall(wall_bottom, {b0.xl - ew, b0.yb}, {b0.xr + ew, b0.yb}, spec, cap_cap));
  s.walls.push_back(servo_wall(wall_top, {b0.xl - ew, b0.yt}, {b0.xr + ew, b0.yt}, spec, cap_cap));
  s.time_step.eps = spec.eps;
  s.max_overlap_fraction = 0.5;
  s.own_keys = spec.own_keys;

  s.stages = {StageSpec{"consolidation", {}, {}}, StageSpec{"shearing", {}, {}}};  // both end by their hooks
  Simulation sim = study::in_memory_simulation(std::move(s), patch);
  World& w = sim.world();
  res.dt = w.dt;
  // The diagnostics divide by the caps of the parameters that ran (after any reading or
  // --set), not by the spec's: one material, so pair 0 is grain on grain.
  const double ran_psi = w.pair_params[0].rolling.psi;
  const double ran_mu_s = w.pair_params[0].tangential.mu_s;
  res.ran_psi = ran_psi;
  res.ran_rolling = w.rolling;
  res.dt_critical = sim.build_report().time_step.dt_critical;
  // Servo gain that stays stable with the contact dashpots (sample::servo_gain).
  const double alpha = sample::servo_gain(spec.wall_contact, w.dt);
  for (auto& wl : w.walls) wl.servo.alpha = alpha;

  auto last_print = clock::now();
  auto say = [&](const std::string& msg) {
    if (!progress) return;
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - last_print).count() < 5.0) return;
    last_print = now;
    progress(msg);
  };

  // --- 1. consolidation to sigma_3 with friction on (the sample was compressed with mu = 0)
  sample::EquilibriumCriterion crit;
  crit.stress_tolerance = spec.stress_tolerance;
  crit.unbalanced_tolerance = w.rolling == RollingLawKind::shifted_normal_literal
                                  ? std::max(spec.unbalanced_tolerance, literal_unbalanced_tolerance)
                                  : spec.unbalanced_tolerance;
  res.consolidation.unbalanced_tolerance = crit.unbalanced_tolerance;
  crit.check_every = check_every;
  crit.max_time = spec.max_consolidation_time;
  crit.max_time_key = "max_consolidation_time";
  crit.label = fmt::format("biaxial test '{}' at sigma_3 = {} kPa", spec.name, spec.sigma3 / 1e3);
  crit.hint = "raise max_consolidation_time or loosen the tolerances";
  auto eq = std::make_shared<sample::EquilibriumState>();
  StageHooks consolidate = sample::equilibrium_stage(crit, eq, [&](const World& ww, const sample::EquilibriumState& e) {
    say(fmt::format("{}: consolidating, t = {:.4f} s, walls {:.1f}/{:.1f}/{:.1f}/{:.1f} kPa, unbalanced {:.2e}",
                    spec.name, ww.t, e.stress[0] / 1e3, e.stress[1] / 1e3, e.stress[2] / 1e3, e.stress[3] / 1e3,
                    e.unbalanced));
  });

  // --- 2. shearing. CBCT: platens at +-v/2, lateral walls keep sigma_3. BUCT: platens keep
  // sigma_0, the lateral target falls.
  const bool unloading = spec.path == StressPath::lateral_unloading;
  auto lateral_target = [&](double t) {
    return unloading ? spec.sigma3 * std::max(spec.lateral_floor, 1.0 - spec.unloading_rate * t) : spec.sigma3;
  };
  double H0 = 0, W0 = 0, A0 = 0, t_start = 0, t_prev_row = 0, ea_prev = 0, el_prev = 0;
  long long step_start = 0, per_row = 1, per_snap = 0;
  double acc_s1 = 0, acc_s3 = 0;
  long long acc_n = 0;
  double q_best = -std::numeric_limits<double>::infinity();
  bool done = false;
  StageHooks shear;
  shear.on_start = [&](World& ww) {
    Consolidation& c = res.consolidation;
    c.sim_time = ww.t;
    c.steps = ww.step;
    c.unbalanced = eq->unbalanced;
    for (int k = 0; k < 4; ++k) c.sigma_walls[k] = eq->stress[std::size_t(k)];
    const BoxGeom bs = box_of(ww.walls);
    c.width = bs.w();
    c.height = bs.h();
    c.porosity = measure::porosity(ww.g, {bs.xl, bs.xr, bs.yb, bs.yt});
    c.coordination = measure::coordination(ww.contact_records(false), ww.n_grains()).z;
    H0 = bs.h();
    W0 = bs.w();
    A0 = H0 * W0;
    const double v = spec.strain_rate * H0;
    if (!unloading) {
      ww.walls[wall_bottom].motion = WallMotionKind::translate;
      ww.walls[wall_bottom].pieces = {VelocityPiece{0.0, Vec2(0.0, 0.5 * v)}};
      ww.walls[wall_top].motion = WallMotionKind::translate;
      ww.walls[wall_top].pieces = {VelocityPiece{0.0, Vec2(0.0, -0.5 * v)}};
      // The lateral walls need about eps_dot W0 / 2 (more while the sample dilates); the cap
      // only bounds them if they lose their contacts.
      for (int k : {wall_left, wall_right}) ww.walls[k].servo.max_speed = v;
    } else {
      // BUCT: the platens stay servo-controlled at sigma_0 (delta sigma_1 = 0), free to follow
      // the height the sample takes (the cap only bounds them if they lose their contacts);
      // the lateral walls follow a falling target, at most at eps_dot W0 / 2 each, so that
      // past failure, when the sample can no longer hold the target, the test goes on at
      // that lateral strain rate instead of collapsing: the loading becomes strain-controlled
      // and shows any softening.
      for (int k : {wall_bottom, wall_top}) ww.walls[k].servo.max_speed = v;
      for (int k : {wall_left, wall_right}) ww.walls[k].servo.max_speed = 0.5 * spec.strain_rate * W0;
    }
    std::fill(ww.g.rot_accum.begin(), ww.g.rot_accum.end(), 0.0);  // Fig. 3.18: rotation during shear
    t_start = ww.t;
    step_start = ww.step;
    per_row = std::max(1LL, (long long)std::llround(spec.record_every / (spec.strain_rate * ww.dt)));
    per_snap = spec.snapshot_every > 0
                   ? std::max(1LL, (long long)std::llround(spec.snapshot_every / spec.strain_rate / ww.dt))
                   : 0;
  };
  shear.observe = [&](const World& ww) {
    const BoxGeom b = box_of(ww.walls);
    const auto& wl = ww.walls;
    // loads the grains put on the walls: top pushed up (+y), bottom down, right +x, left -x
    acc_s1 += 0.5 * (wl[wall_top].force.y() - wl[wall_bottom].force.y()) / b.w();
    acc_s3 += 0.5 * (wl[wall_right].force.x() - wl[wall_left].force.x()) / b.h();
    ++acc_n;
    const long long k = ww.step - step_start;
    if (k == 0 || k % per_row != 0) {
      if (per_snap && k > 0 && k % per_snap == 0)
        res.extra.push_back(take_snapshot(ww, (H0 - b.h()) / H0, std::nan("")));
      return;
    }
    Row r{};
    r.t = ww.t - t_start;
    r.target3 = lateral_target(r.t);
    r.eps_a = (H0 - b.h()) / H0;
    r.eps_v = (b.h() * b.w() - A0) / A0;
    r.eps_l = (b.w() - W0) / W0;
    r.sigma1 = acc_s1 / double(acc_n);
    r.sigma3 = acc_s3 / double(acc_n);
    acc_s1 = acc_s3 = 0;
    acc_n = 0;
    r.q = r.sigma1 - r.sigma3;
    r.p = 0.5 * (r.sigma1 + r.sigma3);
    const std::vector<ContactRecord> cs = ww.contact_records(true);
    const measure::Box box{b.xl, b.xr, b.yb, b.yt};
    // rolling torques make the average stress non-symmetric: take its symmetric part
    const measure::StressInvariants inv =
        measure::invariants(measure::average_stress(cs, box.area(), true, true));
    r.lw_s1 = inv.s1;
    r.lw_s2 = inv.s2;
    r.lw_angle = inv.angle_deg;
    r.porosity = measure::porosity(ww.g, box);
    std::size_t nc = 0, ns = 0;
    double ov = 0, lev = 0;
    for (const auto& c : cs)
      if (!c.is_wall()) {
        ++nc;
        ns += c.slipping;
        const double ri = ww.g.r[std::size_t(c.i)], rj = ww.g.r[std::size_t(c.j)];
        const double rh = 2.0 * ri * rj / (ri + rj);  // the lever radius of eq. 4.6 (contact law)
        ov += c.delta / rh;
        lev += shifted_normal_lever(ran_psi, rh, c.delta) / rh;
      }
    {
      const std::vector<double> mob = rolling_mobilisation(ww, cs, ran_psi);
      std::size_t at = 0;
      for (double m : mob) at += m >= 0.999;
      r.rolling_mob_median = median_of(mob);
      r.rolling_at_cap = mob.empty() ? 0.0 : double(at) / double(mob.size());
      std::vector<double> fr;
      for (const auto& c : cs)
        if (!c.is_wall() && c.fn > 0) fr.push_back(std::fabs(c.ft) / (ran_mu_s * c.fn));
      r.friction_mob_median = median_of(fr);
    }
    r.overlap_ratio = nc ? ov / double(nc) : 0.0;
    r.rolling_lever = nc ? lev / double(nc) : 0.0;
    r.coordination = 2.0 * double(nc) / double(ww.n_grains());
    r.sliding_fraction = nc ? double(ns) / double(nc) : 0.0;
    double rate = spec.strain_rate;
    if (unloading) {
      const double dtr = r.t - t_prev_row;
      rate = dtr > 0 ? std::max(std::abs(r.eps_a - ea_prev), std::abs(r.eps_l - el_prev)) / dtr : 0.0;
      t_prev_row = r.t;
      ea_prev = r.eps_a;
      el_prev = r.eps_l;
    }
    r.inertial_number = r.sigma3 > 0 ? rate * res.d_mean * std::sqrt(rc.density / r.sigma3) : std::nan("");
    r.kinetic_energy = ww.kinetic_energy();
    r.rotational_energy = 0;
    for (std::size_t i = 0; i < ww.n_grains(); ++i) {
      // spin at the integer step, as World::kinetic_energy takes it
      const double om = ww.g.omega[i] + 0.5 * ww.dt * ww.g.torque[i] * ww.g.inv_i[i];
      r.rotational_energy += 0.5 * ww.g.inertia[i] * om * om;
    }
    res.rows.push_back(r);
    if (r.q > q_best) {
      q_best = r.q;
      res.peak = take_snapshot(ww, r.eps_a, r.q);
    }
    if (per_snap && k % per_snap == 0) res.extra.push_back(take_snapshot(ww, r.eps_a, r.q));
    if (unloading ? r.eps_l >= spec.max_lateral_strain || r.eps_a >= spec.max_axial_strain
                  : r.eps_a >= spec.max_axial_strain) {
      done = true;
      res.end = take_snapshot(ww, r.eps_a, r.q);
    }
  };
  shear.done = [&]() {
    if (unloading) {
      const double target = lateral_target(w.t - t_start);
      for (int k : {wall_left, wall_right}) w.walls[k].servo.target_stress = target;
    }
    if (!res.rows.empty()) {
      const Row& r = res.rows.back();
      say(fmt::format("{}: eps_a = {:.4f}, eps_l = {:.4f}, q = {:.1f} kPa, sigma3 = {:.1f} kPa, eps_v = {:+.4f}, "
                      "{:.0f} steps/s",
                      spec.name, r.eps_a, r.eps_l, r.q / 1e3, r.sigma3 / 1e3, r.eps_v,
                      double(w.step) / std::chrono::duration<double>(clock::now() - t0).count()));
    }
    return done;
  };
  study::run_stages(sim, {consolidate, shear}, fmt::format("biaxial test '{}'", spec.name));
  res.shear_steps = w.step - step_start;
  res.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  return res;
}

}  // namespace dem2d::biaxial
