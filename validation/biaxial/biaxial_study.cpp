#include "validation/biaxial/biaxial_study.hpp"
#include "validation/biaxial/biaxial_spec.hpp"

#include "measure/stress_tensor.hpp"
#include "sample/sample_file.hpp"
#include "validation/cell/sample_recipe.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/sample_cache.hpp"

#include <fmt/format.h>
#include <gsl/gsl_fit.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

namespace dem2d::biaxial {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------
// The plan: every parameter of the study, in one place (the report prints them all).
// ---------------------------------------------------------------------------------------

const double* const thesis_sigma3 = thesis::sigma3;
const double* const thesis_sigma1_peak = thesis::sigma1_peak;
constexpr double thesis_phi_peak = thesis::phi_peak;
constexpr double thesis_c = thesis::c;
constexpr double thesis_phi_c = thesis::phi_c;

// The rate check runs the middle confinement at this fraction of the rate (slower: if the
// result does not move, the chosen rate is already in the quasi-static limit).
constexpr double rate_check_factor = 0.5;
// The time-step check halves eps (biaxial_spec.hpp) on the smoke sample.
constexpr double eps_check_factor = 0.5;

struct Plan {
  sample::Recipe recipe;
  double residual_window = 0;
};

Plan plan_for(const std::string& size) { return {cell::recipe_for(size), residual_window}; }

TestSpec base_spec(const std::string& size, double sigma3) { return test_spec_for(size, sigma3); }

// ---------------------------------------------------------------------------------------
// Reductions
// ---------------------------------------------------------------------------------------

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2) return nan_v;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return c1;
}

double rel_diff(double a, double ref) { return std::abs(ref) > 0 ? (a - ref) / std::abs(ref) : nan_v; }

}  // namespace

TestSummary summarise(const TestResult& t, const std::string& role, double residual_window) {
  TestSummary s;
  s.name = t.spec.name;
  s.role = role;
  s.sigma3_target = t.spec.sigma3;
  s.ran_psi = t.ran_psi;
  const auto& rows = t.rows;
  if (rows.empty()) throw InputError(fmt::format("biaxial test '{}': no rows recorded", t.spec.name));
  // peak: the row of largest q (each row is the mean over record_every of strain)
  std::size_t ip = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].q > rows[ip].q) ip = k;
  s.q_peak = rows[ip].q;
  s.eps_a_peak = rows[ip].eps_a;
  s.sigma1_peak = rows[ip].sigma1;
  s.sigma3_peak = rows[ip].sigma3;
  s.phi_mob_peak = measure::mobilised_friction_deg(s.sigma1_peak, s.sigma3_peak);
  // residual window
  const double e_end = rows.back().eps_a;
  s.window_from = e_end - residual_window;
  s.window_to = e_end;
  std::vector<double> we, wq, wv;
  double s1 = 0, s3 = 0;
  for (const auto& r : rows)
    if (r.eps_a >= s.window_from) {
      we.push_back(r.eps_a);
      wq.push_back(r.q);
      wv.push_back(r.eps_v);
      s1 += r.sigma1;
      s3 += r.sigma3;
    }
  const double n = double(we.size());
  s.sigma1_res = s1 / n;
  s.sigma3_res = s3 / n;
  s.q_res = s.sigma1_res - s.sigma3_res;
  double var = 0;
  for (double q : wq) var += (q - s.q_res) * (q - s.q_res);
  s.q_res_sd = n > 1 ? std::sqrt(var / (n - 1)) : 0.0;
  s.phi_mob_res = measure::mobilised_friction_deg(s.sigma1_res, s.sigma3_res);
  s.q_res_slope = slope(we, wq);
  s.eps_v_res_slope = slope(we, wv);
  // volumetric response
  std::size_t iv = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].eps_v < rows[iv].eps_v) iv = k;
  s.eps_v_min = rows[iv].eps_v;
  s.eps_a_at_eps_v_min = rows[iv].eps_a;
  s.eps_v_end = rows.back().eps_v;
  // Dilatancy angle in 2D, with eps_v dilation positive and eps_a compression positive:
  // sin psi = -(d eps_1 + d eps_3) / (d eps_1 - d eps_3) (compression-positive eps_1, eps_3)
  // = r / (2 + r), r = d eps_v / d eps_a, over sliding windows of 1 % axial strain.
  double psi_max = -90;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<double> x, y;
    for (std::size_t j = k; j < rows.size() && rows[j].eps_a <= rows[k].eps_a + 0.01; ++j) {
      x.push_back(rows[j].eps_a);
      y.push_back(rows[j].eps_v);
    }
    if (x.size() < 3 || x.back() - x.front() < 0.009) continue;
    const double r = slope(x, y);
    const double sp = r / (2.0 + r);
    if (std::abs(sp) < 1) psi_max = std::max(psi_max, std::asin(sp) * 180.0 / pi);
  }
  s.dilatancy_max_deg = psi_max;
  double in = 0, lw = 0, dev = 0;
  for (const auto& r : rows) {
    in += r.inertial_number;
    lw += std::abs((r.lw_s1 - r.lw_s2) - r.q);
    dev = std::max(dev, std::abs(r.sigma3 - t.spec.sigma3) / t.spec.sigma3);
  }
  s.inertial_number = in / double(rows.size());
  s.roll_mob_peak = rows[ip].rolling_mob_median;
  s.roll_cap_peak = rows[ip].rolling_at_cap;
  s.fric_mob_peak = rows[ip].friction_mob_median;
  {
    double a = 0, b = 0, c = 0, m = 0;
    for (const auto& r : rows)
      if (r.eps_a >= s.window_from) { a += r.rolling_mob_median; b += r.rolling_at_cap; c += r.friction_mob_median; ++m; }
    s.roll_mob_res = a / m; s.roll_cap_res = b / m; s.fric_mob_res = c / m;
  }
  {
    // forces over the initial width and height: sigma1 W / W0 = sigma1 (1 + eps_l),
    // sigma3 H / H0 = sigma3 (1 - eps_a)
    std::size_t k0 = 0;
    auto q0 = [&](const Row& r) { return r.sigma1 * (1 + r.eps_l) - r.sigma3 * (1 - r.eps_a); };
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (q0(rows[k]) > q0(rows[k0])) k0 = k;
    s.sigma1_peak_initial = rows[k0].sigma1 * (1 + rows[k0].eps_l);
    s.sigma3_peak_initial = rows[k0].sigma3 * (1 - rows[k0].eps_a);
    s.phi_mob_peak_initial = measure::mobilised_friction_deg(s.sigma1_peak_initial, s.sigma3_peak_initial);
  }
  s.lw_vs_wall_q = s.q_peak > 0 ? lw / double(rows.size()) / s.q_peak : nan_v;
  s.sigma3_max_dev = dev;
  return s;
}

namespace {

// ---------------------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------------------

struct Job {
  const sample::Prepared* sample;
  TestSpec spec;
  std::string role;
  double cost;  // relative, to start the longest first
};

std::vector<TestResult> run_jobs(const std::vector<Job>& jobs, const Options& o) {
  return study::run_pool<TestResult>(
      jobs, o.jobs, [](const Job& j) { return j.cost; },
      [&](const Job& j) {
        study::say(o, fmt::format("biaxial: start {} ({}, {} grains)", j.spec.name, j.role, j.sample->grains.size()));
        TestResult r = run_test(*j.sample, j.spec, o.patch, [&](const std::string& m) { study::say(o, "  " + m); });
        study::say(o, fmt::format("biaxial: done {} ({}): {} + {} steps, {:.1f} s", j.spec.name, j.role,
                                  r.consolidation.steps, r.shear_steps, r.wall_s));
        return r;
      });
}

// ---------------------------------------------------------------------------------------
// The smoke assertions: the qualitative shape of a dense sand, and a rolling law that acts.
// ---------------------------------------------------------------------------------------

// A distinct peak: q_peak at least 10 % above the residual mean, well beyond the scatter
// of the interval-mean rows of a few hundred grains.
constexpr double peak_margin = 1.10;
// Contraction: the volumetric strain (dilation positive) first goes below -1e-4 (the wall
// positions resolve strains far smaller; 1e-4 is about the elastic contraction the step
// from the isotropic state would give); dilation: it ends above zero (net dilation).
constexpr double contraction_min = -1e-4;
// phi_peak between 20 and 40 degrees, cohesion near zero: |c| below 10 % of the
// lowest confining stress.
constexpr double phi_lo = 20.0, phi_hi = 40.0, c_rel_max = 0.10;
// A rolling law that acts loads the contacts' rolling springs as friction loads the tangential
// ones: at the peak the median contact carries a good part of its cap lambda Fn (about 0.7
// on the smoke sample). A torque that only damps the spin, as a cap scaling like I w / dt
// does, leaves the median at a few percent; no rolling law leaves none.
constexpr double rolling_mob_median_min = 0.3;

std::vector<Check> evaluate_checks(const StudyResult& r) {
  std::vector<Check> cs;
  for (const auto& s : r.summaries) {
    if (s.role != "main") continue;
    cs.push_back({"peak_above_residual_" + s.name, s.q_peak >= peak_margin * s.q_res,
                  fmt::format("q_peak = {:.1f} kPa, q_res = {:.1f} kPa (need q_peak >= {:.2f} q_res)",
                              s.q_peak / 1e3, s.q_res / 1e3, peak_margin)});
    cs.push_back({"contraction_then_dilation_" + s.name,
                  s.eps_v_min < contraction_min && s.eps_v_end > 0,
                  fmt::format("eps_v min {:+.4f} at eps_a {:.4f}, end {:+.4f} (need min < {}, end > 0)",
                              s.eps_v_min, s.eps_a_at_eps_v_min, s.eps_v_end, contraction_min)});
  }
  // The rolling resistance acts (thesis eq. 4.5-4.6): at the peak of the 100 kPa test a good
  // part of the loaded contacts roll at their cap lambda Fn, and removing it (psi = 0) lowers
  // the mobilised friction by more than the scatter of a sample (1 deg). Both fail when the
  // rolling law is off or acts only as a weak damper.
  {
    const TestSummary *ref = nullptr, *nr = nullptr;
    for (const auto& s : r.summaries) {
      if (s.role == "psi_0") nr = &s;
      if (s.role == "main" && s.name == "s3_100kPa") ref = &s;
    }
    if (ref && nr) {
      cs.push_back({"rolling_torques_near_their_cap", ref->roll_mob_peak >= rolling_mob_median_min,
                    fmt::format("100 kPa, at the peak: median |M| / (lambda Fn) {:.2f} over the loaded grain-grain "
                                "contacts, {:.1f} % at the cap (need a median >= {})",
                                ref->roll_mob_peak, 100 * ref->roll_cap_peak, rolling_mob_median_min)});
      cs.push_back({"rolling_resistance_strengthens",
                    ref->phi_mob_peak >= nr->phi_mob_peak + 1.0,
                    fmt::format("100 kPa: phi_mob at the peak {:.2f} deg with psi = {}, {:.2f} deg with psi = 0 (need "
                                "at least 1 deg more with rolling resistance)",
                                ref->phi_mob_peak, ref->ran_psi, nr->phi_mob_peak)});
    }
  }
  cs.push_back({"phi_peak_in_range", r.peak.phi_deg >= phi_lo && r.peak.phi_deg <= phi_hi,
                fmt::format("phi_peak = {:.2f} deg (need {} to {})", r.peak.phi_deg, phi_lo, phi_hi)});
  const double c_max = c_rel_max * thesis_sigma3[0];
  cs.push_back({"cohesion_near_zero", std::abs(r.peak.c) <= c_max,
                fmt::format("c = {:.2f} kPa (need |c| <= {:.1f} kPa)", r.peak.c / 1e3, c_max / 1e3)});
  return cs;
}

// The thesis's figures and tables this study draws, for the index (reports/README.md).
// Tolerances: 10 % on a stress, 2 deg on a friction angle (about the spread of the thesis's
// own readings: 29.86 in the text, 30 in Table 3.5, 30.57 from Table 3.4 at 100 kPa).
std::vector<study::Item> index_items(const StudyResult& r) {
  std::vector<study::Item> it;
  std::vector<std::string> shape;
  for (const auto& c : r.checks)
    if (c.name.rfind("contraction_then_dilation_", 0) == 0 || c.name.rfind("peak_above_residual_", 0) == 0)
      shape.push_back(c.name);
  it.push_back(study::shape_item(r.checks, "Fig 3.16", "fig_3_16_gsd.png", {},
                                 fmt::format("Voivret sizes, KS distance {:.4f}", r.sample.ks_distance)));
  it.push_back(study::shape_item(r.checks, "Fig 3.17", "report.md", {}, "a diagram: our set-up is in report.md"));
  it.push_back(study::shape_item(r.checks, "Fig 3.18", "fig_3_18_rotation_end.png", {}, "grain rotations at the end"));
  it.push_back(study::numeric_item(r.metrics, "Fig 3.19", "fig_3_19_q_axial.png", "q_peak_s3_100kPa", 0.10, true));
  {
    study::Item v = study::numeric_item(r.metrics, "Fig 3.20", "fig_3_20_volumetric_axial.png", "phi_peak", 2.0, false);
    const study::Item s = study::shape_item(r.checks, "Fig 3.20", "", shape);
    if (s.status != "reproduced") v.status = "differs";
    v.note += s.status == "reproduced" ? "; peak then softening, contraction then dilation" : "; " + s.note;
    it.push_back(v);
  }
  it.push_back(study::numeric_item(r.metrics, "Table 3.4", "report.md", "sigma1_peak_s3_100kPa", 0.10, true));
  it.push_back(study::numeric_item(r.metrics, "Table 3.5", "report.md", "phi_peak", 2.0, false));
  return it;
}

std::vector<Metric> make_metrics(const StudyResult& r) {
  std::vector<Metric> m;
  auto kpa = [](double v) { return v / 1e3; };
  for (const auto& s : r.summaries) {
    if (s.role != "main") continue;
    double th_s1 = nan_v, th_s3 = nan_v;
    for (int k = 0; k < 3; ++k)
      if (std::abs(thesis_sigma3[k] - s.sigma3_target) < 1.0) { th_s1 = thesis_sigma1_peak[k]; th_s3 = thesis_sigma3[k]; }
    const std::string tag = s.name;  // s3_50kPa
    m.push_back({"sigma1_peak_" + tag, kpa(s.sigma1_peak), kpa(th_s1), "kPa", "Table 3.4"});
    m.push_back({"q_peak_" + tag, kpa(s.q_peak), kpa(th_s1 - th_s3), "kPa", "Table 3.4: sigma1 - sigma3"});
    m.push_back({"phi_mob_peak_" + tag, s.phi_mob_peak, measure::mobilised_friction_deg(th_s1, th_s3), "deg",
                 "asin(q / (sigma1 + sigma3)), thesis eq. 1.6 on Table 3.4"});
    m.push_back({"eps_a_peak_" + tag, 100 * s.eps_a_peak, nan_v, "%", "axial strain at peak"});
    m.push_back({"q_res_" + tag, kpa(s.q_res), nan_v, "kPa", "mean over the residual window"});
    m.push_back({"phi_mob_res_" + tag, s.phi_mob_res, nan_v, "deg", "residual mobilised friction"});
    m.push_back({"q_res_slope_" + tag, kpa(s.q_res_slope) / 100, nan_v, "kPa per %", "dq/d eps_a over the window"});
    m.push_back({"eps_v_min_" + tag, 100 * s.eps_v_min, nan_v, "%", "largest contraction (dilation positive)"});
    m.push_back({"eps_v_end_" + tag, 100 * s.eps_v_end, nan_v, "%", "volumetric strain at the end"});
    m.push_back({"dilatancy_max_" + tag, s.dilatancy_max_deg, nan_v, "deg", "largest dilatancy angle"});
    m.push_back({"inertial_number_" + tag, s.inertial_number, nan_v, "-", "mean over the test"});
  }
  m.push_back({"phi_peak", r.peak.phi_deg, thesis_phi_peak, "deg", "envelope tangent to the peak circles"});
  m.push_back({"c_peak", kpa(r.peak.c), thesis_c, "kPa", "cohesion of that envelope"});
  m.push_back({"phi_c", r.residual.phi_deg, thesis_phi_c, "deg", "envelope of the residual circles (Table 5.3)"});
  m.push_back({"c_res", kpa(r.residual.c), nan_v, "kPa", "cohesion of the residual envelope"});
  m.push_back({"phi_peak_c0", r.phi_peak_c0, thesis_phi_peak, "deg", "peak envelope with c = 0 imposed"});
  m.push_back({"phi_c_c0", r.phi_res_c0, thesis_phi_c, "deg", "residual envelope with c = 0 imposed"});
  // rate and time-step checks: relative differences of the check run to its reference
  auto find = [&](const std::string& role, const std::string& name) -> const TestSummary* {
    for (const auto& s : r.summaries)
      if (s.role == role && s.name == name) return &s;
    return nullptr;
  };
  for (const char* role : {"rate_check", "eps_check"}) {
    for (const auto& c : r.summaries) {
      if (c.role != role) continue;
      const TestSummary* ref = find("main", c.name);
      if (!ref) continue;
      const std::string p = std::string(role) + "_";
      m.push_back({p + "q_peak_rel_diff", 100 * rel_diff(c.q_peak, ref->q_peak), nan_v, "%", c.name});
      m.push_back({p + "q_res_rel_diff", 100 * rel_diff(c.q_res, ref->q_res), nan_v, "%", c.name});
      m.push_back({p + "phi_mob_peak_diff", c.phi_mob_peak - ref->phi_mob_peak, nan_v, "deg", c.name});
      m.push_back({p + "eps_v_end_diff", 100 * (c.eps_v_end - ref->eps_v_end), nan_v, "% (strain)", c.name});
    }
  }
  for (const char* role : {"psi_0", "psi_1", "lever_own", "rough_platens", "sens_no_stick_slip", "literal"})
    for (const auto& c : r.summaries) {
      if (c.role != role) continue;
      const bool small = std::string(role) == "sens_no_stick_slip";
      const TestSummary* ref = small ? find("small_ref", c.name) : nullptr;
      if (!ref) ref = find("main", c.name);
      if (!ref) continue;
      const std::string p = std::string(role) + "_";
      const std::string where = c.name + (small && r.options.size == "full" ? ", smoke sample" : "");
      m.push_back({p + "phi_mob_peak", c.phi_mob_peak, nan_v, "deg", where});
      m.push_back({p + "phi_mob_res", c.phi_mob_res, nan_v, "deg", where});
      m.push_back({p + "q_peak_rel_diff", 100 * rel_diff(c.q_peak, ref->q_peak), nan_v, "%", "against R1"});
      m.push_back({p + "phi_mob_peak_diff", c.phi_mob_peak - ref->phi_mob_peak, nan_v, "deg", "against R1"});
      m.push_back({p + "phi_mob_res_diff", c.phi_mob_res - ref->phi_mob_res, nan_v, "deg", "against R1"});
      m.push_back({p + "rolling_at_cap_peak", 100 * c.roll_cap_peak, nan_v, "%", "contacts at lambda Fn, peak"});
    }
  for (const auto& s : r.summaries) {
    if (s.role != "main") continue;
    m.push_back({"rolling_at_cap_peak_" + s.name, 100 * s.roll_cap_peak, nan_v, "%",
                 "loaded grain-grain contacts at |M| = lambda Fn, at the peak"});
    m.push_back({"rolling_mob_median_peak_" + s.name, s.roll_mob_peak, nan_v, "-", "median |M| / (lambda Fn), peak"});
    m.push_back({"rolling_at_cap_res_" + s.name, 100 * s.roll_cap_res, nan_v, "%", "same, residual window mean"});
    m.push_back({"rolling_mob_median_res_" + s.name, s.roll_mob_res, nan_v, "-", "median |M| / (lambda Fn), residual"});
    m.push_back({"friction_mob_median_peak_" + s.name, s.fric_mob_peak, nan_v, "-", "median |Ft| / (mu_s Fn), peak"});
    m.push_back({"phi_mob_peak_initial_" + s.name, s.phi_mob_peak_initial, nan_v, "deg",
                 "stresses on the initial width and height"});
  }
  m.push_back({"phi_peak_initial", r.peak_initial.phi_deg, thesis_phi_peak, "deg",
               "peak envelope, stresses on the initial dimensions"});
  m.push_back({"c_peak_initial", kpa(r.peak_initial.c), thesis_c, "kPa", "its cohesion"});
  for (std::size_t k = 0; k < r.phi_c_strains.size(); ++k)
    m.push_back({fmt::format("phi_c_at_{:.0f}pct", 100 * r.phi_c_strains[k]), r.phi_c_at_strain[k], thesis_phi_c, "deg",
                 "envelope of the circles at this axial strain (mean over +-1 %)"});
  m.push_back({"grains", double(r.sample.grains.size()), thesis::min_grains, "-", "thesis: more than 4000"});
  m.push_back({"porosity_10kPa", r.sample.porosity, nan_v, "-", "after the isotropic compression"});
  m.push_back({"coordination_10kPa", r.sample.coordination, nan_v, "-", "Z = 2 Nc / N"});
  return m;
}

}  // namespace

study::Study study() {
  study::Study s{"biaxial", "conventional biaxial compression at sigma_3 = 50, 100, 150 kPa, Mohr-Coulomb envelopes",
                 "3.7, Figs 3.16-3.20, Tables 3.4-3.5, phi_c of Table 5.3", run, nullptr};
  s.overlay = {{"fig_3_19_q_axial", {}}, {"fig_3_20_volumetric_axial", {}}};  // q and eps_v against eps_a
  return s;
}

study::Report run(const Options& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();

  StudyResult R;
  R.options = opt;
  const Plan plan = plan_for(opt.size);
  R.residual_window = plan.residual_window;

  // The preparation runs on one thread: at a few thousand grains two OpenMP threads gain
  // little on free cores and lose up to 16x when another process holds a core
  // (cli/threads_option.hpp); the sample is the same bits on any thread count.
  omp_set_num_threads(1);
  {
    study::SampleUse u = study::prepared_sample(plan.recipe, opt.out + "/sample.h5", opt, "biaxial");
    R.sample = std::move(u.sample);
    R.sample_reused = u.reused;
    R.prep_wall_s = u.wall_s;
  }
  const bool full = opt.size == "full";
  const Plan smoke_plan = plan_for("smoke");
  if (full && !opt.headline_only) {
    study::SampleUse u = study::prepared_sample(smoke_plan.recipe, opt.out + "/sample_eps_check.h5", opt, "biaxial");
    R.smoke_sample = std::move(u.sample);
    R.smoke_prep_wall_s = u.wall_s;
    R.has_separate_eps_sample = true;
  }

  std::vector<Job> jobs;
  for (double s3 : thesis::sigma3) jobs.push_back({&R.sample, base_spec(opt.size, s3), "main", s3 / 1e5});
  // A calibration iterate needs the three main tests only (phi_peak, phi_c, the sigma_1 peaks).
  if (!opt.headline_only) {
  {
    TestSpec s = base_spec(opt.size, thesis_sigma3[1]);
    s.strain_rate *= rate_check_factor;
    jobs.push_back({&R.sample, s, "rate_check", 1.0 / rate_check_factor});
  }
  // The readings the thesis leaves open and the checks, on the study's own sample at the
  // middle confinement (R1 = the main 100 kPa test): the time step halved, psi = 0 (R0,
  // chapter 3 read literally: no rolling resistance), psi = 1, each grain's own radius as
  // the lever of eq. 4.6 (R1b), and rough platens (wall friction = grain friction).
  {
    TestSpec s = base_spec(opt.size, thesis_sigma3[1]);
    s.eps *= eps_check_factor;
    s.own_keys = {"time_step.eps"};
    jobs.push_back({&R.sample, s, "eps_check", 1.0 / eps_check_factor});
  }
  for (double psi : {0.0, 1.0}) {
    TestSpec s = base_spec(opt.size, thesis_sigma3[1]);
    s.grain_contact.rolling.psi = psi;
    s.own_keys = {"materials.sand.psi"};
    jobs.push_back({&R.sample, s, psi == 0.0 ? "psi_0" : "psi_1", 1.0});
  }
  {
    TestSpec s = base_spec(opt.size, thesis_sigma3[1]);
    s.lever = RollingLeverKind::own;
    s.own_keys = {"model.rolling_lever"};
    jobs.push_back({&R.sample, s, "lever_own", 1.0});
    TestSpec u = base_spec(opt.size, thesis_sigma3[1]);
    u.rough_platens = true;
    jobs.push_back({&R.sample, u, "rough_platens", 1.0});
  }
  // mu_k = mu_s = 0.5 (the stick-slip law is then the visco-elastic, Coulomb-capped law): on
  // the smoke sample at the full size (what the tooth of eq. 3.8 adds)
  const sample::Prepared* small_sample = full ? &R.smoke_sample : &R.sample;
  const double small = full ? double(R.smoke_sample.grains.size()) / double(R.sample.grains.size()) : 1.0;
  {
    if (full) jobs.push_back({small_sample, base_spec(full ? std::string("smoke") : opt.size, thesis_sigma3[1]), "small_ref", small});
    TestSpec u = base_spec(full ? std::string("smoke") : opt.size, thesis_sigma3[1]);
    u.grain_contact.tangential.mu_k = u.grain_contact.tangential.mu_s;
    u.own_keys = {"materials.sand.mu_k"};
    jobs.push_back({small_sample, u, "sens_no_stick_slip", small});
  }
  // Eq. 4.5 read literally (M = -lambda Fn sign(w'), no history) at this reading's psi: the
  // consolidation ends at the looser criterion the law needs (TestSpec::unbalanced_tolerance).
  {
    TestSpec s = base_spec(opt.size, thesis_sigma3[1]);
    s.rolling = RollingLawKind::shifted_normal_literal;
    s.own_keys = {"model.rolling"};
    jobs.push_back({&R.sample, s, "literal", 1.0});
  }
  }
  // Peak and end pictures come with every test; the end state of the middle test is the
  // Fig. 3.18 picture.
  R.tests = run_jobs(jobs, opt);
  for (std::size_t k = 0; k < jobs.size(); ++k) R.summaries.push_back(summarise(R.tests[k], jobs[k].role, plan.residual_window));

  std::vector<cell::Circle> pk, rs;
  for (const auto& s : R.summaries)
    if (s.role == "main") {
      pk.push_back({s.sigma1_peak, s.sigma3_peak});
      rs.push_back({s.sigma1_res, s.sigma3_res});
    }
  R.peak = cell::fit_envelope(pk);
  R.residual = cell::fit_envelope(rs);
  {
    std::vector<cell::Circle> pi;
    for (const auto& s : R.summaries)
      if (s.role == "main") pi.push_back({s.sigma1_peak_initial, s.sigma3_peak_initial});
    R.peak_initial = cell::fit_envelope(pi);
    // phi_c read at fixed axial strains: circles of the mean stresses over eps +- 1 %
    for (double e : {0.10, 0.15, 0.20, 0.30}) {
      std::vector<cell::Circle> cs;
      for (std::size_t k = 0; k < R.summaries.size(); ++k) {
        if (R.summaries[k].role != "main") continue;
        double s1 = 0, s3 = 0, n = 0;
        for (const auto& row : R.tests[k].rows)
          if (std::abs(row.eps_a - e) <= 0.01) { s1 += row.sigma1; s3 += row.sigma3; ++n; }
        if (n > 0) cs.push_back({s1 / n, s3 / n});
      }
      if (cs.size() >= 2) {
        R.phi_c_strains.push_back(e);
        R.phi_c_at_strain.push_back(cell::fit_envelope(cs).phi_deg);
      }
    }
  }
  R.phi_peak_c0 = cell::fit_phi_cohesionless_deg(pk);
  R.phi_res_c0 = cell::fit_phi_cohesionless_deg(rs);
  R.checks = evaluate_checks(R);
  R.metrics = make_metrics(R);
  study::Report rep;
  rep.grains = R.sample.grains.size();
  rep.metrics = R.metrics;
  rep.checks = R.checks;
  rep.items = index_items(R);
  // the figures and the words; the layer adds the header, the tables and the checks
  rep.text = write_report(R, std::chrono::duration<double>(clock::now() - t0).count());
  study::say(opt, fmt::format("biaxial: phi_peak = {:.2f} deg (thesis {}), c = {:.2f} kPa, phi_c = {:.2f} deg (thesis {})",
                              R.peak.phi_deg, thesis_phi_peak, R.peak.c / 1e3, R.residual.phi_deg, thesis_phi_c));
  return rep;
}

}  // namespace dem2d::biaxial
