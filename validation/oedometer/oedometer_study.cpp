#include "validation/oedometer/oedometer_study.hpp"

#include "validation/cell/sample_recipe.hpp"
#include "validation/cell/table_3_3_contact.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/sample_cache.hpp"
#include "validation/study/summary_reader.hpp"

#include <fmt/format.h>
#include <gsl/gsl_fit.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace dem2d::oedometer {

namespace {

using study::Check;
using study::Metric;
using study::no_value;
using study::Options;

// ---------------------------------------------------------------------------------------
// The plan
// ---------------------------------------------------------------------------------------

// Stress rate of the plate's target. The thesis gives none; the test is quasi-static when
// the inertial number of the plate, I = eps_dot d_mean sqrt(rho / sigma_v), stays well below
// 1e-3 (GDR MiDi 2004) and when halving the rate leaves K0 and F where they are (the rate
// check). Smoke loads four times faster than full, still at I of order 1e-5.
double stress_rate_for(const std::string& size) { return size == "full" ? 250e3 : 1000e3; }
constexpr double rate_check_factor = 0.5;
constexpr double study_eps = 0.1;  // as the biaxial study (thesis eq. 2.27)

// The windows of the reductions.
constexpr double plateau_lo = 50e3, plateau_hi = 100e3;  // NC plateau of path (a)
constexpr double at_50 = 50e3, half_window = 5e3;        // "at sigma_v = 50 kPa": 45-55 kPa
constexpr double nc_window = 0.9;                        // NC of (b): sigma_v >= 0.9 sigma_max
// The smoke assertions.
constexpr double k0_drop = 0.7, k0_drop_within = 20e3;   // K0 below 0.7 by 20 kPa
constexpr double k0_start_tol = 0.1;                      // "about 1"
constexpr double nc_spread_max = 0.03;                    // three NC values within 0.03

TestSpec base_spec(const std::string& name, std::vector<double> path, double rate, double record_every) {
  TestSpec s;
  s.name = name;
  s.path = std::move(path);
  s.stress_rate = rate;
  s.record_every = record_every;
  s.eps = study_eps;
  s.grain_contact = cell::table_3_3_contact();
  s.wall_contact = cell::smooth_wall_contact();
  return s;
}

// phi_peak of the biaxial study (its summary.json beside ours, else the committed one).
double biaxial_phi_peak(const std::string& out, std::string& source) {
  if (const auto m = study::read_study_metric(out, "biaxial", "phi_peak")) {
    source = m->source;
    return m->value;
  }
  source = "none found: phi = 30 deg";
  return thesis::phi_deg;
}

// ---------------------------------------------------------------------------------------
// Reductions
// ---------------------------------------------------------------------------------------

// Mean of K0 (LW) over the rows of leg `leg` with sigma_v in [lo, hi]; NaN when none.
template <class F>
double leg_mean(const TestResult& t, int leg, double lo, double hi, F get) {
  double s = 0;
  int n = 0;
  for (const auto& r : t.rows)
    if (r.leg == leg && r.syy >= lo && r.syy <= hi) { s += get(r); ++n; }
  return n ? s / n : no_value;
}
double k0_of(const Row& r) { return r.k0; }

// dK0 / d sigma_v over the loading rows of leg 0 with sigma_v in [lo, hi], least squares [1/Pa].
double leg0_slope(const TestResult& t, double lo, double hi) {
  std::vector<double> x, y;
  for (const auto& r : t.rows)
    if (r.leg == 0 && r.syy >= lo && r.syy <= hi) { x.push_back(r.syy); y.push_back(r.k0); }
  if (x.size() < 3) return no_value;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return c1;
}

const Row& last_row_of_leg(const TestResult& t, int leg) {
  const Row* out = &t.rows.front();
  for (const auto& r : t.rows)
    if (r.leg == leg) out = &r;
  return *out;
}

// First loading sigma_v at which K0 is below `level` (NaN: never).
double sigma_at_k0_below(const TestResult& t, double level) {
  for (const auto& r : t.rows)
    if (r.leg == 0 && r.k0 < level) return r.syy;
  return no_value;
}

struct CycleNumbers {
  double k0_plateau = no_value, k0_end = no_value, k0_rest_end = no_value, f_end = no_value;
  double k0_load_50 = no_value, k0_unload_50 = no_value;
  double inertial_mean = 0, inertial_max = 0, lw_wall_k0 = 0, lw_wall_sv = 0;
};

CycleNumbers cycle_numbers(const TestResult& t) {
  CycleNumbers c;
  c.k0_plateau = leg_mean(t, 0, plateau_lo, plateau_hi, k0_of);
  const Row& end = t.rows.back();
  c.k0_end = end.k0;
  c.k0_rest_end = t.final.k0;
  c.f_end = t.final.anisotropy;
  c.k0_load_50 = leg_mean(t, 0, at_50 - half_window, at_50 + half_window, k0_of);
  c.k0_unload_50 = leg_mean(t, 1, at_50 - half_window, at_50 + half_window, k0_of);
  double n = 0;
  for (const auto& r : t.rows) {
    if (r.t <= 0) continue;
    c.inertial_mean += r.inertial_number;
    c.inertial_max = std::max(c.inertial_max, r.inertial_number);
    c.lw_wall_k0 += std::abs(r.k0_wall - r.k0);
    c.lw_wall_sv += std::abs(r.wall_v - r.syy) / r.syy;
    ++n;
  }
  if (n > 0) { c.inertial_mean /= n; c.lw_wall_k0 /= n; c.lw_wall_sv /= n; }
  return c;
}

// The points of the Zeng-Ni fit: loading at sigma_v >= from (OCR = 1, past the transition
// from the isotropic state, which no formula of eq. 4.3-4.4 describes) and all of unloading.
void fit_points(const TestResult& t, double from, std::vector<double>& ocr, std::vector<double>& k0) {
  for (const auto& r : t.rows) {
    if (r.leg == 0 && r.syy >= from) { ocr.push_back(1.0); k0.push_back(r.k0); }
    if (r.leg == 1) { ocr.push_back(r.ocr); k0.push_back(r.k0); }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The study
// ---------------------------------------------------------------------------------------

namespace {

study::Report run(const Options& opt) {
  StudyResult R;
  R.options = opt;
  const bool full = opt.size == "full";
  omp_set_num_threads(1);  // the preparation on one thread, as the biaxial study
  {
    study::SampleUse u = study::prepared_sample(cell::recipe_for(opt.size), opt.out + "/sample.h5", opt, "oedometer");
    R.sample = std::move(u.sample);
    R.sample_reused = u.reused;
    R.prep_wall_s = u.wall_s;
  }
  R.phi_own = biaxial_phi_peak(opt.out, R.phi_own_source);
  const double s0 = R.sample.recipe.pressure;
  const double rate = stress_rate_for(opt.size);
  const double rec = full ? 0.5e3 : 1e3;
  struct Job { TestSpec spec; double cost; };
  std::vector<Job> jobs;
  jobs.push_back({base_spec("cycle_100kPa", {s0, R.sigma_max_a, s0}, rate, rec), 2 * 90e3 / rate});
  jobs.push_back({base_spec("cycle_100kPa_half_rate", {s0, R.sigma_max_a, s0}, rate_check_factor * rate, rec),
                  2 * 90e3 / (rate_check_factor * rate)});
  {
    std::vector<double> p = {s0};
    for (int k = 0; k < 3; ++k) { p.push_back(R.sigma_max_b); p.push_back(s0); }
    jobs.push_back({base_spec("three_cycles_200kPa", p, rate, 2 * rec), 6 * 190e3 / rate});
  }
  {
    TestSpec r = base_spec("cycle_100kPa_rough_plates", {s0, R.sigma_max_a, s0}, rate, rec);
    r.rough_plates = true;
    jobs.push_back({r, 2 * 90e3 / rate});
  }
  std::vector<TestResult> res = study::run_pool<TestResult>(
      jobs, opt.jobs, [](const Job& j) { return j.cost; },
      [&](const Job& j) {
        study::say(opt, fmt::format("oedometer: start {} ({} grains)", j.spec.name, R.sample.grains.size()));
        TestResult t = run_test(R.sample, j.spec, opt.patch, [&](const std::string& m) { study::say(opt, "  " + m); });
        study::say(opt, fmt::format("oedometer: done {}: {} steps, {:.1f} s", j.spec.name, t.steps, t.wall_s));
        return t;
      });
  R.cycle = std::move(res[0]);
  R.cycle_slow = std::move(res[1]);
  R.cycles3 = std::move(res[2]);
  R.cycle_rough = std::move(res[3]);

  // --- reductions
  const CycleNumbers a = cycle_numbers(R.cycle), slow = cycle_numbers(R.cycle_slow), rough = cycle_numbers(R.cycle_rough);
  const double plateau_slope = leg0_slope(R.cycle, plateau_lo, plateau_hi) * 100e3;  // per 100 kPa
  {
    std::vector<double> ocr, k0;
    fit_points(R.cycle, R.fit_from, ocr, k0);
    R.fit30 = fit_zeng_ni(ocr, k0, thesis::phi_deg);
    R.fit_own = fit_zeng_ni(ocr, k0, R.phi_own);
  }
  double nc[3], un50[3], lo50[3];
  for (int c = 0; c < 3; ++c) {
    nc[c] = leg_mean(R.cycles3, 2 * c, nc_window * R.sigma_max_b, 1.1 * R.sigma_max_b, k0_of);
    un50[c] = leg_mean(R.cycles3, 2 * c + 1, at_50 - half_window, at_50 + half_window, k0_of);
    lo50[c] = leg_mean(R.cycles3, 2 * c, at_50 - half_window, at_50 + half_window, k0_of);
  }
  const double nc_spread = std::max({nc[0], nc[1], nc[2]}) - std::min({nc[0], nc[1], nc[2]});
  const double s_drop = sigma_at_k0_below(R.cycle, k0_drop);
  const double jaky30 = mayne_kulhawy(thesis::phi_deg, 1.0);
  const Row& top = last_row_of_leg(R.cycle, 0);

  // counts in the two bands (Fig. 4.7): start, 50 kPa on loading, the top, the end
  auto band = [&](int leg, double sv, bool vertical_normal) {
    return leg_mean(R.cycle, leg, sv - half_window, sv + half_window,
                    [&](const Row& r) { return vertical_normal ? r.n_80_90 : r.n_0_10; });
  };
  const Row& r0 = R.cycle.rows.front();
  const Row& rend = R.cycle.rows.back();

  // mean normal force of the rose bins within 20 deg of the horizontal over that within 20
  // deg of the vertical (the normal's direction): > 1 when the forces along x dominate
  auto fn_ratio = [](const measure::Rose& ro) {
    double h = 0, v = 0;
    int nh = 0, nv = 0;
    for (std::size_t k = 0; k < ro.bin_lo_deg.size(); ++k) {
      const double c = ro.bin_lo_deg[k] + 5.0;
      const double from_h = std::min(c, 180.0 - c);
      if (from_h <= 20.0) { h += ro.mean_fn[k]; ++nh; }
      if (from_h >= 70.0) { v += ro.mean_fn[k]; ++nv; }
    }
    return (h / nh) / (v / nv);
  };
  const double fn_ratio_0 = fn_ratio(R.cycle.initial.rose), fn_ratio_1 = fn_ratio(R.cycle.final.rose);

  // --- metrics
  std::vector<Metric>& m = R.metrics;
  m.push_back({"k0_start", R.cycle.initial.k0, 1.0, "-", "at rest at 10 kPa, friction on (thesis: K0 = 1)"});
  m.push_back({"k0_plateau", a.k0_plateau, jaky30, "-",
               "mean over 50-100 kPa on loading; thesis: slightly below Jaky 1 - sin 30 = 0.5"});
  m.push_back({"k0_plateau_slope", plateau_slope, no_value, "per 100 kPa",
               "dK0/d sigma_v over 50-100 kPa on loading (thesis: a slight rise)"});
  m.push_back({"k0_plateau_minus_jaky30", a.k0_plateau - jaky30, no_value, "-", "< 0: below Jaky"});
  // Jaky and Zeng-Ni at the biaxial study's phi_peak are words of the report (discussion), not
  // metrics: which biaxial report is there (a smoke one beside, the committed ensemble's mean)
  // depends on what ran before.
  m.push_back({"sigma_v_k0_below_0.7", s_drop / 1e3, no_value, "kPa", "first loading sigma_v with K0 < 0.7"});
  m.push_back({"k0_at_100kPa", top.k0, no_value, "-", "last loading row"});
  m.push_back({"k0_end_unloading", a.k0_end, no_value, "-", fmt::format("last row, sigma_v = {:.2f} kPa, OCR {:.2f}", rend.syy / 1e3, rend.ocr)});
  m.push_back({"k0_end_rest", a.k0_rest_end, no_value, "-", "at rest after the cycle"});
  m.push_back({"k0_end_mayne_kulhawy30", mayne_kulhawy(thesis::phi_deg, rend.ocr), no_value, "-", "eq. 4.3 at the last row's OCR"});
  m.push_back({"k0_end_zeng_ni_thesis", zeng_ni(thesis::phi_deg, rend.ocr, thesis::zn_a, thesis::zn_b), no_value, "-",
               "eq. 4.4, a = 0.9, b = 0.8, at the last row's OCR"});
  m.push_back({"k0_load_50kPa", a.k0_load_50, no_value, "-", "mean over 45-55 kPa, loading"});
  m.push_back({"k0_unload_50kPa", a.k0_unload_50, no_value, "-", "mean over 45-55 kPa, unloading"});
  m.push_back({"zeng_ni_a", R.fit30.a, thesis::zn_a, "-", fmt::format("fit of eq. 4.4 at phi = 30 deg, se {:.3g}", R.fit30.se_a)});
  m.push_back({"zeng_ni_b", R.fit30.b, thesis::zn_b, "-", fmt::format("same fit, se {:.3g}", R.fit30.se_b)});
  m.push_back({"zeng_ni_se_a", R.fit30.se_a, no_value, "-", "standard error"});
  m.push_back({"zeng_ni_se_b", R.fit30.se_b, no_value, "-", "standard error"});
  m.push_back({"zeng_ni_rms", R.fit30.rms, no_value, "-",
               fmt::format("rms residual of K0, {} points, loading from {:.0f} kPa and unloading", R.fit30.points, R.fit_from / 1e3)});
  m.push_back({"F_start", R.cycle.initial.anisotropy, 1.0, "-", "Phi_xx / Phi_yy at rest before loading"});
  m.push_back({"F_at_100kPa", top.anisotropy, no_value, "-", "last loading row"});
  m.push_back({"F_end", a.f_end, no_value, "-", "at rest after the cycle; thesis: > 1"});
  m.push_back({"n_0_10_start", r0.n_0_10, no_value, "-", "contacts with normals 0-10 deg from the horizontal"});
  m.push_back({"n_0_10_50kPa_loading", band(0, 50e3, false), no_value, "-", "mean over 45-55 kPa"});
  m.push_back({"n_0_10_100kPa", top.n_0_10, no_value, "-", "top of the cycle"});
  m.push_back({"n_0_10_end", rend.n_0_10, no_value, "-", "end of unloading"});
  m.push_back({"n_80_90_start", r0.n_80_90, no_value, "-", "contacts with normals 80-90 deg from the horizontal"});
  m.push_back({"n_80_90_50kPa_loading", band(0, 50e3, true), no_value, "-", "mean over 45-55 kPa"});
  m.push_back({"n_80_90_100kPa", top.n_80_90, no_value, "-", "top of the cycle"});
  m.push_back({"n_80_90_end", rend.n_80_90, no_value, "-", "end of unloading"});
  m.push_back({"fn_ratio_h_v_start", fn_ratio_0, no_value, "-",
               "mean fn of normals within 20 deg of x over that within 20 deg of y, initial"});
  m.push_back({"fn_ratio_h_v_end", fn_ratio_1, no_value, "-", "the same after the cycle"});
  for (int c = 0; c < 3; ++c) {
    m.push_back({fmt::format("cycle{}_k0_nc", c + 1), nc[c], no_value, "-", "path (b): mean over 180-200 kPa on loading"});
    m.push_back({fmt::format("cycle{}_k0_unload_50kPa", c + 1), un50[c], no_value, "-", "path (b): 45-55 kPa, unloading"});
    m.push_back({fmt::format("cycle{}_k0_load_50kPa", c + 1), lo50[c], no_value, "-", "path (b): 45-55 kPa, loading"});
  }
  m.push_back({"cycles_k0_nc_spread", nc_spread, no_value, "-", "largest minus smallest of the three"});
  m.push_back({"rate_check_k0_plateau_diff", slow.k0_plateau - a.k0_plateau, no_value, "-", "half rate minus study rate"});
  m.push_back({"rate_check_k0_end_diff", slow.k0_end - a.k0_end, no_value, "-", "same, end of unloading"});
  m.push_back({"rate_check_k0_unload_50kPa_diff", slow.k0_unload_50 - a.k0_unload_50, no_value, "-", "same, 50 kPa unloading"});
  m.push_back({"rate_check_F_end_diff", slow.f_end - a.f_end, no_value, "-", "same, F at rest after the cycle"});
  m.push_back({"rough_plates_k0_plateau_diff", rough.k0_plateau - a.k0_plateau, no_value, "-",
               "plate and bottom with the grains' friction minus smooth"});
  m.push_back({"rough_plates_k0_end_diff", rough.k0_end - a.k0_end, no_value, "-", "same, end of unloading"});
  m.push_back({"rough_plates_F_end_diff", rough.f_end - a.f_end, no_value, "-", "same, F at rest after the cycle"});
  m.push_back({"wall_vs_lw_k0", a.lw_wall_k0, no_value, "-", "mean |K0(walls) - K0(Love-Weber)| over the rows of (a)"});
  m.push_back({"wall_vs_lw_sigma_v", 100 * a.lw_wall_sv, no_value, "%", "mean |plate and bottom - sigma_yy| / sigma_yy"});
  m.push_back({"inertial_number_mean", a.inertial_mean, no_value, "-", "plate, path (a)"});
  m.push_back({"inertial_number_max", a.inertial_max, no_value, "-", "plate, path (a), largest row"});
  m.push_back({"inertial_number_max_three_cycles", cycle_numbers(R.cycles3).inertial_max, no_value, "-", "path (b)"});
  m.push_back({"stress_rate", rate / 1e3, no_value, "kPa/s", "plate target"});
  m.push_back({"eps_v_at_100kPa", 100 * top.eps_v, no_value, "%", "vertical strain at the top of (a)"});
  m.push_back({"eps_v_end", 100 * rend.eps_v, no_value, "%", "after unloading"});
  m.push_back({"porosity_start", R.cycle.initial.porosity, no_value, "-", "at rest before loading"});
  m.push_back({"grains", double(R.sample.grains.size()), thesis::min_grains, "-", "thesis: more than 4000"});
  m.push_back({"dt", R.cycle.dt, no_value, "s", "eps = 0.1 (thesis eq. 2.27)"});

  // --- checks (asserted at both sizes; the shape statements the thesis makes)
  std::vector<Check>& cs = R.checks;
  cs.push_back({"k0_starts_about_1", std::abs(R.cycle.initial.k0 - 1) <= k0_start_tol,
                fmt::format("K0 = {:.3f} at rest before loading (need within {} of 1)", R.cycle.initial.k0, k0_start_tol)});
  cs.push_back({"k0_below_0.7_within_20kPa", std::isfinite(s_drop) && s_drop <= k0_drop_within,
                fmt::format("K0 first below {} at sigma_v = {:.2f} kPa (need <= {:.0f} kPa)", k0_drop, s_drop / 1e3,
                            k0_drop_within / 1e3)});
  {
    bool ok = a.k0_unload_50 > a.k0_load_50;
    std::string d = fmt::format("(a): {:.3f} > {:.3f}", a.k0_unload_50, a.k0_load_50);
    for (int c = 0; c < 3; ++c) {
      ok = ok && un50[c] > lo50[c];
      d += fmt::format("; (b) cycle {}: {:.3f} > {:.3f}", c + 1, un50[c], lo50[c]);
    }
    cs.push_back({"unloading_k0_above_loading_k0", ok, "K0 at 45-55 kPa, unloading > loading: " + d});
  }
  cs.push_back({"nc_k0_same_each_cycle", nc_spread <= nc_spread_max,
                fmt::format("NC K0 of the three cycles {:.3f}, {:.3f}, {:.3f}: spread {:.3f} (need <= {})", nc[0], nc[1],
                            nc[2], nc_spread, nc_spread_max)});
  // reported: the thesis's finer statements
  cs.push_back({"k0_plateau_slightly_below_jaky", a.k0_plateau < jaky30 && a.k0_plateau > jaky30 - 0.1,
                fmt::format("plateau {:.3f}, Jaky {:.3f} (thesis: slightly below; here: within 0.1 below)", a.k0_plateau, jaky30),
                false});
  cs.push_back({"unloading_k0_third_cycle_largest", un50[2] > std::max(un50[0], un50[1]),
                fmt::format("unloading K0 at 50 kPa: {:.3f}, {:.3f}, {:.3f}", un50[0], un50[1], un50[2]), false});
  cs.push_back({"k0_plateau_slight_rise", plateau_slope > 0,
                fmt::format("dK0/d sigma_v over 50-100 kPa: {:+.4f} per 100 kPa (thesis: a slight rise)", plateau_slope), false});
  cs.push_back({"F_start_about_1", std::abs(R.cycle.initial.anisotropy - 1) <= 0.1,
                fmt::format("F = {:.3f} before loading (need within 0.1 of 1)", R.cycle.initial.anisotropy), false});
  cs.push_back({"F_end_above_1", a.f_end > 1, fmt::format("F = {:.3f} at rest after the cycle (thesis: > 1)", a.f_end), false});
  cs.push_back({"F_falls_on_loading", top.anisotropy < R.cycle.initial.anisotropy,
                fmt::format("F {:.3f} before, {:.3f} at 100 kPa (thesis: Phi_xx falls, Phi_yy rises)", R.cycle.initial.anisotropy,
                            top.anisotropy), false});
  cs.push_back({"band_counts_rise_on_loading", top.n_0_10 > r0.n_0_10 && top.n_80_90 > r0.n_80_90,
                fmt::format("0-10 deg: {:.0f} -> {:.0f}; 80-90 deg: {:.0f} -> {:.0f} from 10 to 100 kPa", r0.n_0_10, top.n_0_10,
                            r0.n_80_90, top.n_80_90), false});
  cs.push_back({"normals_80_90_fall_on_unloading", rend.n_80_90 < top.n_80_90,
                fmt::format("80-90 deg: {:.0f} at 100 kPa, {:.0f} at the end (thesis: falls)", top.n_80_90, rend.n_80_90), false});
  cs.push_back({"forces_along_x_grow_over_the_cycle", fn_ratio_1 > fn_ratio_0,
                fmt::format("mean fn near-x over near-y normals {:.3f} -> {:.3f} (thesis Fig. 4.9: the forces of the contacts "
                            "with horizontal normals grow)", fn_ratio_0, fn_ratio_1), false});
  cs.push_back({"quasi_static", a.inertial_max < 1e-3,
                fmt::format("largest inertial number of (a) {:.2e} (need < 1e-3)", a.inertial_max), false});
  cs.push_back({"rate_independent", std::abs(slow.k0_plateau - a.k0_plateau) <= 0.02 && std::abs(slow.k0_end - a.k0_end) <= 0.05,
                fmt::format("half rate: plateau {:+.4f}, end {:+.4f} (need within 0.02 and 0.05)", slow.k0_plateau - a.k0_plateau,
                            slow.k0_end - a.k0_end), false});

  // --- index
  study::Report rep;
  rep.grains = R.sample.grains.size();
  rep.metrics = R.metrics;
  rep.checks = R.checks;
  {
    auto& it = rep.items;
    study::Item k = study::numeric_item(m, "Fig 4.4", "fig_4_4_k0_cycle.png", "k0_plateau", 0.05, false);
    const study::Item ks = study::shape_item(cs, "Fig 4.4", "", {"k0_starts_about_1", "k0_below_0.7_within_20kPa"});
    if (ks.status != "reproduced") k.status = "differs";
    k.note += fmt::format("; Zeng-Ni fit a = {:.3f}, b = {:.3f} (thesis 0.9, 0.8)", R.fit30.a, R.fit30.b);
    it.push_back(k);
    it.push_back(study::shape_item(cs, "Fig 4.5", "fig_4_5_k0_three_cycles.png",
                                   {"nc_k0_same_each_cycle", "unloading_k0_above_loading_k0", "unloading_k0_third_cycle_largest"},
                                   fmt::format("NC K0 {:.3f} / {:.3f} / {:.3f}", nc[0], nc[1], nc[2])));
    it.push_back(study::shape_item(cs, "Fig 4.6", "fig_4_6b_anisotropy.png", {"F_start_about_1", "F_falls_on_loading", "F_end_above_1"},
                                   fmt::format("F {:.3f} -> {:.3f} -> {:.3f}", R.cycle.initial.anisotropy, top.anisotropy, a.f_end)));
    it.push_back(study::shape_item(cs, "Fig 4.7", "fig_4_7_normal_bands.png",
                                   {"band_counts_rise_on_loading", "normals_80_90_fall_on_unloading"}));
    it.push_back(study::shape_item(cs, "Fig 4.8", "fig_4_8b_rose_contacts_after.png", {"F_start_about_1", "F_end_above_1"},
                                   "rose of counts, initial (a) and after the cycle (b)"));
    it.push_back(study::shape_item(cs, "Fig 4.9", "fig_4_9b_rose_fn_after.png", {"forces_along_x_grow_over_the_cycle"},
                                   "rose of mean normal force, initial (a) and after the cycle (b)"));
  }
  draw_figures(R);

  // --- the words
  study::Text& x = rep.text;
  x.title = "Oedometer: K0 through loading-unloading cycles, fabric and forces (thesis 4.3-4.5, Figs 4.4-4.9)";
  const sample::Recipe& rc = R.sample.recipe;
  x.setup = fmt::format(
      "Sample: the biaxial study's recipe (`validation/cell/sample_recipe.hpp`, the same function): Voivret sizes "
      "(a = b = 1) with d in [{:.0f}, {:.0f}] mm, {} grains in a {:.1f} x {:.1f} mm box, isotropic compression at {:.0f} kPa "
      "with mu = 0 and g = 0 (thesis 4.3.2: \"the simulation parameter are taken the same as for the biaxial test\"). "
      "The thesis's \"dmax = 2dmin = 1mm\" reads two ways (d in [0.5, 1] or [1, 2] mm); the catalogue keeps d in [1, 2] mm, "
      "as the biaxial study; the size range only scales the cell, which has more than the REV's grains either way "
      "at full size (not measured here).\n\n"
      "Cell (thesis 4.3.1, Fig. 4.3): the walls of the preparation at their final places; left, right and bottom fixed, "
      "the top a rigid plate servo-controlled to the target vertical stress (gain as the biaxial study, speed capped at an "
      "inertial number of 1e-3 at 10 kPa). All four walls smooth (Table 3.3 stiffness and damping, mu = 0, no rolling "
      "resistance): the thesis makes the side walls smooth; the plate and bottom are our choice, and a sensitivity run of (a) gives them the grains' friction (mu_s 0.5, mu_k 0.4). Grains: Table 3.3, "
      "stick-slip (mu_s = 0.5, mu_k = 0.4), shifted-normal rolling resistance (eq. 4.5-4.6) with psi = 0.5 as the thesis writes it, unless the reading in the header sets another, dt = 0.1 sqrt(m_min / kn) = "
      "{:.3g} s. Friction is switched on and the sample brought to rest under the plate at 10 kPa (plate within 1 %, "
      "unbalanced force ratio below 1e-3) before the first loading; after the path it is brought to rest again at 10 kPa.\n\n"
      "Paths (the thesis gives no rate; ours and its check are our choice): the plate's target moves linearly at "
      "{:.0f} kPa/s: (a) 10 -> 100 -> 10 kPa; the rate check, (a) at {:.0f} kPa/s; (b) three cycles 10 -> 200 -> 10 kPa. "
      "Rows every {:.1f} kPa of target ((b): {:.1f} kPa).\n\n"
      "Measures: K0 = sigma_xx / sigma_yy of the Love-Weber stress (eq. 4.7, symmetric part, grain-grain and grain-wall "
      "contacts over the cell's area) at each row, and from the walls (side walls over the height / plate and bottom over "
      "the width, the mean over the steps since the previous row) as a cross-check. sigma_v = sigma_yy. OCR = the largest "
      "sigma_v so far / sigma_v. Fabric Phi (eq. 4.8) of the grain-grain contacts, F = Phi_xx / Phi_yy. Naming: the thesis "
      "calls a contact whose unit normal is vertical a \"horizontal contact\"; every axis label here says which normal it "
      "means (Phi_xx large: normals along x, the thesis's \"vertical contacts\"). Fig. 4.7: contacts whose normal is within "
      "0-10 deg (normal near x) and 80-90 deg (normal near y) of the horizontal. Roses: 10 deg bins of the normal's direction "
      "over 0-180 deg, mirrored, at rest before loading and after the cycle.\n\n"
      "Formulas (Fig. 4.4): Jaky / Mayne-Kulhawy (eq. 4.3) with phi' = 30 deg (Table 4.1) and with phi = {:.2f} deg "
      "(phi_peak of the biaxial study, read from {}), Zeng-Ni (eq. 4.4) with the thesis's a = 0.9, b = 0.8 and with a, b "
      "fitted by GSL nonlinear least squares (trust region) at phi = 30 deg to the loading rows at sigma_v >= {:.0f} kPa "
      "(OCR = 1; the transition from the isotropic state is no normally consolidated state) and every unloading row.",
      rc.dmin * 1e3, rc.dmax * 1e3, R.sample.grains.size(), R.cycle.width * 1e3, R.cycle.height0 * 1e3, rc.pressure / 1e3,
      R.cycle.dt, rate / 1e3, rate_check_factor * rate / 1e3, rec / 1e3, 2 * rec / 1e3, R.phi_own, R.phi_own_source,
      R.fit_from / 1e3);
  x.results = fmt::format(
      "- **Fig. 4.4** (`fig_4_4_k0_cycle.png`): K0 = {:.3f} at rest before loading, below 0.7 from sigma_v = {:.1f} kPa, "
      "a plateau of {:.3f} over 50-100 kPa (Jaky 1 - sin 30 = 0.5; thesis: slightly below; 1 - sin {:.1f} = {:.3f}), "
      "{:.3f} at 100 kPa; on unloading K0 rises non-linearly to {:.3f} at {:.1f} kPa (OCR {:.2f}; Mayne-Kulhawy at phi = 30: "
      "{:.3f}; Zeng-Ni with the thesis's a, b: {:.3f}), {:.3f} at rest. Zeng-Ni fitted: a = {:.3f} +- {:.3f}, b = {:.3f} +- "
      "{:.3f} (thesis 0.9, 0.8), rms residual {:.4f} over {} rows; at phi = {:.2f}: a = {:.3f}, b = {:.3f}, rms {:.4f}.\n"
      "- **Fig. 4.5** (`fig_4_5_k0_three_cycles.png`): NC K0 at 180-200 kPa {:.3f}, {:.3f}, {:.3f} (spread {:.3f}); "
      "at 50 kPa unloading K0 {:.3f}, {:.3f}, {:.3f} against loading {:.3f}, {:.3f}, {:.3f}.\n"
      "- **Fig. 4.6** (`fig_4_6a_fabric.png`, `fig_4_6b_anisotropy.png`): F = {:.3f} before loading, {:.3f} at 100 kPa, "
      "{:.3f} at the end of unloading, {:.3f} at rest after the cycle.\n"
      "- **Fig. 4.7** (`fig_4_7_normal_bands.png`): normals 0-10 deg from the horizontal: {:.0f} at the start, {:.0f} at "
      "50 kPa, {:.0f} at 100 kPa, {:.0f} at the end; 80-90 deg: {:.0f}, {:.0f}, {:.0f}, {:.0f}.\n"
      "- **Figs. 4.8-4.9** (`fig_4_8a/b_rose_contacts_*.png`, `fig_4_9a/b_rose_fn_*.png`): the mean normal force of the "
      "normals within 20 deg of x over that within 20 deg of y: {:.3f} initially, {:.3f} after the cycle.\n"
      "- Quasi-static: the plate's inertial number is {:.1e} on average and at most {:.1e} over (a); half the rate moves "
      "the plateau by {:+.4f}, the end of unloading by {:+.4f}, F at rest by {:+.4f}. Rough plate and bottom: the "
      "plateau {:+.4f}, the end {:+.4f}, F {:+.4f}. Walls against Love-Weber: |K0 difference| {:.4f} on average, sigma_v "
      "{:.2f} %.",
      R.cycle.initial.k0, s_drop / 1e3, a.k0_plateau, R.phi_own, mayne_kulhawy(R.phi_own, 1.0), top.k0, a.k0_end, rend.syy / 1e3,
      rend.ocr, mayne_kulhawy(thesis::phi_deg, rend.ocr), zeng_ni(thesis::phi_deg, rend.ocr, thesis::zn_a, thesis::zn_b),
      a.k0_rest_end, R.fit30.a, R.fit30.se_a, R.fit30.b, R.fit30.se_b, R.fit30.rms, R.fit30.points, R.phi_own, R.fit_own.a,
      R.fit_own.b, R.fit_own.rms, nc[0], nc[1], nc[2], nc_spread, un50[0], un50[1], un50[2], lo50[0], lo50[1], lo50[2],
      R.cycle.initial.anisotropy, top.anisotropy, rend.anisotropy, a.f_end, r0.n_0_10, band(0, 50e3, false), top.n_0_10,
      rend.n_0_10, r0.n_80_90, band(0, 50e3, true), top.n_80_90, rend.n_80_90, fn_ratio_0, fn_ratio_1, a.inertial_mean,
      a.inertial_max, slow.k0_plateau - a.k0_plateau, slow.k0_end - a.k0_end, slow.f_end - a.f_end,
      rough.k0_plateau - a.k0_plateau, rough.k0_end - a.k0_end, rough.f_end - a.f_end, a.lw_wall_k0, 100 * a.lw_wall_sv);
  // the words follow the numbers: each statement is chosen by the comparison it makes
  const bool below = a.k0_plateau < jaky30, rise = plateau_slope > 0, steeper = R.fit30.b > thesis::zn_b;
  const bool x_band_up = top.n_0_10 > r0.n_0_10, y_band_up = top.n_80_90 > r0.n_80_90, y_band_down = rend.n_80_90 < top.n_80_90;
  const bool f_up = a.f_end > 1, fn_up = fn_ratio_1 > fn_ratio_0;
  x.discussion = fmt::format(
      "The thesis prints no numbers for these figures besides Jaky's 0.5 and the Zeng-Ni a = 0.9, b = 0.8; the comparison "
      "is with its words, and the checks list which of its statements hold here (asserted: K0 starts near 1, drops below "
      "0.7 within 20 kPa, unloading above loading at equal sigma_v, the same NC value each cycle; the others reported).\n\n"
      "- NC plateau: {:.3f}, {:+.3f} from Jaky with the thesis's phi' = 30 deg ({}); with our own phi_peak = {:.2f} deg Jaky gives {:.3f}, within "
      "{:.3f} of the plateau. Our sample is stronger than the thesis's (phi_peak {:.2f} against 29.86 deg in the biaxial "
      "study, with the same rolling law), and K0 follows 1 - sin phi of the sample rather than of Table 4.1. The thesis's "
      "\"slight rise\" on the plateau is {}: dK0/d sigma_v = {:+.3f} per 100 kPa over 50-100 kPa.\n"
      "- Zeng-Ni: the fitted a = {:.3f} (thesis 0.9), b = {:.3f} (thesis 0.8, Mayne-Kulhawy's "
      "eq. 4.3 is b = 1): our unloading K0 grows with OCR {} than the thesis's curve; at the end of unloading eq. 4.4 with the "
      "thesis's a, b gives {:.3f} where we have {:.3f}.\n"
      "- Fabric: the thesis has loading make Phi_yy grow (normals along y, its \"horizontal contacts\"); here F goes from {:.3f} to "
      "{:.3f} at 100 kPa; unloading turns it to {:.3f} ({}). Fig. 4.7: the 80-90 deg band (normals near y) {} on loading "
      "({:.0f} -> {:.0f}) and {} on unloading (to {:.0f}); the 0-10 deg band (normals near x) {} on loading "
      "({:.0f} -> {:.0f}); the thesis has both rising on loading in three stages and the 80-90 band falling on unloading. Its first stage (below 10 kPa) lies below our "
      "starting stress: our sample starts at rest at 10 kPa, as the thesis's preparation says.\n"
      "- Forces (Fig. 4.9): the mean normal force of the normals near x against that of the normals near y goes "
      "{:.3f} -> {:.3f} ({}).\n\n"
      "At smoke size (about 430 grains) the band counts are of about a hundred contacts each, so their stages are noisy; "
      "the full size has ten times more.",
      a.k0_plateau, a.k0_plateau - jaky30,
      below ? "below, as the thesis's \"slightly below\"" : "above, where the thesis has it slightly below", R.phi_own,
      mayne_kulhawy(R.phi_own, 1.0), std::abs(a.k0_plateau - mayne_kulhawy(R.phi_own, 1.0)), R.phi_own,
      rise ? "seen" : "not seen", plateau_slope, R.fit30.a, R.fit30.b, steeper ? "faster" : "more slowly",
      zeng_ni(thesis::phi_deg, rend.ocr, thesis::zn_a, thesis::zn_b), a.k0_end, R.cycle.initial.anisotropy, top.anisotropy,
      a.f_end, f_up ? "> 1, as the thesis" : "not above 1, where the thesis has F > 1", y_band_up ? "grows" : "does not grow",
      r0.n_80_90, top.n_80_90, y_band_down ? "falls" : "does not fall", rend.n_80_90, x_band_up ? "grows" : "does not grow",
      r0.n_0_10, top.n_0_10, fn_ratio_0, fn_ratio_1,
      fn_up ? "the thesis's \"horizontal forces increase substantially\"" : "the thesis has it growing");
  x.regenerate = fmt::format(
      "`dem2d reproduce oedometer --size {} --jobs 2` (sample.h5, the prepared sample, is not committed; "
      "`--reuse-sample` reads it back when its recipe matches).",
      opt.size);
  study::say(opt, fmt::format("oedometer: K0 plateau {:.3f} (Jaky 0.5), end {:.3f}, Zeng-Ni a = {:.3f}, b = {:.3f}, F {:.3f} -> {:.3f}",
                              a.k0_plateau, a.k0_end, R.fit30.a, R.fit30.b, R.cycle.initial.anisotropy, a.f_end));
  return rep;
}

}  // namespace

study::Study study() {
  study::Study s{"oedometer",
                 "oedometer: K0 through one cycle to 100 kPa and three to 200 kPa, fabric, roses, Jaky / Zeng-Ni",
                 "4.3-4.5, Figs 4.4-4.9", run, nullptr};
  s.overlay = {{"fig_4_4_k0_cycle", {"DEM loading (Love-Weber)", "DEM unloading (Love-Weber)"}}};  // K0 against sigma_v
  return s;
}

}  // namespace dem2d::oedometer
