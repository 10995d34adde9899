#include "sample/isotropic_compression.hpp"
#include "scene/single_group_scene.hpp"

#include "contact/contact_param_table.hpp"
#include "measure/packing.hpp"
#include "sample/placement.hpp"
#include "sample/voivret_psd.hpp"
#include "walls/wall_motion.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include "sample/equilibrium_stage.hpp"
#include "run/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <limits>
#include <optional>

namespace dem2d::sample {

ContactParams compression_contact() {
  ContactParams c;
  c.normal = {1.2e7, 41.38};                 // Table 3.3
  c.tangential = {9.6e6, 33.10, 0.0, 0.0};   // Table 3.3 with mu = 0 (thesis 3.7)
  c.rolling = {0.0, 0.5};                    // no rolling law is used in the compression
  return c;
}

const char* box_wall_name(int k) {
  static const char* names[4] = {"left", "right", "bottom", "top"};
  return (k >= 0 && k < 4) ? names[k] : "?";
}

namespace {

// Grid cells are dmax (1 + gap) wide (sample/placement.hpp); the default gap of the placer.
constexpr double grid_gap = 0.05;
// Solid fraction of the random initial box when the recipe leaves it at 0: random sequential
// placement of this size span jams near 0.5 and slows down well before (placement.hpp).
constexpr double random_initial_fraction = 0.35;
// The equilibrium criterion is evaluated every this many steps ("every few hundred").
constexpr long long check_every = 200;

void need(bool ok, const char* key, double v, const char* expected) {
  if (!ok) throw InputError(fmt::format("recipe: {} = {}; expected {}", key, v, expected));
}

struct Layout {
  std::vector<double> x, y, r, d;
  double w0 = 0, h0 = 0;
};

// Sizes for the sample's area, placed in an initial box of the sample's aspect ratio.
Layout lay_out(const Recipe& rc) {
  const VoivretPsd psd{rc.dmin, rc.dmax, rc.a, rc.b};
  const std::vector<double> d =
      draw_diameters(psd, rc.target_solid_fraction * rc.width * rc.height, rc.seed);
  if (d.empty())
    throw InputError(fmt::format("recipe: a box of {} x {} m holds no grain of d in [{}, {}] m",
                                 rc.width, rc.height, rc.dmin, rc.dmax));
  double solid = 0;
  for (double v : d) solid += 0.25 * pi * v * v;
  const double aspect = rc.width / rc.height;
  // A stream of its own for the placement: mt19937 seeded with the same number would reuse
  // the numbers that drew the sizes.
  const unsigned long place_seed = rc.seed ^ 0x9E3779B9UL;
  Placed p;
  Layout L;
  if (rc.placement == "grid" && !(rc.initial_solid_fraction > 0)) {
    // The box the hexagonal grid needs: ncol cells per row (a width of ncol + 1/2 cells holds
    // ncol in the shifted rows too), as many rows as it takes, aspect ratio kept.
    const double cell = rc.dmax * (1.0 + grid_gap), pitch = cell * std::sqrt(3.0) / 2.0;
    const double n = double(d.size());
    const double w_est = std::sqrt(n * cell * pitch * aspect);
    const long long ncol = std::max(1LL, (long long)std::llround(w_est / cell - 0.5));
    const long long rows = (long long)std::ceil(n / double(ncol));
    L.w0 = (double(ncol) + 0.5) * cell;
    L.h0 = (cell + double(rows - 1) * pitch) * (1.0 + 1e-9);  // slack for the placer's round-off
    p = place_on_grid(d, 0.0, L.w0, 0.0, L.h0, Lattice::hexagonal, grid_gap, place_seed);
  } else {
    const double phi0 = rc.initial_solid_fraction > 0 ? rc.initial_solid_fraction : random_initial_fraction;
    const double area0 = solid / phi0;
    L.w0 = std::sqrt(area0 * aspect);
    L.h0 = area0 / L.w0;
    if (rc.placement == "grid")
      p = place_on_grid(d, 0.0, L.w0, 0.0, L.h0, Lattice::hexagonal, grid_gap, place_seed);
    else
      p = place_random(d, 0.0, L.w0, 0.0, L.h0, place_seed);
  }
  // Grains in bands of one dmax, left to right: neighbours in space are neighbours in memory.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto band = [&](std::size_t k) { return (long long)std::floor(p.y[k] / rc.dmax); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const long long bi = band(i), bj = band(j);
    return bi != bj ? bi < bj : p.x[i] < p.x[j];
  });
  for (std::size_t k : order) {
    L.x.push_back(p.x[k]);
    L.y.push_back(p.y[k]);
    L.r.push_back(p.r[k]);
    L.d.push_back(d[k]);
  }
  return L;
}

Scene make_scene(const Recipe& rc, const Layout& L, double v_side, double v_cap) {
  Grains g;  // the layout at rest
  g.resize(L.x.size());
  g.x = L.x;
  g.y = L.y;
  g.r = L.r;
  // thesis 3.7: without gravity, mu = 0 (rc.contact) for a dense sample
  Scene s = single_group_scene({"(isotropic compression)", "isotropic compression", "grain", rc.density, rc.contact,
                                TangentialLawKind::visco_elastic, RollingLawKind::none},
                               g);
  // Segments reach 3 dmax past each corner, so the corners stay closed while the walls move
  // in by up to that much beyond the other walls' ends (they move in by far less: the side
  // walls' ends stay outside the top and bottom walls and vice versa).
  const double e = 3.0 * rc.dmax;
  s.walls.push_back(box_wall_spec(wall_left, {0.0, -e}, {0.0, L.h0 + e}, rc, v_side));
  s.walls.push_back(box_wall_spec(wall_right, {L.w0, -e}, {L.w0, L.h0 + e}, rc, v_side));
  s.walls.push_back(box_wall_spec(wall_bottom, {-e, 0.0}, {L.w0 + e, 0.0}, rc, v_cap));
  s.walls.push_back(box_wall_spec(wall_top, {-e, L.h0}, {L.w0 + e, L.h0}, rc, v_cap));
  s.time_step.eps = rc.eps;
  s.max_overlap_fraction = 0.5;
  return s;
}


measure::Box inner_box(const std::vector<Wall>& w) {
  return {w[wall_left].a.x(), w[wall_right].a.x(), w[wall_bottom].a.y(), w[wall_top].a.y()};
}

}  // namespace

double servo_gain(const ContactParams& c, double dt) {
  const double beta = c.normal.nu_n / (c.normal.kn * dt);
  return 0.5 / (1.0 + beta);
}

WallSpec box_servo_wall(int k, const Vec2& a, const Vec2& b, const ContactParams& contact, double target_stress,
                        double max_speed, double alpha) {
  static const Vec2 inward[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  WallSpec w;
  w.name = box_wall_name(k);
  w.a = a;
  w.b = b;
  w.contact = contact;
  w.motion = WallMotionKind::servo;
  w.servo.target_stress = target_stress;
  w.servo.direction = inward[k];
  w.servo.alpha = alpha;
  w.servo.max_speed = max_speed;
  // The loaded length of a side wall is the height of the box, of the bottom and top walls
  // its width (the segments themselves are longer: they overlap at the corners).
  if (k == wall_left || k == wall_right) w.servo.between = {"bottom", "top"};
  else w.servo.between = {"left", "right"};
  return w;
}

WallSpec box_wall_spec(int k, const Vec2& a, const Vec2& b, const Recipe& r, double max_speed,
                       double alpha) {
  return box_servo_wall(k, a, b, r.contact, r.pressure, max_speed, alpha);
}

void validate(const Recipe& r) {
  need(r.width > 0 && std::isfinite(r.width), "width", r.width, "> 0 m");
  need(r.height > 0 && std::isfinite(r.height), "height", r.height, "> 0 m");
  VoivretPsd{r.dmin, r.dmax, r.a, r.b}.validate();
  need(std::min(r.width, r.height) >= 3 * r.dmax, "width and height (the smaller)",
       std::min(r.width, r.height), "at least 3 dmax (a box a few grains across)");
  need(r.pressure > 0 && std::isfinite(r.pressure), "pressure", r.pressure, "> 0 Pa");
  if (r.placement != "grid" && r.placement != "random")
    throw InputError(fmt::format("recipe: placement = '{}'; expected 'grid' or 'random'", r.placement));
  need(r.initial_solid_fraction >= 0 && r.initial_solid_fraction < r.target_solid_fraction,
       "initial_solid_fraction", r.initial_solid_fraction,
       "0 (derived from the placement) or a value below target_solid_fraction");
  need(r.target_solid_fraction > 0 && r.target_solid_fraction < 0.9069, "target_solid_fraction",
       r.target_solid_fraction, "in (0, 0.9069) (0.9069: hexagonal packing of equal disks)");
  need(r.density > 0 && std::isfinite(r.density), "density", r.density, "> 0 kg/m^3");
  need(r.eps > 0 && std::isfinite(r.eps), "eps", r.eps, "> 0 (dt = eps sqrt(m_min/kn))");
  need(r.unbalanced_tolerance > 0, "unbalanced_tolerance", r.unbalanced_tolerance, "> 0");
  need(r.stress_tolerance > 0, "stress_tolerance", r.stress_tolerance, "> 0 (relative)");
  need(r.max_time > 0 && std::isfinite(r.max_time), "max_time", r.max_time, "> 0 s");
  need(r.inertial_number > 0 && std::isfinite(r.inertial_number), "inertial_number",
       r.inertial_number, "> 0 (1e-3: quasi-static)");
  // the contact values: their rows' ranges and their groups' rules, as for a scene's material
  validate_contact(r.contact, "recipe");
}

Prepared compress_isotropic(const Recipe& rc, bool progress, const ScenePatchPtr& patch) {
  validate(rc);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const Layout L = lay_out(rc);

  // Wall speed cap from the inertial number I = eps_dot d sqrt(rho / p) (GDR MiDi 2004), with
  // eps_dot the vertical strain rate of the box: top and bottom move at eps_dot H0 / 2. The
  // side walls' cap is scaled so that, moving at their caps, both pairs reach the asked size
  // together (the grid's whole rows make the initial aspect ratio differ from the asked one).
  const double d_mean = 0.5 * (rc.dmin + rc.dmax);
  const double eps_dot = rc.inertial_number / (d_mean * std::sqrt(rc.density / rc.pressure));
  const double v_cap = 0.5 * eps_dot * L.h0;
  double v_side = 0.5 * eps_dot * L.w0;
  if (L.h0 > rc.height && L.w0 > rc.width) v_side = v_cap * (L.w0 - rc.width) / (L.h0 - rc.height);
  Scene scene = make_scene(rc, L, v_side, v_cap);
  scene.stages = {StageSpec{"compression", {}, {}}};  // ends by the equilibrium test only
  RunOptions ro;
  ro.quiet = true;
  ro.write_file = false;
  ro.patch = patch;
  Simulation sim(std::move(scene), ro);
  World& w = sim.world();
  const double alpha = servo_gain(rc.contact, w.dt);  // dt is known once the world is built
  for (auto& wl : w.walls) wl.servo.alpha = alpha;
  if (progress)
    fmt::print(stderr, "prepare: {} grains in a {:.4g} x {:.4g} mm box, dt = {:.4g} s, wall speed caps {:.3g} (top, bottom) and {:.3g} m/s (sides), servo gain {:.3g}\n",
               w.n_grains(), L.w0 * 1e3, L.h0 * 1e3, w.dt, v_cap, v_side, alpha);

  EquilibriumCriterion crit;
  crit.stress_tolerance = rc.stress_tolerance;
  crit.unbalanced_tolerance = rc.unbalanced_tolerance;
  crit.check_every = check_every;
  crit.max_time = rc.max_time;
  crit.label = "prepare";
  crit.hint = "raise max_time, or loosen the tolerances in the recipe";
  crit.keep_state = true;
  auto state = std::make_shared<EquilibriumState>();
  auto last_print = t0;
  auto show = [&](const World& ww, const EquilibriumState& es) {
    if (!progress || (ww.step & 1023) != 0) return;
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - last_print).count() <= 2.0) return;
    last_print = now;
    const auto b = inner_box(ww.walls);
    // The unbalanced ratio is only evaluated once the walls carry the target.
    const std::string ub = std::isfinite(es.unbalanced) ? fmt::format("{:.2e}", es.unbalanced) : "-";
    fmt::print(stderr, "\r  t = {:.4f} s  step {}  box {:.2f} x {:.2f} mm  wall stress {:.3g}/{:.3g}/{:.3g}/{:.3g} kPa"
                       "  unbalanced {}   ",
               ww.t, ww.step, (b.xmax - b.xmin) * 1e3, (b.ymax - b.ymin) * 1e3, es.stress[0] / 1e3,
               es.stress[1] / 1e3, es.stress[2] / 1e3, es.stress[3] / 1e3, ub);
  };
  sim.set_stage_hooks({equilibrium_stage(crit, state, show)});
  try {
    sim.run();
  } catch (const InstabilityError& e) {
    throw InstabilityError(fmt::format("prepare: {}; lower eps (now {}) or inertial_number (now {})", e.what(), rc.eps,
                                       rc.inertial_number),
                           e.step, e.grain);
  }
  const double last_unbalanced = state->unbalanced;
  const std::vector<double> last_stress = state->stress;

  const World& fw = *state->state;
  Prepared p;
  p.recipe = rc;
  p.grains = fw.g;
  p.walls = fw.walls;
  p.contacts = fw.contact_records(true);
  p.diameters = L.d;
  const measure::Box box = inner_box(fw.walls);
  p.porosity = measure::porosity(fw.g, box);
  p.void_ratio = measure::void_ratio(p.porosity);
  const measure::Coordination z = measure::coordination(p.contacts, fw.n_grains());
  p.coordination = z.z;
  p.coordination_mech = z.z_mechanical;
  p.rattlers = z.n_rattlers;
  p.ks_distance = ks_distance_area(VoivretPsd{rc.dmin, rc.dmax, rc.a, rc.b}, L.d);
  p.sim_time = fw.t;
  p.steps = fw.step;
  p.dt = fw.dt;
  p.unbalanced = last_unbalanced;
  p.wall_stress = last_stress;
  p.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  if (progress) fmt::print(stderr, "\n");
  return p;
}

std::string summary(const Prepared& p) {
  const Recipe& r = p.recipe;
  const measure::Box b = inner_box(p.walls);
  std::string s;
  s += fmt::format("sample: {} grains, d in [{:.4g}, {:.4g}] mm (Voivret a = {}, b = {}; KS distance {:.4f}), "
                   "placement {}, seed {}\n",
                   p.grains.size(), r.dmin * 1e3, r.dmax * 1e3, r.a, r.b, p.ks_distance, r.placement, r.seed);
  s += fmt::format("box: {:.3f} x {:.3f} mm (asked {:.4g} x {:.4g} mm)\n", (b.xmax - b.xmin) * 1e3,
                   (b.ymax - b.ymin) * 1e3, r.width * 1e3, r.height * 1e3);
  if (p.wall_stress.size() == 4)
    s += fmt::format("wall stresses: left {:.4f}, right {:.4f}, bottom {:.4f}, top {:.4f} kPa (target {:.4g} kPa "
                     "within {:.3g} %)\n",
                     p.wall_stress[0] / 1e3, p.wall_stress[1] / 1e3, p.wall_stress[2] / 1e3,
                     p.wall_stress[3] / 1e3, r.pressure / 1e3, 100 * r.stress_tolerance);
  s += fmt::format("porosity n = {:.4f}, void ratio e = {:.4f}, solid fraction {:.4f}\n", p.porosity,
                   p.void_ratio, 1 - p.porosity);
  s += fmt::format("coordination Z = {:.3f} (all grains), {:.3f} without the {} rattlers (< 2 contacts)\n",
                   p.coordination, p.coordination_mech, p.rattlers);
  s += fmt::format("unbalanced force ratio {:.3g} (tolerance {})\n", p.unbalanced, r.unbalanced_tolerance);
  s += fmt::format("simulated {:.4f} s in {} steps (dt = {:.4g} s), wall time {:.1f} s\n", p.sim_time, p.steps,
                   p.dt, p.wall_s);
  return s;
}

}  // namespace dem2d::sample
