#include "validation/wall/wall_study.hpp"

#include "plot/gnuplot.hpp"
#include "plot/pictures.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/sample_cache.hpp"
#include "validation/study/summary_reader.hpp"
#include "validation/wall/rankine.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace dem2d::wall {

namespace {

using study::Check;
using study::Metric;
using study::no_value;
using study::Options;

// ---------------------------------------------------------------------------------------
// The plan
// ---------------------------------------------------------------------------------------

// The backfill (thesis 5.5.1-5.5.2). Full: a wall of H = 6 cm whose base is H_b = 0.5 cm above
// the floor, so the box is filled to H + H_b = 6.5 cm. The width is "large enough" for the shear
// surfaces: for a smooth wall the log-spiral passive wedge of Fig. 5.8 reduces to Rankine's plane,
// which meets the surface H tan(45 + phi/2) from the wall: 1.73 H at the thesis's phi = 30 deg,
// 1.94 H at our phi_peak = 35.5 deg (reports/biaxial); we take L = 2.5 H = 15 cm (the thesis's
// chain of 120 grains of 1 mm suggests 12 cm = 2 H, which the smoke runs showed the passive moved
// soil to fill), and the study measures where the moved soil ends. The thesis's 4500 grains and
// this box cannot both hold (our preparation packs 1.87 mm^2 per grain): we keep the geometry,
// about 5200 grains, and as many chain grains as the width holds (150). Smoke: the same grains
// in 4.5 x 2.0 cm with H_b = 2 mm (about 480 grains), so reproduce_all_smoke stays short.
sample::Recipe recipe_for(const std::string& size) {
  sample::Recipe r;  // Table 3.3 frictionless compression, Voivret a = b = 1, d in [1, 2] mm, grid
  if (size == "full") {
    r.width = 0.15;
    r.height = 0.065;
  } else {
    r.width = 0.045;
    r.height = 0.020;
  }
  r.pressure = 5e3;  // thesis 5.5.2: isotropic compression at 5 kPa without friction
  return r;
}
double base_height_for(const std::string& size) { return size == "full" ? 0.005 : 0.002; }
// The wall's speed: the thesis's 1e-4 m/s would take 30 s of simulated time (23 million steps)
// for the passive test at full size; we move it 5 times faster, at an inertial number near
// 4e-6 (quasi-static well below 1e-3), and measure the effect at half this speed.
constexpr double wall_speed = 5e-4;
// The passive test runs to S/H = 0.1: far enough past the thesis's peak (0.03-0.04) for a peak
// and a residual to show if the model has them (at 0.05 K_p was still rising).
constexpr double passive_s_max = 0.1, active_s_max = 0.01;  // S / H at the end
// The passive rate check: half the speed on the smoke sample; at full size twice the speed (a
// half-speed passive test to S/H = 0.1 would cost four times the study's passive test): if K_p
// and the residual do not move from 2v to v, the study's v is on the quasi-static side.
double passive_check_factor(bool full) { return full ? 2.0 : 0.5; }
double ramp_time_for(const std::string& size) { return size == "full" ? 0.3 : 0.15; }

// phi_peak and phi_c of the biaxial study (its summary.json beside ours, else the committed one;
// an ensemble's mean), for the Rankine references: words of the report, not metrics, because
// which report is there depends on what ran before.
struct Phi {
  double peak = thesis::phi_peak, crit = thesis::phi_c;
  std::string source = "none found: the thesis's 30 and 20 deg";
};
Phi biaxial_phi(const std::string& out) {
  Phi p;
  const auto pk = study::read_study_metric(out, "biaxial", "phi_peak");
  const auto pc = study::read_study_metric(out, "biaxial", "phi_c");
  if (!pk || !pc) return p;
  p.peak = pk->value;
  p.crit = pc->value;
  p.source = pk->source;
  return p;
}

// ---------------------------------------------------------------------------------------
// Reductions
// ---------------------------------------------------------------------------------------

struct MoveNumbers {
  double peak = no_value, peak_s = no_value;   // sigma_h peak and its S/H
  double residual = no_value;                  // mean sigma_h over the last fifth of the test
  double e_min = no_value, e_min_s = no_value, e_start = no_value, e_end = no_value;
  double end = no_value;                       // the same as residual (active: the plateau)
  double reach_s = no_value;                   // active: S/H where K first comes within 5 % of the way to its plateau
};

MoveNumbers move_numbers(const MoveResult& m, double k_rest) {
  MoveNumbers n;
  if (m.rows.empty()) return n;
  const double s_end = m.rows.back().s_over_h;
  double sum = 0;
  int cnt = 0;
  n.peak = -1;
  n.e_min = 1e300;
  for (const auto& r : m.rows) {
    if (r.sigma_h > n.peak) { n.peak = r.sigma_h; n.peak_s = r.s_over_h; }
    if (r.e < n.e_min) { n.e_min = r.e; n.e_min_s = r.s_over_h; }
    if (r.s_over_h >= 0.8 * s_end) { sum += r.sigma_h; ++cnt; }
  }
  n.residual = n.end = cnt ? sum / cnt : no_value;
  n.e_start = m.rows.front().e;
  n.e_end = m.rows.back().e;
  if (!m.spec.passive && !m.rows.empty()) {
    const double q = m.rows.front().sigma_h / m.rows.front().k;
    const double ka = n.end / q;
    for (const auto& r : m.rows)
      if (r.k <= ka + 0.05 * (k_rest - ka)) { n.reach_s = r.s_over_h; break; }
  }
  return n;
}

// The share of the strongest tenth of the grain-grain contacts whose normal is nearer the
// vertical than the horizontal (Fig. 5.14: "the widest chains are oriented vertically").
double vertical_share_of_strongest(std::vector<ContactRecord> cs) {
  cs.erase(std::remove_if(cs.begin(), cs.end(), [](const ContactRecord& c) { return c.is_wall() || !(c.fn > 0); }), cs.end());
  if (cs.empty()) return no_value;
  std::sort(cs.begin(), cs.end(), [](const ContactRecord& a, const ContactRecord& b) { return a.fn > b.fn; });
  const std::size_t n = std::max<std::size_t>(1, cs.size() / 10);
  std::size_t v = 0;
  for (std::size_t k = 0; k < n; ++k) v += std::abs(cs[k].normal.y()) > std::abs(cs[k].normal.x());
  return double(v) / double(n);
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? no_value : s / double(v.size());
}

// ---------------------------------------------------------------------------------------
// Figures
// ---------------------------------------------------------------------------------------

std::vector<plot::WallLine> wall_lines(const World& w) {
  std::vector<plot::WallLine> out;
  for (const auto& wl : w.walls) out.push_back({wl.a, wl.b});
  return out;
}

// A line of the layer profile: pressure [kPa] against the layer's mid-height above the wall base [mm].
plot::Line layer_line(const std::string& title, const Layers& l) {
  std::vector<double> x, y;
  const double dy = (l.y1 - l.y0) / n_layers;
  for (int k = 0; k < n_layers; ++k) {
    x.push_back(l.pressure[std::size_t(k)] / 1e3);
    y.push_back((k + 0.5) * dy * 1e3);
  }
  return plot::make_line(title, x, y, "linespoints pt 7");
}

struct Runs {
  LoadResult load;
  // passive_check: the passive test at passive_check_factor times the speed (the rate check)
  MoveResult passive, passive_check, active, active_half;
};

void draw(const std::string& out, const sample::Prepared& smp, const Runs& R) {
  namespace fs = std::filesystem;
  auto f = [&](const std::string& name) { return (fs::path(out) / name).string(); };
  const World& w = R.load.rest.world;
  const auto walls = wall_lines(w);
  // the grain pictures' vector twins as PDF: an SVG of a few thousand circles weighs tens of MB
  // (plot/gnuplot.hpp); the line plots keep SVG
  const plot::VectorFormat saved = plot::vector_format();
  plot::set_vector_format(plot::VectorFormat::pdf);
  const double H = R.load.height;
  plot::PictureOptions none;
  none.colour_by = "none";
  none.title = fmt::format("backfill and chain at rest, q_u = {:.1f} kPa", R.load.rest.q_u / 1e3);
  plot::plot_grains(w.g, walls, f("fig_5_9_setup.png"), none);
  plot::set_vector_format(saved);
  {
    std::vector<double> q, sh, sf, k;
    for (const auto& r : R.load.rows) { q.push_back(r.q_u / 1e3); sh.push_back(r.sigma_h / 1e3); sf.push_back(r.sigma_far / 1e3); k.push_back(r.k); }
    plot::plot_lines({plot::make_line("retaining wall", q, sh), plot::make_line("far wall", q, sf),
                      plot::make_line("K = 0.5", {0, q.empty() ? 30.0 : q.back()}, {0, q.empty() ? 15.0 : 0.5 * q.back()})},
                     "sigma_v = q_u [kPa]", "sigma_h [kPa]", f("fig_5_10_sigma_h_ramp.png"), false, false,
                     "lateral pressure as g_c rises, walls fixed");
    plot::plot_lines({plot::make_line("K = sigma_h / q_u", q, k), plot::make_line("0.5", {0, q.empty() ? 30.0 : q.back()}, {0.5, 0.5})},
                     "sigma_v = q_u [kPa]", "K", f("fig_5_11_k_ramp.png"), false, false, "K against the chain's load");
  }
  {
    auto lines = walls;
    const Layers& l = R.load.rest.layers;
    for (int k = 0; k <= n_layers; ++k) {
      const double y = l.y0 + k * (l.y1 - l.y0) / n_layers;
      lines.push_back({Vec2(R.load.xl, y), Vec2(R.load.xr, y)});
    }
    plot::PictureOptions o = none;
    o.title = "the five layers of equal thickness";
    plot::set_vector_format(plot::VectorFormat::pdf);
    plot::plot_grains(w.g, lines, f("fig_5_12_layers.png"), o);
    plot::set_vector_format(saved);
    plot::plot_lines({layer_line("at rest", l),
                      plot::make_line("mean", {R.load.rest.sigma_h / 1e3, R.load.rest.sigma_h / 1e3}, {0, H * 1e3})},
                     "lateral pressure [kPa]", "height above the wall base [mm]", f("fig_5_13_layers_rest.png"), false,
                     false, fmt::format("at rest, q_u = {:.1f} kPa", R.load.rest.q_u / 1e3));
  }
  plot::set_vector_format(plot::VectorFormat::pdf);
  {
    plot::PictureOptions o;
    o.title = "force chains, isotropic state (5 kPa, before the chain)";
    std::vector<plot::WallLine> pw;
    for (const auto& wl : smp.walls) pw.push_back({wl.a, wl.b});
    plot::plot_force_chains(smp.grains, smp.contacts, pw, f("fig_5_14a_chains_isotropic.png"), o);
    o.title = fmt::format("force chains at q_u = {:.1f} kPa", R.load.rest.q_u / 1e3);
    plot::plot_force_chains(w.g, R.load.rest.contacts, walls, f("fig_5_14b_chains_rest.png"), o);
  }
  auto move_pictures = [&](const MoveResult& m, const std::string& tag, const std::string& what) {
    std::vector<plot::WallLine> wl;
    for (const auto& x : m.walls) wl.push_back({x.a, x.b});
    plot::PictureOptions o;
    const double s_end = m.rows.empty() ? 0.0 : m.rows.back().s;
    o.title = fmt::format("{}: rotation since the start, S/H = {:.3f}", what, m.rows.empty() ? 0.0 : m.rows.back().s_over_h);
    // the colour range at the 95th percentile of |rotation|: a few grains rolling under the
    // wall's base would otherwise take the whole range
    std::vector<double> rot;
    for (std::size_t k = 0; k < m.backfill; ++k) rot.push_back(std::abs(m.final.rot_accum[k]));
    std::sort(rot.begin(), rot.end());
    o.colour_max = rot.empty() ? 0.0 : rot[std::size_t(0.95 * double(rot.size() - 1))];
    plot::plot_grains(m.final, wl, f("fig_5_15" + tag + "_rotation.png"), o);
    Grains g = m.final;  // coloured by displacement [mm] through the picture's colour field
    for (std::size_t k = 0; k < g.size(); ++k) g.rot_accum[k] = std::hypot(m.ux[k], m.uy[k]) * 1e3;
    o.title = fmt::format("{}: displacement since the start (wall: {:.2f} mm)", what, s_end * 1e3);
    o.colour_label = "displacement [mm]";
    o.colour_max = s_end * 1e3;
    plot::plot_grains(g, wl, f("fig_5_15" + tag + "_displacement.png"), o);
  };
  move_pictures(R.active, "a", "active");
  move_pictures(R.passive, "b", "passive");
  plot::set_vector_format(saved);
  auto series = [](const MoveResult& m, auto get) {
    std::vector<double> x, y;
    for (const auto& r : m.rows) { x.push_back(r.s_over_h); y.push_back(get(r)); }
    return std::make_pair(x, y);
  };
  auto two = [&](const MoveResult& a, const MoveResult* b, auto get, const std::string& ylabel, const std::string& file,
                 const std::string& title) {
    const auto s1 = series(a, get);
    std::vector<plot::Line> ls = {plot::make_line(fmt::format("{:.1e} m/s", a.spec.speed), s1.first, s1.second)};
    if (b) {
      const auto s2 = series(*b, get);
      ls.push_back(plot::make_line(fmt::format("{:.1e} m/s (rate check)", b->spec.speed), s2.first, s2.second));
    }
    plot::plot_lines(ls, "S / H", ylabel, f(file), false, false, title);
  };
  const MoveResult* ph = &R.passive_check;
  two(R.passive, ph, [](const MoveRow& r) { return r.sigma_h / 1e3; }, "sigma_h [kPa]", "fig_5_16a_passive_sigma_h.png", "passive");
  two(R.active, &R.active_half, [](const MoveRow& r) { return r.sigma_h / 1e3; }, "sigma_h [kPa]", "fig_5_16b_active_sigma_h.png", "active");
  two(R.passive, ph, [](const MoveRow& r) { return r.e; }, "void ratio e", "fig_5_17a_passive_void_ratio.png", "passive");
  two(R.active, &R.active_half, [](const MoveRow& r) { return r.e; }, "void ratio e", "fig_5_17b_active_void_ratio.png", "active");
  two(R.passive, ph, [](const MoveRow& r) { return r.k; }, "K_p = sigma_h / q_u", "fig_5_18a_passive_k.png", "passive");
  two(R.active, &R.active_half, [](const MoveRow& r) { return r.k; }, "K_a = sigma_h / q_u", "fig_5_18b_active_k.png", "active");
  std::vector<plot::Line> pl = {layer_line("at rest", R.load.rest.layers)};
  for (std::size_t k = 0; k < R.passive.layers.size(); ++k)
    pl.push_back(layer_line(fmt::format("S_p/H = {}", R.passive.spec.layer_at[k]), R.passive.layers[k]));
  plot::plot_lines(pl, "lateral pressure [kPa]", "height above the wall base [mm]", f("fig_5_19a_passive_layers.png"), false,
                   false, "passive");
  std::vector<plot::Line> al = {layer_line("at rest", R.load.rest.layers)};
  for (std::size_t k = 0; k < R.active.layers.size(); ++k)
    al.push_back(layer_line(fmt::format("S_a/H = {}", R.active.spec.layer_at[k]), R.active.layers[k]));
  plot::plot_lines(al, "lateral pressure [kPa]", "height above the wall base [mm]", f("fig_5_19b_active_layers.png"), false,
                   false, "active");
}

// ---------------------------------------------------------------------------------------
// The study
// ---------------------------------------------------------------------------------------

study::Report run(const Options& opt) {
  const bool full = opt.size == "full";
  omp_set_num_threads(1);
  study::SampleUse u = study::prepared_sample(recipe_for(opt.size), opt.out + "/sample.h5", opt, "wall");
  const sample::Prepared& smp = u.sample;
  const Phi phi = biaxial_phi(opt.out);
  Runs R;
  LoadSpec ls;
  ls.wall_base_height = base_height_for(opt.size);
  ls.ramp_time = ramp_time_for(opt.size);
  study::say(opt, fmt::format("wall: loading ({} grains)", smp.grains.size()));
  R.load = run_loading(smp, ls, opt.patch, [&](const std::string& m) { study::say(opt, "  " + m); });
  study::say(opt, fmt::format("wall: at rest, sigma_h {:.2f} kPa, K0 {:.3f}, H = {:.2f} mm, {} steps, {:.1f} s",
                              R.load.rest.sigma_h / 1e3, R.load.rest.k0, R.load.height * 1e3, R.load.steps, R.load.wall_s));
  // the moves, independent runs from the at-rest state
  auto spec = [&](const std::string& name, bool passive, double speed) {
    MoveSpec m;
    m.name = name;
    m.passive = passive;
    m.speed = speed;
    m.s_max = passive ? passive_s_max : active_s_max;
    m.record_every = passive ? 0.0005 : 0.0001;
    m.layer_at = passive ? std::vector<double>{0.01, 0.03} : std::vector<double>{0.001};
    return m;
  };
  std::vector<MoveSpec> jobs = {spec("passive", true, wall_speed), spec("active", false, wall_speed),
                                spec("active_half_speed", false, 0.5 * wall_speed)};
  const double pcf = passive_check_factor(full);
  jobs.push_back(spec(full ? "passive_double_speed" : "passive_half_speed", true, pcf * wall_speed));
  std::vector<MoveResult> res = study::run_pool<MoveResult>(
      jobs, opt.jobs, [](const MoveSpec& m) { return m.s_max / m.speed; },
      [&](const MoveSpec& m) {
        study::say(opt, fmt::format("wall: start {}", m.name));
        MoveResult r = run_move(smp, R.load, m, opt.patch, [&](const std::string& s) { study::say(opt, "  " + s); });
        study::say(opt, fmt::format("wall: done {}: {} steps, {:.1f} s", m.name, r.steps, r.wall_s));
        return r;
      });
  R.passive = std::move(res[0]);
  R.active = std::move(res[1]);
  R.active_half = std::move(res[2]);
  R.passive_check = std::move(res[3]);

  // --- reductions
  const AtRest& a = R.load.rest;
  const double H = R.load.height, L = R.load.xr - R.load.xl, q = a.q_u;
  const MoveNumbers P = move_numbers(R.passive, a.k0), A = move_numbers(R.active, a.k0),
                    Ah = move_numbers(R.active_half, a.k0);
  const MoveNumbers Ph = move_numbers(R.passive_check, a.k0);
  double k_15_30 = 0;
  int n_15_30 = 0;
  double k_5 = no_value;
  for (const auto& r : R.load.rows) {
    if (r.q_u >= 15e3 && r.q_u <= 30e3) { k_15_30 += r.k; ++n_15_30; }
    if (!std::isfinite(k_5) && r.q_u >= 5e3) k_5 = r.k;
  }
  k_15_30 = n_15_30 ? k_15_30 / n_15_30 : no_value;
  const auto& lp = a.layers.pressure;
  const double lmean = mean_of(lp);
  const double lspread = (*std::max_element(lp.begin(), lp.end()) - *std::min_element(lp.begin(), lp.end())) / lmean;
  const double vert_rest = vertical_share_of_strongest(a.contacts);
  const double vert_iso = vertical_share_of_strongest(smp.contacts);
  // vertical balance at rest (smooth walls): the floor carries the backfill's weight and the chain's
  double backfill_weight = 0, chain_weight = 0;
  for (std::size_t k = 0; k < a.world.n_grains(); ++k)
    (k < R.load.grains ? backfill_weight : chain_weight) += a.world.g.mass[k] * -a.world.body_ay[k];
  const double floor_force = -a.world.walls[wall_floor].force.y();
  const double chain_on_floor = (floor_force - backfill_weight) / L;
  const double chain_expected = chain_weight / L;
  const double d_max = smp.recipe.dmax;
  const double rankine_passive_len = H * std::tan(pi / 4 + phi.peak * pi / 360);
  const double rankine_active_len = H * std::tan(pi / 4 - phi.peak * pi / 360);

  study::Report rep;
  rep.study = "wall";
  rep.size = opt.size;
  rep.grains = R.load.grains + R.load.chain;
  std::vector<Metric>& m = rep.metrics;
  m.push_back({"backfill_grains", double(R.load.grains), double(thesis::backfill_grains), "-", "the box is filled to H + H_b"});
  m.push_back({"chain_grains", double(R.load.chain), double(thesis::chain_grains), "-", "r_c = 0.5 mm, as many as the width holds"});
  m.push_back({"width_L", L * 1e3, no_value, "mm", "the prepared sample's"});
  m.push_back({"wall_height_H", H * 1e3, full ? 60.0 : no_value, "mm", "H_0 - H_b at rest, H_0 the highest backfill grain's top"});
  m.push_back({"q_u", q / 1e3, 30.0, "kPa", "eq. 5.12 with g_c = 15000"});
  m.push_back({"k_at_5kPa", k_5, no_value, "-", "Fig. 5.11, first row at q_u >= 5 kPa"});
  m.push_back({"k_ramp_15_30kPa", k_15_30, thesis::k_ramp, "-", "Fig. 5.11, mean over 15-30 kPa of the ramp"});
  m.push_back({"sigma_h_rest", a.sigma_h / 1e3, thesis::sigma_h_rest / 1e3, "kPa", "5.6: wall force over H, mean over the end of the rest"});
  m.push_back({"k0_rest", a.k0, thesis::k0, "-", "sigma_h / q_u at rest"});
  m.push_back({"k0_far_wall", a.sigma_far / q, no_value, "-", "the far wall at rest"});
  m.push_back({"layer_spread_rest", lspread, no_value, "-", "(max - min) / mean of the five layers at rest"});
  for (int k = 0; k < n_layers; ++k)
    m.push_back({fmt::format("layer_{}_rest", k + 1), lp[std::size_t(k)] / 1e3, no_value, "kPa", "layer 1 at the bottom"});
  m.push_back({"strongest_vertical_share_rest", vert_rest, no_value, "-", "strongest tenth of the contacts, normal nearer vertical"});
  m.push_back({"strongest_vertical_share_isotropic", vert_iso, no_value, "-", "the same at 5 kPa isotropic"});
  m.push_back({"chain_load_on_floor", chain_on_floor / 1e3, no_value, "kPa",
               fmt::format("floor force minus backfill weight, over L; the chain's weight over L is {:.3f}", chain_expected / 1e3)});
  m.push_back({"passive_peak_sigma_h", P.peak / 1e3, thesis::passive_peak / 1e3, "kPa", "Fig. 5.16"});
  m.push_back({"passive_peak_s_over_h", P.peak_s, 0.035, "-", "Fig. 5.18: between 0.03 and 0.04"});
  m.push_back({"passive_residual_sigma_h", P.residual / 1e3, thesis::passive_residual / 1e3, "kPa", "mean over the last fifth"});
  m.push_back({"kp_peak", P.peak / q, thesis::kp, "-", "Fig. 5.18"});
  m.push_back({"passive_e_min_s_over_h", P.e_min_s, thesis::passive_e_min_s, "-", "Fig. 5.17"});
  m.push_back({"passive_e_start", P.e_start, no_value, "-", "void ratio at the first row"});
  m.push_back({"passive_e_min", P.e_min, no_value, "-", ""});
  m.push_back({"passive_e_end", P.e_end, no_value, "-", ""});
  m.push_back({"active_sigma_h_end", A.end / 1e3, thesis::active_end / 1e3, "kPa", "Fig. 5.16, mean over the last fifth"});
  m.push_back({"ka", A.end / q, thesis::ka, "-", "Fig. 5.18"});
  m.push_back({"active_reach_s_over_h", A.reach_s, thesis::sa_reach, "-", "K within 5 % of the way to its plateau"});
  m.push_back({"active_e_start", A.e_start, no_value, "-", ""});
  m.push_back({"active_e_end", A.e_end, no_value, "-", ""});
  m.push_back({"passive_moved_reach", R.passive.reach / L, no_value, "L", "farthest backfill grain moved by more than S/2, from the wall"});
  m.push_back({"active_moved_reach", R.active.reach / L, no_value, "L", "the same, active"});
  m.push_back({"inertial_number", R.passive.rows.empty() ? no_value : R.passive.rows.front().inertial, no_value, "-",
               fmt::format("(v/H) d_mean sqrt(rho / q_u), v = {:.1e} m/s", wall_speed)});
  m.push_back({"rate_check_ka_diff", (Ah.end - A.end) / q, no_value, "-", "half speed minus study speed"});
  m.push_back({"rate_check_active_reach_diff", Ah.reach_s - A.reach_s, no_value, "-", "the same, S_a/H"});
  {
    m.push_back({"rate_check_kp_peak_diff", (Ph.peak - P.peak) / q, no_value, "-",
                 fmt::format("{} speed minus study speed", full ? "double" : "half")});
    m.push_back({"rate_check_kp_residual_diff", (Ph.residual - P.residual) / q, no_value, "-", "the same, residual"});
  }
  m.push_back({"dt", R.load.dt, no_value, "s", "0.1 sqrt(m_min / kn)"});
  // Steps, not run times, as metrics: a run time changes from run to run, and an audit compares
  // metrics with their baselines. The run times go in the notes.
  m.push_back({"loading_steps", double(R.load.steps), no_value, "-",
               fmt::format("{:.1f} s of wall time; sample preparation {:.1f} s{}", R.load.wall_s, u.wall_s,
                           u.reused ? " (reused)" : "")});
  m.push_back({"passive_steps", double(R.passive.steps), no_value, "-", fmt::format("{:.1f} s of wall time", R.passive.wall_s)});
  m.push_back({"active_steps", double(R.active.steps), no_value, "-", fmt::format("{:.1f} s of wall time", R.active.wall_s)});

  std::vector<Check>& cs = rep.checks;
  auto check = [&](const std::string& name, bool pass, const std::string& detail, bool asserted) {
    cs.push_back({name, pass, detail, asserted});
  };
  check("chain_load_reaches_floor", std::abs(chain_on_floor - chain_expected) <= 0.01 * chain_expected,
        fmt::format("{:.3f} kPa against the chain's weight over L {:.3f} kPa (1 %)", chain_on_floor / 1e3, chain_expected / 1e3), true);
  check("passive_sigma_h_rises_above_rest", P.peak > 1.5 * a.sigma_h,
        fmt::format("peak {:.2f} kPa, at rest {:.2f} kPa", P.peak / 1e3, a.sigma_h / 1e3), true);
  check("active_sigma_h_falls_below_rest", A.end < a.sigma_h,
        fmt::format("end {:.2f} kPa, at rest {:.2f} kPa", A.end / 1e3, a.sigma_h / 1e3), true);
  check("kp_above_k0_above_ka", P.peak / q > a.k0 && a.k0 > A.end / q,
        fmt::format("{:.3f} > {:.3f} > {:.3f}", P.peak / q, a.k0, A.end / q), true);
  check("widest_chains_vertical_at_rest", vert_rest > 0.5, fmt::format("{:.2f} of the strongest tenth", vert_rest), true);
  check("k_near_0.5_from_15kPa", std::abs(k_15_30 - 0.5) <= 0.1, fmt::format("mean K over 15-30 kPa {:.3f}", k_15_30), false);
  check("at_rest_nearly_uniform", lspread <= 0.3, fmt::format("(max - min)/mean = {:.2f}", lspread), false);
  check("passive_peak_then_softening", P.residual < P.peak && P.peak_s < 0.9 * passive_s_max,
        fmt::format("peak {:.2f} kPa at S/H {:.4f}, residual {:.2f} kPa", P.peak / 1e3, P.peak_s, P.residual / 1e3), false);
  check("passive_contracts_then_dilates", P.e_min < P.e_start && P.e_end > P.e_min,
        fmt::format("e {:.4f} -> {:.4f} (S/H {:.4f}) -> {:.4f}", P.e_start, P.e_min, P.e_min_s, P.e_end), false);
  check("active_dilates", A.e_end > A.e_start, fmt::format("e {:.4f} -> {:.4f}", A.e_start, A.e_end), false);
  check("passive_band_inside_cell", R.passive.reach < L - 3 * d_max,
        fmt::format("moved soil reaches {:.3f} L (far wall at 1, less 3 d_max)", R.passive.reach / L), false);
  check("active_band_inside_cell", R.active.reach < L - 3 * d_max,
        fmt::format("moved soil reaches {:.3f} L", R.active.reach / L), false);
  check("rate_check_active", std::abs(Ah.end - A.end) / q <= 0.03,
        fmt::format("K_a at half speed {:+.4f}", (Ah.end - A.end) / q), false);
  check("rate_check_passive", std::abs(Ph.peak - P.peak) / q <= 0.1,
          fmt::format("K_p peak at {} speed {:+.4f}", full ? "double" : "half", (Ph.peak - P.peak) / q), false);
  {
    bool rises = R.passive.layers.size() == 2;
    if (rises)
      for (int k = 1; k < 4; ++k)  // index 0 at the bottom: the surface layer is 4, the fourth from the top 1
        rises = rises && R.passive.layers[0].pressure[std::size_t(k + 1)] < R.passive.layers[0].pressure[std::size_t(k)];
    check("passive_001_pressure_rises_with_depth", rises,
          "S_p/H = 0.01: the pressure grows from the surface layer down to the fourth (thesis 5.7d)", false);
  }

  auto& it = rep.items;
  it.push_back({"Fig 5.9", "fig_5_9_setup.png", "", "drawn", fmt::format("{} grains, chain of {}", R.load.grains, R.load.chain)});
  it.push_back({"Fig 5.10", "fig_5_10_sigma_h_ramp.png", "", "drawn",
                "sigma_h on both walls as g_c rises (the thesis's Fig. 5.10 is the chain's contact model)"});
  it.push_back(study::numeric_item(m, "Fig 5.11", "fig_5_11_k_ramp.png", "k_ramp_15_30kPa", 0.05, false));
  it.push_back({"Fig 5.12", "fig_5_12_layers.png", "", "drawn", "five layers over H"});
  {
    study::Item k = study::numeric_item(m, "Fig 5.13", "fig_5_13_layers_rest.png", "sigma_h_rest", 0.1, true);
    k.note += fmt::format("; K0 = {:.3f} (thesis 0.5), layers spread {:.2f}", a.k0, lspread);
    it.push_back(k);
  }
  it.push_back(study::shape_item(cs, "Fig 5.14", "fig_5_14b_chains_rest.png", {"widest_chains_vertical_at_rest"},
                                 fmt::format("{:.2f} of the strongest tenth nearer vertical (isotropic {:.2f})", vert_rest, vert_iso)));
  it.push_back(study::shape_item(cs, "Fig 5.15", "fig_5_15b_rotation.png",
                                 {"passive_band_inside_cell", "active_band_inside_cell"},
                                 fmt::format("moved soil reaches {:.2f} L passive, {:.2f} L active", R.passive.reach / L, R.active.reach / L)));
  {
    study::Item k = study::numeric_item(m, "Fig 5.16", "fig_5_16a_passive_sigma_h.png", "passive_peak_sigma_h", 0.15, true);
    k.note += fmt::format("; residual {:.1f} kPa (75), active {:.1f} kPa (11.5)", P.residual / 1e3, A.end / 1e3);
    it.push_back(k);
  }
  it.push_back(study::numeric_item(m, "Fig 5.17", "fig_5_17a_passive_void_ratio.png", "passive_e_min_s_over_h", 0.005, false));
  {
    study::Item k = study::numeric_item(m, "Fig 5.18", "fig_5_18a_passive_k.png", "kp_peak", 0.3, false);
    k.note += fmt::format("; K_a {:.3f} (0.4) at S_a/H {:.4f}", A.end / q, A.reach_s);
    it.push_back(k);
  }
  it.push_back(study::shape_item(cs, "Fig 5.19", "fig_5_19a_passive_layers.png", {"passive_001_pressure_rises_with_depth"},
                                 "layer profiles at S_p/H = 0.01, 0.03 and S_a/H = 0.001"));
  draw(opt.out, smp, R);

  // --- the words
  study::Text& x = rep.text;
  x.title = "Retaining wall: at-rest, active and passive pressure under a flexible chain (thesis 5.5-5.8, Figs 5.9-5.19)";
  const sample::Recipe& rc = smp.recipe;
  x.setup = fmt::format(
      "Backfill (thesis 5.5.2): Voivret sizes (a = b = 1), d in [{:.0f}, {:.0f}] mm, {} grains, fixed-grid placement, "
      "isotropic compression at {:.0f} kPa with mu = 0 and g = 0 in a {:.1f} x {:.1f} mm box (the study's recipe, "
      "`validation/wall/wall_study.cpp`). The thesis has 4500 grains and a wall of H = 6 cm whose base is H_b = 0.5 cm "
      "above the floor, and its chain of 120 grains of 1 mm suggests a 12 cm wide backfill; a smooth wall's passive "
      "wedge (Rankine's plane, to which the log-spiral of Fig. 5.8 reduces) meets the surface H tan(45 + phi/2) from the "
      "wall, 1.94 H at our phi_peak, and at 2 H wide the smoke runs had the moved soil reach the far wall: we take L = "
      "2.5 H and fill the box to H + H_b (full size: 15 x 6.5 cm, about 5200 grains against the thesis's 4500, a chain of "
      "150 grains; smoke: 4.5 x 2.0 cm with H_b = 2 mm).\n\n"
      "Cell (Fig. 5.7): the preparation's walls at their final places, the top wall taken away; on the left the retaining "
      "wall from H_b = {:.1f} mm up, a fixed segment of the same line below it; the far wall on the right and the floor "
      "fixed; all smooth (Table 3.3 stiffness and damping, mu = 0: the thesis's walls are smooth, the floor and far wall "
      "are our choice). Width L = {:.1f} mm = {:.2f} H; the passive Rankine wedge of a smooth wall, H tan(45 + phi/2), is "
      "{:.2f} L at our phi_peak = {:.1f} deg (the log-spiral of Fig. 5.8 reduces to the plane for a smooth wall); the "
      "moved soil is measured (Fig. 5.15 below). Grains: Table 3.3, stick-slip (mu_s 0.5, mu_k 0.4), shifted-normal rolling "
      "resistance, as the oedometer study; gravity 9.81 m/s^2 on the backfill; dt = 0.1 sqrt(m_min / kn) = {:.3g} s.\n\n"
      "Chain (Fig. 5.10, Table 5.2): {} grains of r_c = 0.5 mm (as many as L holds, centred), straight, laid just above "
      "the highest grain, each bonded to the next (`src/contact/bond_spring.hpp`): K_Cn = 1.2e6, K_Cs = 9.6e5 N/m per m, "
      "nu_Cn = 41.38, nu_Cs = 33.10 kg/s per m, K_Cr = 0.5 read as N m/rad per m (the thesis gives no unit), the same "
      "grain contact law with everything else. Its gravity g_c is ramped linearly from 0 to 15000 m/s^2 over {:.2f} s "
      "(q_u = pi r_c rho g_c / 2 = {:.2f} kPa, eq. 5.12; ramp rate ours) with the walls fixed and friction on, then the "
      "backfill is left at rest (unbalanced force ratio below 1e-3).\n\n"
      "Measures: sigma_h = the retaining wall's normal force over H (thesis 5.7), H = H_0 - H_b with H_0 the highest "
      "backfill grain's top above the floor at rest ({:.2f} mm); sigma_v = q_u (thesis 5.7); K = sigma_h / q_u. The layers "
      "(Fig. 5.12): five equal layers between the wall base and H_0, the normal forces of the wall's contacts in each over its "
      "thickness (thesis 5.6), the mean over the last 200 observations of the rest (every 10 steps), and over S/H within "
      "+-1 row of 0.01, 0.03 (passive) and 0.001 (active). Void ratio (thesis 5.7b): e = (L H_T -+ H S - V_S) / V_S, H_T = "
      "(H_max + H_0) / 2, V_S the backfill grains' area: the passive wall takes H S_p from the volume, the active wall adds "
      "H S_a (the thesis prints a minus in both formulas; with it the active backfill could only contract, where the "
      "thesis reads dilation). Moves: the wall translated at {:.1e} m/s (the thesis: 1e-4 m/s; ours is 5 times faster to "
      "keep the passive test to {:.0f} s of simulated time, at an inertial number of {:.1e}; the rate check at half speed "
      "on the active test, {}) to S/H = {} (passive) and {} (active).",
      rc.dmin * 1e3, rc.dmax * 1e3, R.load.grains, rc.pressure / 1e3, rc.width * 1e3, rc.height * 1e3,
      ls.wall_base_height * 1e3, L * 1e3, L / H, rankine_passive_len / L, phi.peak, R.load.dt, R.load.chain, ls.ramp_time,
      q / 1e3, R.load.h0 * 1e3, wall_speed, passive_s_max * H / wall_speed,
      R.passive.rows.empty() ? 0.0 : R.passive.rows.front().inertial, full ? "at twice the speed on the passive test (half the speed there would cost four times the passive test)"
           : "at half speed on the passive test",
      passive_s_max, active_s_max);
  x.results = fmt::format(
      "- **Fig. 5.11** (`fig_5_11_k_ramp.png`, `fig_5_10_sigma_h_ramp.png`): K = {:.3f} at 5 kPa, {:.3f} on average over "
      "15-30 kPa (thesis: close to 0.5 from 15 kPa on).\n"
      "- **Figs. 5.12-5.13** (`fig_5_12_layers.png`, `fig_5_13_layers_rest.png`): at rest under q_u = {:.2f} kPa, sigma_h = "
      "{:.2f} kPa, K0 = {:.3f} (thesis 15 kPa, 0.5); the far wall {:.3f}; layers from the bottom {:.2f}, {:.2f}, {:.2f}, "
      "{:.2f}, {:.2f} kPa (spread {:.2f} of the mean). The chain's load reaches the floor: {:.3f} kPa against {:.3f}.\n"
      "- **Fig. 5.14** (`fig_5_14a_chains_isotropic.png`, `fig_5_14b_chains_rest.png`): of the strongest tenth of the "
      "contacts, {:.2f} have a normal nearer the vertical at rest ({:.2f} at the isotropic state).\n"
      "- **Fig. 5.15** (`fig_5_15a/b_rotation.png`, `fig_5_15a/b_displacement.png`): the soil moved by more than half "
      "the wall's displacement reaches {:.2f} L from the wall in the passive test, {:.2f} L in the active one (Rankine "
      "wedges {:.2f} L and {:.2f} L).\n"
      "- **Fig. 5.16** (`fig_5_16a/b_*_sigma_h.png`): passive {:.2f} -> peak {:.2f} kPa at S/H = {:.4f} -> {:.2f} kPa "
      "(thesis 15 -> 90 -> 75); active {:.2f} -> {:.2f} kPa (thesis 15 -> 11.5).\n"
      "- **Fig. 5.17** (`fig_5_17a/b_*_void_ratio.png`): passive e {:.4f} -> minimum {:.4f} at S/H = {:.4f} -> {:.4f} "
      "(thesis: minimum near 0.017, then dilation); active {:.4f} -> {:.4f}.\n"
      "- **Fig. 5.18** (`fig_5_18a/b_*_k.png`): K_p = {:.3f} at the peak (thesis 3, between 0.03 and 0.04 of H); K_a = "
      "{:.3f}, reached (5 % of the way) at S_a/H = {:.4f} (thesis 0.4 at 0.003-0.004).\n"
      "- **Fig. 5.19** (`fig_5_19a/b_*_layers.png`): the layer profiles at S_p/H = 0.01, 0.03 and S_a/H = 0.001.\n"
      "- **Rankine (5.8)**: our phi_peak = {:.2f}, phi_c = {:.2f} deg ({}): K_p(phi_peak) = {:.3f}, K_a(phi_peak) = {:.3f}, "
      "K_a(phi_c) = {:.3f}; measured K_p = {:.3f}, K_a = {:.3f}; the thesis: K_p(30) = 3, K_a(30) = 0.33, K_a(20) = 0.49 "
      "against its 3 and 0.4.\n"
      "- Quasi-static: inertial number {:.1e}; at half speed K_a moves by {:+.4f} and S_a/H by {:+.4f}{}.",
      k_5, k_15_30, q / 1e3, a.sigma_h / 1e3, a.k0, a.sigma_far / q, lp[0] / 1e3, lp[1] / 1e3, lp[2] / 1e3, lp[3] / 1e3,
      lp[4] / 1e3, lspread, chain_on_floor / 1e3, chain_expected / 1e3, vert_rest, vert_iso, R.passive.reach / L,
      R.active.reach / L, rankine_passive_len / L, rankine_active_len / L,
      R.passive.rows.empty() ? 0.0 : R.passive.rows.front().sigma_h / 1e3, P.peak / 1e3, P.peak_s, P.residual / 1e3,
      R.active.rows.empty() ? 0.0 : R.active.rows.front().sigma_h / 1e3, A.end / 1e3, P.e_start, P.e_min, P.e_min_s, P.e_end,
      A.e_start, A.e_end, P.peak / q, A.end / q, A.reach_s, phi.peak, phi.crit, phi.source, rankine_kp(phi.peak),
      rankine_ka(phi.peak), rankine_ka(phi.crit), P.peak / q, A.end / q,
      R.passive.rows.empty() ? 0.0 : R.passive.rows.front().inertial, (Ah.end - A.end) / q, Ah.reach_s - A.reach_s,
      fmt::format("; passive at {} speed: K_p peak by {:+.4f}, residual by {:+.4f}", full ? "double" : "half",
                  (Ph.peak - P.peak) / q, (Ph.residual - P.residual) / q));
  // the words follow the numbers: each statement is chosen by the comparison it makes
  const double ka_lo = rankine_ka(phi.peak), ka_hi = rankine_ka(phi.crit), ka = A.end / q, kp = P.peak / q;
  const bool ka_between = ka >= ka_lo && ka <= ka_hi;
  const bool e_turns = P.e_min_s < 0.9 * passive_s_max;
  x.discussion = fmt::format(
      "The checks say which of the thesis's statements hold (asserted: the chain's load reaches the floor, the passive "
      "pressure rises and the active falls from the at-rest value, K_p > K0 > K_a, the strongest chains vertical at rest; "
      "the others reported).\n\n"
      "- At rest K0 = {:.3f} {} the thesis's 0.5; the oedometer study's normally consolidated plateau is 0.41 with the "
      "same grains, and Jaky's 1 - sin phi with our phi_peak = {:.1f} deg gives {:.3f}: our backfill is stronger than the "
      "thesis's (phi_peak {:.1f} against 30 deg in the biaxial study), so its at-rest, active and passive coefficients "
      "are set beside Rankine with our own angles rather than the thesis's.\n"
      "- Passive: K_p = {:.2f} at the peak, at S/H = {:.4f}; Rankine with our phi_peak gives {:.2f} (the thesis: 3 with "
      "its 30 deg, and its measured 3). The pressure after the peak {}: {:.1f} kPa over the last fifth against the "
      "thesis's 75 kPa after its 90 kPa peak.\n"
      "- Passive void ratio: {}.\n"
      "- Active: K_a = {:.3f}, {} Rankine's {:.3f} (phi_peak) and {:.3f} (phi_c); the thesis's 0.4 lies between its "
      "0.33 and 0.49 the same way{}. It is reached at S_a/H = {:.4f} (thesis 0.003-0.004, Terzaghi's H/1000 order).\n"
      "- The moved soil (grains moved by more than half the wall's displacement) reaches {:.2f} L in the passive test "
      "and {:.2f} L in the active one; the far wall is at 1 L.{}",
      a.k0, std::abs(a.k0 - 0.5) <= 0.05 ? "is close to" : "is below", phi.peak, 1 - std::sin(phi.peak * pi / 180),
      phi.peak, kp, P.peak_s, rankine_kp(phi.peak),
      P.residual < 0.97 * P.peak ? "softens" : "hardly softens within the test",
      P.residual / 1e3,
      e_turns ? fmt::format("it falls to {:.4f} at S/H = {:.4f} and rises again to {:.4f}, contraction then dilation as "
                            "the thesis's minimum near 0.017", P.e_min, P.e_min_s, P.e_end)
              : fmt::format("it falls from {:.4f} to {:.4f} over the whole test (S/H up to {:.3f}), without the "
                            "thesis's turn to dilation near 0.017", P.e_start, P.e_end, passive_s_max),
      ka, ka_between ? "between" : "outside", ka_lo, ka_hi, ka_between ? "" : ", where ours is not",
      A.reach_s, R.passive.reach / L, R.active.reach / L,
      full ? "" : " At smoke size the cell holds a few hundred grains and is 18 mm high: the wall's force comes from a few "
                  "dozen contacts, the layer profile from a handful per layer, and the numbers are indicative only.");
  x.regenerate = fmt::format("`dem2d reproduce wall --size {} --jobs 2` (sample.h5, the prepared sample, is not "
                             "committed; `--reuse-sample` reads it back when its recipe matches).", opt.size);
  study::say(opt, fmt::format("wall: K0 {:.3f}, Kp peak {:.3f} at S/H {:.4f}, Ka {:.3f}", a.k0, P.peak / q, P.peak_s, A.end / q));
  return rep;
}

}  // namespace

study::Study study() {
  study::Study s{"wall", "retaining wall: flexible chain load, at-rest, active and passive pressure, Rankine",
                 "5.5-5.8, Figs 5.9-5.19", run, nullptr};
  // K against q_u on the ramp; K against S/H, passive and active (with the rate check's curve
  // where the size runs one)
  s.overlay = {{"fig_5_11_k_ramp", {"K = sigma_h / q_u"}}, {"fig_5_18a_passive_k", {}}, {"fig_5_18b_active_k", {}}};
  return s;
}

}  // namespace dem2d::wall
