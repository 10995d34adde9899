#include "validation/stress_path/stress_path_study.hpp"

#include "measure/stress_tensor.hpp"
#include "sample/sample_file.hpp"
#include "validation/biaxial/biaxial_spec.hpp"
#include "validation/cell/sample_recipe.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/sample_cache.hpp"
#include "validation/study/summary_reader.hpp"
#include "validation/wall/rankine.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

namespace dem2d::stress_path {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------
// The plan
// ---------------------------------------------------------------------------------------

// BUCT (thesis 5.9.2 gives no rate): the lateral target falls by sigma_0 in 0.5 s. Failure
// comes near sigma_3 = K_a sigma_0 (about 0.3 sigma_0), after about 0.35 s, about three
// times the CBCT's time to its peak; past it the lateral walls move out at most at the
// CBCT's strain rate (validation/biaxial/biaxial_spec.hpp), so both paths deform at most equally fast.
constexpr double unloading_rate = 2.0;  // [1/s]
// A floor on the target that failure always comes well above (K_a of phi < 64 deg).
constexpr double lateral_floor = 0.05;
// The rate check: the thesis set's middle test at half the unloading rate and half the cap.
constexpr double rate_check_factor = 0.5;
// The walls stop following their target when the measured sigma_3 is this far above it
// (the interval-mean rows scatter by about 1 % of sigma_0 on the smoke sample).
constexpr double flow_margin = 0.02;

double max_lateral_strain_for(const std::string& size) { return size == "full" ? 0.15 : 0.10; }

biaxial::TestSpec buct_spec(const std::string& size, double sigma0) {
  biaxial::TestSpec s = biaxial::test_spec_for(size, sigma0);
  s.name = fmt::format("buct_{:.0f}kPa", sigma0 / 1e3);
  s.path = biaxial::StressPath::lateral_unloading;
  s.unloading_rate = unloading_rate;
  s.lateral_floor = lateral_floor;
  s.max_lateral_strain = max_lateral_strain_for(size);
  return s;
}

std::string rows_word(std::size_t n) { return fmt::format("{} row{}", n, n == 1 ? "" : "s"); }

double rel_diff(double a, double ref) { return std::abs(ref) > 0 ? (a - ref) / std::abs(ref) : nan_v; }

// Rankine (thesis eqs. 5.4, 5.6; validation/wall/rankine.hpp): K_p = 1 / K_a.
using wall::rankine_ka;

Envelope fit_or_nan(const std::vector<Circle>& cs) {
  std::vector<Circle> ok;
  for (const auto& c : cs)
    if (std::isfinite(c.s1) && std::isfinite(c.s3)) ok.push_back(c);
  Envelope e;
  e.phi_deg = e.c = e.phi_se_deg = e.c_se = e.r2 = nan_v;
  if (ok.size() < 2) return e;
  try {
    return cell::fit_envelope(ok);
  } catch (const InputError&) {
    return e;
  }
}

}  // namespace

const std::vector<FailureChoice>& failure_choices() {
  static const std::vector<FailureChoice> c = {
      {"q_max", "the row of largest q", 0.0},
      {"flow", "where the walls stop following their falling target (stress control ends)", 0.0},
      {"eps_l_2pct", "mean over eps_l = 2 +- 0.5 %", 0.02},
      {"eps_l_5pct", "mean over eps_l = 5 +- 0.5 %", 0.05},
      {"eps_l_10pct", "mean over eps_l = 10 +- 0.5 % (the end of the smoke test)", 0.10},
  };
  return c;
}

BuctSummary summarise_buct(const TestResult& t, const std::string& set) {
  const auto& rows = t.rows;
  if (rows.empty()) throw InputError(fmt::format("stress-path test '{}': no rows recorded", t.spec.name));
  BuctSummary s;
  s.name = t.spec.name;
  s.set = set;
  s.sigma0 = t.spec.sigma3;
  std::size_t im = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k].q > rows[im].q) im = k;
  const auto& m = rows[im];
  s.q_max = m.q;
  s.s1_at_max = m.sigma1;
  s.s3_at_max = m.sigma3;
  s.eps_l_at_max = m.eps_l;
  s.eps_a_at_max = m.eps_a;
  s.target_at_max = m.target3;
  s.phi_mob_max = measure::mobilised_friction_deg(m.sigma1, m.sigma3);
  s.fric_mob = m.friction_mob_median;
  s.roll_mob = m.rolling_mob_median;
  s.roll_cap = m.rolling_at_cap;
  s.sliding = m.sliding_fraction;
  s.eps_l_flow = s.s1_flow = s.s3_flow = nan_v;
  for (const auto& r : rows)
    if (r.sigma3 - r.target3 > flow_margin * s.sigma0) {
      s.eps_l_flow = r.eps_l;
      s.s1_flow = r.sigma1;
      s.s3_flow = r.sigma3;
      break;
    }
  for (const auto& fc : failure_choices()) {
    if (fc.key == "q_max") { s.circles.push_back({s.s1_at_max, s.s3_at_max}); continue; }
    if (fc.key == "flow") { s.circles.push_back({s.s1_flow, s.s3_flow}); continue; }
    double a = 0, b = 0, n = 0;
    for (const auto& r : rows)
      if (std::abs(r.eps_l - fc.eps_l) <= 0.005) { a += r.sigma1; b += r.sigma3; ++n; }
    s.circles.push_back(n > 0 ? Circle{a / n, b / n} : Circle{nan_v, nan_v});
  }
  s.eps_v_min = rows.front().eps_v;
  std::size_t after = 0, dil = 0;
  std::size_t post = 0;
  for (const auto& r : rows) {
    s.eps_v_min = std::min(s.eps_v_min, r.eps_v);
    const double dev = std::abs(r.sigma1 - s.sigma0) / s.sigma0;
    if (!(r.eps_l >= s.eps_l_flow)) {  // before the flow point (all rows when there is none)
      s.sigma1_max_dev = std::max(s.sigma1_max_dev, dev);
    } else {
      ++post;
      s.sigma1_dev_post_mean += dev;
      s.sigma1_dev_post_max = std::max(s.sigma1_dev_post_max, dev);
      s.sigma1_rows_post_above_5pct += dev > 0.05;
    }
    if (std::isfinite(r.inertial_number)) s.inertial_max = std::max(s.inertial_max, r.inertial_number);
    if (r.eps_l > 0.002) { ++after; dil += r.eps_v > 0; }
  }
  s.dilating_fraction = after ? double(dil) / double(after) : nan_v;
  if (post) s.sigma1_dev_post_mean /= double(post);
  s.eps_v_end = rows.back().eps_v;
  s.eps_l_end = rows.back().eps_l;
  s.eps_a_end = rows.back().eps_a;
  double qe = 0, n = 0;
  for (const auto& r : rows)
    if (r.eps_l >= s.eps_l_end - 0.02) { qe += r.q; ++n; }
  s.q_end = qe / n;  // n >= 1: the last row
  return s;
}

namespace {

// ---------------------------------------------------------------------------------------
// Running
// ---------------------------------------------------------------------------------------

struct Job {
  biaxial::TestSpec spec;
  std::string set;  // "cbct", "own", "thesis", "rate_check"
  double cost;
};

std::vector<TestResult> run_jobs(const std::vector<Job>& jobs, const sample::Prepared& smp, const study::Options& o) {
  return study::run_pool<TestResult>(
      jobs, o.jobs, [](const Job& j) { return j.cost; },
      [&](const Job& j) {
        study::say(o, fmt::format("stress_path: start {} ({}, {} grains)", j.spec.name, j.set, smp.grains.size()));
        TestResult r = biaxial::run_test(smp, j.spec, o.patch, [&](const std::string& m) { study::say(o, "  " + m); });
        study::say(o, fmt::format("stress_path: done {} ({}): {} + {} steps, {:.1f} s", j.spec.name, j.set,
                                  r.consolidation.steps, r.shear_steps, r.wall_s));
        return r;
      });
}

// The sample: ours when kept (--reuse-sample), else the biaxial study's beside this report
// when it holds the same recipe (thesis 5.9.2: "the same samples"), else prepared.
study::SampleUse sample_for(const study::Options& opt) {
  const sample::Recipe rc = cell::recipe_for(opt.size);
  const std::string own = opt.out + "/sample.h5";
  const std::string theirs =
      (std::filesystem::path(opt.out) / ".." / "biaxial" / "sample.h5").lexically_normal().string();
  if (opt.reuse_sample && !std::filesystem::exists(own) && std::filesystem::exists(theirs)) {
    sample::Prepared p = sample::load_sample(theirs);
    if (sample::same_recipe(p.recipe, rc)) {
      study::say(opt, fmt::format("stress_path: reusing the biaxial study's sample {} ({} grains)", theirs,
                                  p.grains.size()));
      study::SampleUse u;
      u.reused = true;
      u.wall_s = p.wall_s;
      u.sample = std::move(p);
      return u;
    }
  }
  return study::prepared_sample(rc, own, opt, "stress_path");
}

// ---------------------------------------------------------------------------------------
// Metrics, checks, index rows
// ---------------------------------------------------------------------------------------

const BuctSummary* find_buct(const StudyResult& R, const std::string& set, std::size_t k) {
  std::size_t n = 0;
  for (const auto& s : R.buct_sum)
    if (s.set == set && n++ == k) return &s;
  return nullptr;
}

std::vector<study::Metric> make_metrics(const StudyResult& R) {
  std::vector<study::Metric> m;
  auto kpa = [](double v) { return v / 1e3; };
  const auto& fcs = failure_choices();
  // Table 5.3
  m.push_back({"phi_buct", R.buct_own[0].phi_deg, thesis::buct_phi, "deg",
               fmt::format("BUCT envelope, our sigma_0, failure at q_max; se {:.2f} deg", R.buct_own[0].phi_se_deg)});
  m.push_back({"c_buct", kpa(R.buct_own[0].c), 0.0, "kPa", fmt::format("its cohesion; se {:.2f} kPa", kpa(R.buct_own[0].c_se))});
  m.push_back({"phi_buct_thesis_sigma0", R.buct_thesis[0].phi_deg, thesis::buct_phi, "deg",
               fmt::format("BUCT from 153 / 307 / 452 kPa, failure at q_max; se {:.2f} deg", R.buct_thesis[0].phi_se_deg)});
  m.push_back({"c_buct_thesis_sigma0", kpa(R.buct_thesis[0].c), 0.0, "kPa", "its cohesion"});
  for (std::size_t k = 1; k < fcs.size(); ++k) {
    m.push_back({"phi_buct_" + fcs[k].key, R.buct_own[k].phi_deg, thesis::buct_phi, "deg",
                 "our sigma_0, failure: " + fcs[k].what});
    m.push_back({"phi_buct_thesis_sigma0_" + fcs[k].key, R.buct_thesis[k].phi_deg, thesis::buct_phi, "deg",
                 "thesis sigma_0, failure: " + fcs[k].what});
  }
  m.push_back({"eps_l_at_thesis_phi_buct", 100 * R.eps_l_at_thesis_phi, nan_v, "%",
               "lateral strain at which our BUCT envelope (read at fixed eps_l) first reaches 25 deg"});
  m.push_back({"phi_cbct_peak", R.cbct_peak.phi_deg, thesis::cbct_phi_peak, "deg",
               fmt::format("CBCT peak envelope; se {:.2f} deg", R.cbct_peak.phi_se_deg)});
  m.push_back({"c_cbct_peak", kpa(R.cbct_peak.c), 0.0, "kPa", "its cohesion"});
  m.push_back({"phi_cbct_c", R.cbct_residual.phi_deg, thesis::cbct_phi_c, "deg",
               fmt::format("CBCT residual envelope (last 10 % of axial strain); se {:.2f} deg", R.cbct_residual.phi_se_deg)});
  m.push_back({"c_cbct_c", kpa(R.cbct_residual.c), 0.0, "kPa", "its cohesion"});
  // the tests
  for (std::size_t k = 0; k < R.cbct_sum.size(); ++k) {
    const auto& s = R.cbct_sum[k];
    m.push_back({"sigma1_peak_" + s.name, kpa(s.sigma1_peak), kpa(thesis::sigma0[k]), "kPa",
                 "CBCT sigma_1 at the peak: the BUCT's sigma_0 (Table 3.4)"});
    m.push_back({"eps_v_end_" + s.name, 100 * s.eps_v_end, nan_v, "%", "CBCT volumetric strain at the end"});
  }
  for (const auto& s : R.buct_sum) {
    const std::string t = s.set + "_" + s.name;
    m.push_back({"q_max_" + t, kpa(s.q_max), nan_v, "kPa", fmt::format("sigma_0 = {:.1f} kPa", kpa(s.sigma0))});
    m.push_back({"phi_mob_max_" + t, s.phi_mob_max, nan_v, "deg", "asin(q / (sigma1 + sigma3)) at q_max"});
    m.push_back({"sigma3_at_q_max_" + t, kpa(s.s3_at_max), nan_v, "kPa", "lateral stress at failure"});
    m.push_back({"eps_l_at_q_max_" + t, 100 * s.eps_l_at_max, nan_v, "%", "lateral strain at q_max"});
    m.push_back({"eps_l_flow_" + t, 100 * s.eps_l_flow, nan_v, "%", "lateral strain where stress control ends"});
    m.push_back({"eps_v_end_" + t, 100 * s.eps_v_end, nan_v, "%", "volumetric strain at the end (dilation > 0)"});
    m.push_back({"eps_v_min_" + t, 100 * s.eps_v_min, nan_v, "%", "smallest volumetric strain"});
    m.push_back({"dilating_fraction_" + t, s.dilating_fraction, nan_v, "-", "rows past eps_l = 0.2 % with eps_v > 0"});
    m.push_back({"sigma1_max_dev_" + t, 100 * s.sigma1_max_dev, nan_v, "%",
                 "largest |sigma_1 - sigma_0| / sigma_0 before the flow point"});
    m.push_back({"sigma1_dev_post_mean_" + t, 100 * s.sigma1_dev_post_mean, nan_v, "%", "its mean after the flow point"});
    m.push_back({"sigma1_dev_post_max_" + t, 100 * s.sigma1_dev_post_max, nan_v, "%",
                 fmt::format("its largest after the flow point; {} above 5 %", rows_word(s.sigma1_rows_post_above_5pct))});
    m.push_back({"inertial_number_max_" + t, s.inertial_max, nan_v, "-", "largest over the rows"});
    m.push_back({"friction_mob_median_" + t, s.fric_mob, nan_v, "-", "median |Ft| / (mu_s Fn) at q_max"});
    m.push_back({"rolling_mob_median_" + t, s.roll_mob, nan_v, "-", "median |M| / (lambda Fn) at q_max"});
    m.push_back({"rolling_at_cap_" + t, 100 * s.roll_cap, nan_v, "%", "contacts at the rolling cap at q_max"});
  }
  // the rate check against its reference (the thesis set's middle test)
  {
    const BuctSummary* ref = find_buct(R, "thesis", 1);
    const BuctSummary* rc = find_buct(R, "rate_check", 0);
    if (ref && rc) {
      m.push_back({"rate_check_q_max_rel_diff", 100 * rel_diff(rc->q_max, ref->q_max), nan_v, "%", rc->name});
      m.push_back({"rate_check_phi_mob_max_diff", rc->phi_mob_max - ref->phi_mob_max, nan_v, "deg", rc->name});
      m.push_back({"rate_check_eps_v_end_diff", 100 * (rc->eps_v_end - ref->eps_v_end), nan_v, "% (strain)", rc->name});
      m.push_back({"rate_check_eps_l_at_q_max_diff", 100 * (rc->eps_l_at_max - ref->eps_l_at_max), nan_v, "% (strain)",
                   rc->name});
    }
  }
  // Rankine
  const double pp = R.cbct_peak.phi_deg, pc = R.cbct_residual.phi_deg, pb = R.buct_own[0].phi_deg;
  m.push_back({"kp_cbct_peak", 1.0 / rankine_ka(pp), thesis::kp_30, "-", fmt::format("Rankine K_p({:.2f})", pp)});
  m.push_back({"ka_cbct_peak", rankine_ka(pp), thesis::ka_30, "-", fmt::format("Rankine K_a({:.2f})", pp)});
  m.push_back({"ka_cbct_c", rankine_ka(pc), thesis::ka_20, "-", fmt::format("Rankine K_a({:.2f})", pc)});
  m.push_back({"kp_cbct_c", 1.0 / rankine_ka(pc), nan_v, "-", fmt::format("Rankine K_p({:.2f})", pc)});
  m.push_back({"ka_buct", rankine_ka(pb), thesis::ka_25, "-", fmt::format("Rankine K_a({:.2f})", pb)});
  m.push_back({"kp_buct", 1.0 / rankine_ka(pb), nan_v, "-", fmt::format("Rankine K_p({:.2f})", pb)});
  m.push_back({"grains", double(R.sample.grains.size()), nan_v, "-", "the biaxial study's sample"});
  return m;
}

std::vector<study::Check> evaluate_checks(const StudyResult& R) {
  std::vector<study::Check> cs;
  for (const auto& s : R.buct_sum) {
    if (s.set != "own") continue;
    // thesis 5.9.2, Fig. 5.22: "the soil model shows a predominantly dilative behavior"
    cs.push_back({"buct_dilates_overall_" + s.name, s.eps_v_end > 0,
                  fmt::format("eps_v at the end {:+.3f} % (dilation > 0; need > 0)", 100 * s.eps_v_end)});
    // the path is the one asked for: sigma_1 held by the platens, tightly while the path is
    // stress-controlled, on average after failure (where slip events of the failing sample
    // unload the platens for a row or two: up to 11 % on the full sample, measured)
    cs.push_back({"buct_holds_sigma1_" + s.name, s.sigma1_max_dev < 0.02 && s.sigma1_dev_post_mean < 0.02,
                  fmt::format("|sigma_1 - sigma_0| / sigma_0: largest {:.2f} % before the flow point, mean {:.2f} % "
                              "after it (largest {:.2f} %, {} above 5 %) (need < 2 % and < 2 %)",
                              100 * s.sigma1_max_dev, 100 * s.sigma1_dev_post_mean, 100 * s.sigma1_dev_post_max,
                              rows_word(s.sigma1_rows_post_above_5pct))});
    // failure is reached by the stress path, well above the target's floor
    const bool flow = std::isfinite(s.eps_l_flow) && s.target_at_max > lateral_floor * s.sigma0 * 1.5;
    cs.push_back({"buct_reaches_failure_" + s.name, flow,
                  fmt::format("stress control ends at eps_l = {:.3f} %; the target at q_max is {:.1f} kPa "
                              "(floor {:.1f} kPa)",
                              100 * s.eps_l_flow, s.target_at_max / 1e3, lateral_floor * s.sigma0 / 1e3)});
    // the thesis's findings, reported: no distinct peak, dilation throughout
    const double q_end = s.q_end;
    cs.push_back({"buct_no_distinct_peak_" + s.name, q_end >= 0.95 * s.q_max,
                  fmt::format("q over the last 2 % of lateral strain {:.1f} kPa against q_max {:.1f} kPa at eps_l = "
                              "{:.2f} % (thesis: no distinct peak; need >= 95 % of q_max)",
                              q_end / 1e3, s.q_max / 1e3, 100 * s.eps_l_at_max),
                  false});
    cs.push_back({"buct_dilates_throughout_" + s.name, s.dilating_fraction >= 0.95,
                  fmt::format("{:.1f} % of the rows past eps_l = 0.2 % have eps_v > 0 (thesis: dilates throughout; "
                              "need >= 95 %)",
                              100 * s.dilating_fraction),
                  false});
  }
  {
    const double pb = R.buct_own[0].phi_deg, pp = R.cbct_peak.phi_deg, pc = R.cbct_residual.phi_deg;
    cs.push_back({"buct_angle_between_cbct_residual_and_peak", pb >= pc && pb <= pp,
                  fmt::format("phi_BUCT {:.2f} deg; CBCT residual {:.2f}, peak {:.2f} deg (thesis: 20 < 25 < 30)", pb,
                              pc, pp),
                  false});
  }
  return cs;
}

std::vector<study::Item> index_items(const StudyResult& R) {
  std::vector<study::Item> it;
  std::vector<std::string> peak, dil;
  for (const auto& c : R.checks) {
    if (c.name.rfind("buct_no_distinct_peak_", 0) == 0) peak.push_back(c.name);
    if (c.name.rfind("buct_dilates_", 0) == 0) dil.push_back(c.name);
  }
  const BuctSummary* mid = find_buct(R, "own", 1);
  it.push_back(study::shape_item(R.checks, "Fig 5.21", "fig_5_21b_q_strain.png", peak,
                                 mid ? fmt::format("BUCT q_max {:.0f} kPa at eps_l = {:.2f} % (sigma_0 {:.0f} kPa)",
                                                   mid->q_max / 1e3, 100 * mid->eps_l_at_max, mid->sigma0 / 1e3)
                                     : ""));
  it.push_back(study::shape_item(R.checks, "Fig 5.22", "fig_5_22_volumetric.png", dil,
                                 mid ? fmt::format("BUCT eps_v at the end {:+.2f} %", 100 * mid->eps_v_end) : ""));
  it.push_back(study::numeric_item(R.metrics, "Fig 5.23", "fig_5_23_mohr.png", "phi_buct", 2.0, false));
  {
    study::Item t = study::numeric_item(R.metrics, "Table 5.3", "report.md", "phi_buct", 2.0, false);
    const double pp = R.cbct_peak.phi_deg, pc = R.cbct_residual.phi_deg;
    const bool cbct_ok = std::abs(pp - thesis::cbct_phi_peak) <= 2.0 && std::abs(pc - thesis::cbct_phi_c) <= 2.0;
    if (!cbct_ok) t.status = "differs";
    t.note += fmt::format("; CBCT phi_peak {:.1f} (30), phi_c {:.1f} (20)", pp, pc);
    it.push_back(t);
  }
  return it;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The study
// ---------------------------------------------------------------------------------------

namespace {

study::Text words(const StudyResult& R);

study::Report run(const study::Options& opt) {
  StudyResult R;
  R.options = opt;
  omp_set_num_threads(1);  // the preparation on one thread, as the biaxial study
  {
    study::SampleUse u = sample_for(opt);
    R.sample = std::move(u.sample);
    R.sample_reused = u.reused;
    R.prep_wall_s = u.wall_s;
  }
  // Phase 1: the CBCTs, the BUCTs from the thesis's sigma_0 and the rate check; phase 2: the
  // BUCTs from our own CBCT peaks, which phase 1 gives.
  std::vector<Job> jobs;
  for (double s3 : biaxial::thesis::sigma3) jobs.push_back({biaxial::test_spec_for(opt.size, s3), "cbct", 1.0});
  for (double s0 : thesis::sigma0) jobs.push_back({buct_spec(opt.size, s0), "thesis", 0.9});
  {
    biaxial::TestSpec s = buct_spec(opt.size, thesis::sigma0[1]);
    s.unloading_rate *= rate_check_factor;
    s.strain_rate *= rate_check_factor;
    jobs.push_back({s, "rate_check", 0.9 / rate_check_factor});
  }
  std::vector<TestResult> done = run_jobs(jobs, R.sample, opt);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (jobs[k].set == "cbct") {
      R.cbct_sum.push_back(biaxial::summarise(done[k], "main", biaxial::residual_window));
      R.cbct.push_back(std::move(done[k]));
    } else {
      R.buct_sum.push_back(summarise_buct(done[k], jobs[k].set));
      R.buct.push_back(std::move(done[k]));
    }
  }
  std::vector<Job> own;
  for (const auto& s : R.cbct_sum) {
    // named by its CBCT, not by sigma_0: a model change moves sigma_0 and must not rename the
    // test's metrics (dem2d audit compares them by name)
    biaxial::TestSpec b = buct_spec(opt.size, s.sigma1_peak);
    b.name = "buct_from_" + s.name;
    own.push_back({b, "own", s.sigma1_peak});
  }
  std::vector<TestResult> done2 = run_jobs(own, R.sample, opt);
  // own set first, in ascending sigma_0
  std::vector<TestResult> bt;
  std::vector<BuctSummary> bs;
  for (std::size_t k = 0; k < own.size(); ++k) {
    bs.push_back(summarise_buct(done2[k], "own"));
    bt.push_back(std::move(done2[k]));
  }
  for (std::size_t k = 0; k < R.buct.size(); ++k) {
    bs.push_back(R.buct_sum[k]);
    bt.push_back(std::move(R.buct[k]));
  }
  R.buct = std::move(bt);
  R.buct_sum = std::move(bs);

  // envelopes
  {
    std::vector<Circle> pk, rs;
    for (const auto& s : R.cbct_sum) {
      pk.push_back({s.sigma1_peak, s.sigma3_peak});
      rs.push_back({s.sigma1_res, s.sigma3_res});
    }
    R.cbct_peak = fit_or_nan(pk);
    R.cbct_residual = fit_or_nan(rs);
    for (std::size_t c = 0; c < failure_choices().size(); ++c) {
      std::vector<Circle> o, t;
      for (const auto& s : R.buct_sum) {
        if (s.set == "own") o.push_back(s.circles[c]);
        if (s.set == "thesis") t.push_back(s.circles[c]);
      }
      R.buct_own.push_back(fit_or_nan(o));
      R.buct_thesis.push_back(fit_or_nan(t));
    }
  }
  // the envelope against the lateral strain it is read at
  {
    constexpr double step = 0.0025;
    R.eps_l_at_thesis_phi = nan_v;
    for (double e = step; e <= max_lateral_strain_for(opt.size) - 2 * step + 1e-12; e += step) {
      std::vector<Circle> o, t;
      for (std::size_t k = 0; k < R.buct.size(); ++k) {
        double a = 0, b = 0, n = 0;
        for (const auto& r : R.buct[k].rows)
          if (std::abs(r.eps_l - e) <= 0.5 * step) { a += r.sigma1; b += r.sigma3; ++n; }
        const Circle c = n > 0 ? Circle{a / n, b / n} : Circle{nan_v, nan_v};
        if (R.buct_sum[k].set == "own") o.push_back(c);
        if (R.buct_sum[k].set == "thesis") t.push_back(c);
      }
      R.sweep_eps_l.push_back(e);
      R.sweep_phi_own.push_back(fit_or_nan(o).phi_deg);
      R.sweep_phi_thesis.push_back(fit_or_nan(t).phi_deg);
      if (std::isnan(R.eps_l_at_thesis_phi) && R.sweep_phi_own.back() >= thesis::buct_phi) R.eps_l_at_thesis_phi = e;
    }
  }
  R.metrics = make_metrics(R);
  R.checks = evaluate_checks(R);
  draw_figures(R);
  study::Report rep;
  rep.grains = R.sample.grains.size();
  rep.metrics = R.metrics;
  rep.checks = R.checks;
  rep.items = index_items(R);
  rep.text = words(R);
  study::say(opt, fmt::format("stress_path: phi_BUCT = {:.2f} deg (thesis 25), CBCT phi_peak = {:.2f} (30), phi_c = {:.2f} (20)",
                              R.buct_own[0].phi_deg, R.cbct_peak.phi_deg, R.cbct_residual.phi_deg));
  return rep;
}

// ---------------------------------------------------------------------------------------
// The words of report.md
// ---------------------------------------------------------------------------------------

std::string kpa(double v) { return fmt::format("{:.1f}", v / 1e3); }

study::Text words(const StudyResult& R) {
  study::Text x;
  x.title = "Stress paths: CBCT against BUCT, Mohr envelopes and Rankine (thesis 5.9, Figs 5.20-5.23, Table 5.3)";
  const auto& rc = R.sample.recipe;
  const biaxial::TestSpec& c0 = R.cbct.front().spec;
  const biaxial::TestSpec& b0 = R.buct.front().spec;
  const auto& fcs = failure_choices();
  std::string own_s0, th_s0;
  for (const auto& s : R.buct_sum) {
    if (s.set == "own") own_s0 += (own_s0.empty() ? "" : ", ") + kpa(s.sigma0);
    if (s.set == "thesis") th_s0 += (th_s0.empty() ? "" : ", ") + kpa(s.sigma0);
  }
  x.setup = fmt::format(
      "Sample: the biaxial study's (`validation/cell/sample_recipe.hpp`, the same function, so the same bits): {} "
      "grains, d in [{:.0f}, {:.0f}] mm, isotropic compression at {:.0f} kPa with mu = 0{}. Contacts: Table 3.3 with "
      "the stick-slip law and the shifted-normal rolling resistance (psi = 0.5 as the thesis writes it, unless the reading in the header sets another), smooth walls, as the biaxial study.\n\n"
      "**CBCT** (path OA of Fig. 5.20): the biaxial study's test at sigma_3 = 50, 100 and 150 kPa (consolidation to "
      "sigma_3 with friction on, platens closing at eps_dot = {:.4g} 1/s to {:.0f} % of axial strain, lateral walls "
      "servo-controlled to sigma_3). Peak: the row of largest q; residual: the mean over the last 10 % of axial "
      "strain.\n\n"
      "**BUCT** (path OE, thesis 5.9.2): the same consolidation, isotropic to sigma_0; then the platens stay "
      "servo-controlled at sigma_1 = sigma_0 while the lateral walls' target falls as sigma_0 (1 - r t) with "
      "**r = {:.3g} 1/s** (the thesis gives no rate: failure comes after about 0.35 s, three times the CBCT's time "
      "to its peak), floored at {:.0f} % of sigma_0. Each lateral wall moves at most at eps_dot W0 / 2, the CBCT's "
      "strain rate: when the sample can no longer carry the target (failure), the walls move out at that cap and "
      "the test goes on strain-controlled, so what follows failure (hardening, a plateau or softening) is measured "
      "rather than a collapse. The test ends at a lateral strain of {:.0f} %. Rows every {:.3g} s, as the CBCT's.\n\n"
      "Two BUCT sets: sigma_0 = **{} kPa**, our own CBCT sigma_1 at the peak (the thesis's rule: \"an initial "
      "confining stress equal to the major principal stress at failure of the CBCT test\"), **the headline**; and "
      "sigma_0 = {} kPa, the thesis's numbers (Table 3.4), which our stronger sample (phi_peak {:.1f} against 30 "
      "deg) reaches at lower sigma_3.\n\n"
      "**Failure on a curve without a peak.** The thesis takes \"the maximum axial stresses\" for both tests; with "
      "sigma_1 held, a BUCT circle at failure is (sigma_0, sigma_3 at failure). We read failure {} ways and fit an "
      "envelope to each (table below): {}. The headline is q_max.\n\n"
      "Quasi-static: the rate check runs the thesis set's middle test ({} kPa) at half r and half the lateral cap. "
      "The inertial number of every row (the larger of the axial and lateral strain rates measured between rows) is "
      "in the metrics.",
      R.sample.grains.size(), rc.dmin * 1e3, rc.dmax * 1e3, rc.pressure / 1e3,
      R.sample_reused ? " (reused)" : "", c0.strain_rate, 100 * c0.max_axial_strain, b0.unloading_rate,
      100 * b0.lateral_floor, 100 * b0.max_lateral_strain, b0.record_every / b0.strain_rate, own_s0, th_s0,
      R.cbct_peak.phi_deg, fcs.size(),
      [&] {
        std::string s;
        for (const auto& f : fcs) s += (s.empty() ? "" : "; ") + fmt::format("`{}`: {}", f.key, f.what);
        return s;
      }(),
      kpa(thesis::sigma0[1]));

  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  fmt::format_to(o, "![q against strain, 50 kPa pair](fig_5_21a_q_strain.png)\n\n");
  fmt::format_to(o, "![q against strain, 100 kPa pair](fig_5_21b_q_strain.png)\n\n");
  fmt::format_to(o, "![q against strain, 150 kPa pair](fig_5_21c_q_strain.png)\n\n");
  fmt::format_to(o, "![volumetric strain](fig_5_22_volumetric.png)\n\n");
  fmt::format_to(o, "![Mohr circles and envelopes](fig_5_23_mohr.png)\n\n");
  fmt::format_to(o, "![stress paths in the p-q plane](fig_5_20_stress_paths.png)\n\n");
  fmt::format_to(o, "![the BUCT's lateral stress against its target](buct_control.png)\n\n");
  fmt::format_to(o, "![the BUCT envelope read at fixed lateral strains](buct_phi_lateral_strain.png)\n\n");
  fmt::format_to(o, "![rate check](check_rate_buct.png)\n\n");
  fmt::format_to(o, "### The tests\n\n| test | set | sigma_0 or sigma_3 [kPa] | q_max [kPa] | sigma_3 at q_max [kPa] | "
                    "phi_mob [deg] | eps_l at q_max [%] | stress control ends at eps_l [%] | eps_v end [%] | "
                    "median Ft/(mu_s Fn) | median M/(lambda Fn) | at rolling cap [%] | steps | wall time |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < R.cbct.size(); ++k) {
    const auto& s = R.cbct_sum[k];
    const auto& t = R.cbct[k];
    fmt::format_to(o, "| {} | CBCT | {} | {} | {} | {:.2f} | - | - | {:+.2f} | {:.2f} | {:.2f} | {:.1f} | {} | {} |\n",
                   s.name, kpa(s.sigma3_target), kpa(s.q_peak), kpa(s.sigma3_peak), s.phi_mob_peak, 100 * s.eps_v_end,
                   s.fric_mob_peak, s.roll_mob_peak, 100 * s.roll_cap_peak, t.consolidation.steps + t.shear_steps,
                   study::format_duration(t.wall_s));
  }
  for (std::size_t k = 0; k < R.buct.size(); ++k) {
    const auto& s = R.buct_sum[k];
    const auto& t = R.buct[k];
    fmt::format_to(o, "| {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:+.2f} | {:.2f} | {:.2f} | {:.1f} | {} | {} |\n",
                   s.name, s.set == "own" ? "BUCT, our sigma_0" : s.set == "thesis" ? "BUCT, thesis sigma_0" : "BUCT, rate check",
                   kpa(s.sigma0), kpa(s.q_max), kpa(s.s3_at_max), s.phi_mob_max, 100 * s.eps_l_at_max,
                   100 * s.eps_l_flow, 100 * s.eps_v_end, s.fric_mob, s.roll_mob, 100 * s.roll_cap,
                   t.consolidation.steps + t.shear_steps, study::format_duration(t.wall_s));
  }
  fmt::format_to(o, "\n### Envelopes (Table 5.3)\n\n| envelope | phi [deg] | se [deg] | c [kPa] | R^2 | thesis phi |\n"
                    "|---|---|---|---|---|---|\n");
  auto env_row = [&](const std::string& what, const Envelope& e, double th) {
    fmt::format_to(o, "| {} | {} | {} | {} | {} | {} |\n", what, study::md_number(e.phi_deg, 4),
                   study::md_number(e.phi_se_deg, 2), study::md_number(e.c / 1e3, 3), study::md_number(e.r2, 4),
                   study::md_number(th));
  };
  env_row("CBCT peak", R.cbct_peak, thesis::cbct_phi_peak);
  env_row("CBCT residual (phi_c)", R.cbct_residual, thesis::cbct_phi_c);
  for (std::size_t c = 0; c < fcs.size(); ++c) {
    env_row(fmt::format("BUCT, our sigma_0, failure = {}", fcs[c].key), R.buct_own[c], thesis::buct_phi);
    env_row(fmt::format("BUCT, thesis sigma_0, failure = {}", fcs[c].key), R.buct_thesis[c], thesis::buct_phi);
  }
  const double pp = R.cbct_peak.phi_deg, pc = R.cbct_residual.phi_deg, pb = R.buct_own[0].phi_deg;
  auto mv = [&](const std::string& n) { return study::metric_value(R.metrics, n); };
  fmt::format_to(o, "\n### Rankine (thesis 5.8-5.9)\n\n| angle | phi [deg] | K_a | K_p | thesis |\n|---|---|---|---|---|\n");
  fmt::format_to(o, "| CBCT peak | {:.2f} | {:.3f} | {:.2f} | K_a(30) = 0.33, K_p(30) = 3 |\n", pp, rankine_ka(pp), 1 / rankine_ka(pp));
  fmt::format_to(o, "| CBCT residual | {:.2f} | {:.3f} | {:.2f} | K_a(20) = 0.49 |\n", pc, rankine_ka(pc), 1 / rankine_ka(pc));
  fmt::format_to(o, "| BUCT | {:.2f} | {:.3f} | {:.2f} | K_a(25) = 0.41, \"matching the wall's 0.4\" |\n", pb, rankine_ka(pb),
                 1 / rankine_ka(pb));
  {
    // The retaining wall's measured coefficients (its metrics "ka" and "kp_peak"), from its
    // report beside this one or the committed one: words, not metrics, since whether it is
    // there depends on what ran before (an audit compares metrics by name).
    const auto ka = study::read_study_metric(R.options.out, "wall", "ka");
    const auto kp = study::read_study_metric(R.options.out, "wall", "kp_peak");
    fmt::format_to(o, "| retaining wall, measured{} | - | {} | {} | K_a 0.4, K_p 3 (thesis 5.7) |\n",
                   ka ? " (" + ka->source + ")" : " (no report of the wall study found)",
                   study::md_number(ka ? ka->value : study::no_value), study::md_number(kp ? kp->value : study::no_value));
  }
  x.results = fmt::to_string(b);

  // discussion: what the numbers say about the thesis's findings
  const BuctSummary* mid = find_buct(R, "own", 1);
  std::string d;
  if (mid) {
    d += fmt::format(
        "- **BUCT strength.** From our own sigma_0 the BUCT envelope has phi = {:.2f} deg (c = {:.1f} kPa) against "
        "the CBCT's peak {:.2f} and residual {:.2f} deg; the thesis has 25 between 30 and 20. From the thesis's "
        "sigma_0 it is {:.2f} deg. The failure choices move it from {:.2f} to {:.2f} deg (table above).\n",
        pb, R.buct_own[0].c / 1e3, pp, pc, R.buct_thesis[0].phi_deg,
        [&] {
          double lo = 1e9;
          for (const auto& e : R.buct_own)
            if (std::isfinite(e.phi_deg)) lo = std::min(lo, e.phi_deg);
          return lo;
        }(),
        [&] {
          double hi = -1e9;
          for (const auto& e : R.buct_own)
            if (std::isfinite(e.phi_deg)) hi = std::max(hi, e.phi_deg);
          return hi;
        }());
    d += fmt::format(
        "- **Contacts at failure** (middle pair): the CBCT peak mobilises a median Ft/(mu_s Fn) of {:.2f} and M/(lambda Fn) "
        "of {:.2f} ({:.1f} % of contacts at the rolling cap); the BUCT at q_max {:.2f} and {:.2f} ({:.1f} %).\n",
        R.cbct_sum[1].fric_mob_peak, R.cbct_sum[1].roll_mob_peak, 100 * R.cbct_sum[1].roll_cap_peak, mid->fric_mob,
        mid->roll_mob, 100 * mid->roll_cap);
    d += fmt::format(
        "- **Shape (Fig. 5.21).** The BUCT from {} kPa follows its falling target until eps_l = {:.2f} % (q rises "
        "there by construction, q = sigma_0 - target), then peaks at eps_l = {:.2f} % and softens: q over the last "
        "2 % of lateral strain is {:.0f} % of q_max. The thesis's BUCT \"continuous increase in deviatoric stress "
        "without a distinct peak\" is not what our sample does past failure; a stress-controlled BUCT that stops "
        "where the walls can no longer follow their target would show only the rising part. Its volumetric strain "
        "(Fig. 5.22) rises from the start ({:.0f} % of the rows past eps_l = 0.2 % dilating; {:+.2f} % at the end): "
        "the lateral unloading expands the sample elastically (at kn = 1.2e7 N/m per m a 50 kPa drop of sigma_3 is "
        "a strain of about 0.4 %) before shear dilation adds to it, while the CBCT at 100 kPa contracts to {:+.2f} % "
        "first and ends at {:+.2f} %, as in the thesis.\n",
        kpa(mid->sigma0), 100 * mid->eps_l_flow, 100 * mid->eps_l_at_max, 100 * mid->q_end / mid->q_max,
        100 * mid->dilating_fraction, 100 * mid->eps_v_end, 100 * R.cbct_sum[1].eps_v_min, 100 * R.cbct_sum[1].eps_v_end);
    d += fmt::format(
        "- **Control.** sigma_1 stays within {:.2f} % of sigma_0 while the path is stress-controlled; past failure "
        "its mean departure is {:.2f} %, with {} above 5 % (largest {:.1f} %): slip events of the failing "
        "sample unload the platens for a row or two before their servo catches up.\n",
        100 * mid->sigma1_max_dev, 100 * mid->sigma1_dev_post_mean, rows_word(mid->sigma1_rows_post_above_5pct),
        100 * mid->sigma1_dev_post_max);
  }
  {
    std::string s3;
    for (std::size_t k = 0; k < R.cbct_sum.size(); ++k)
      if (const BuctSummary* b = find_buct(R, "own", k))
        s3 += fmt::format("{}{} against {}", s3.empty() ? "" : ", ", kpa(b->s3_at_max), kpa(R.cbct_sum[k].sigma3_peak));
    d += fmt::format(
        "- **The failure circles of the two paths.** Started at our CBCT peak sigma_1, each BUCT fails at the sigma_3 "
        "of that CBCT ({} kPa): the two paths end on the same circles, as a Mohr-Coulomb material's would, and the "
        "BUCT envelope has the CBCT's peak angle, not a lower one. Reading failure elsewhere lowers it only so far: "
        "at the flow point {:.1f} deg, at eps_l = 10 % {:.1f} deg. Read at a fixed lateral strain, our BUCT envelope "
        "passes the thesis's 25 deg at eps_l = {} % (figure above), before the stronger samples fail: the thesis's "
        "25 deg would be our BUCT read before failure. The thesis does not say where it read its BUCT circles; its "
        "CBCT angles are below ours too (30 and 20 against {:.1f} and {:.1f} deg; the biaxial report measures "
        "why).\n",
        s3, R.buct_own[1].phi_deg, R.buct_own[4].phi_deg, study::md_number(100 * R.eps_l_at_thesis_phi, 3), pp, pc);
  }
  {
    const double rq = mv("rate_check_q_max_rel_diff"), rp = mv("rate_check_phi_mob_max_diff");
    d += fmt::format("- **Rate.** Half the unloading rate moves q_max by {:+.2f} % and phi_mob by {:+.2f} deg.\n", rq, rp);
  }
  // The CBCT runs are the biaxial study's (same sample recipe, same spec): their peaks equal
  // the biaxial report's when the size matches. Words, not metrics: whether that report is
  // there depends on what ran before, and an audit compares metrics by name.
  {
    std::string same;
    for (const auto& s : R.cbct_sum) {
      const auto b = study::read_study_metric(R.options.out, "biaxial", "q_peak_" + s.name, study::Sample::first);
      if (b && b->size == R.options.size)
        same += fmt::format("{}{}: {:+.2g} %", same.empty() ? "" : ", ", s.name, 100 * rel_diff(s.q_peak / 1e3, b->value));
    }
    if (!same.empty())
      d += fmt::format("- **The same CBCTs as the biaxial study.** q_peak against the biaxial report's ({}): {}.\n",
                       study::read_study_metric(R.options.out, "biaxial", "q_peak_s3_50kPa", study::Sample::first)->source, same);
  }
  x.discussion = d;
  x.regenerate = fmt::format(
      "`dem2d reproduce stress_path --size {} --jobs 2` (stress_path.h5 holds every test's rows; it and sample.h5 "
      "are not committed; `--reuse-sample` reads this folder's sample.h5, or the biaxial study's, when its recipe "
      "matches).",
      R.options.size);
  return x;
}

}  // namespace

study::Study study() {
  study::Study s{"stress_path", "CBCT against biaxial compression by unloading (BUCT), Mohr envelopes, Rankine",
                 "5.9, Figs 5.20-5.23, Table 5.3", run, nullptr};
  s.overlay = {{"fig_5_20_stress_paths", {}}, {"fig_5_22_volumetric", {}}};  // q against p; eps_v against strain
  return s;
}

}  // namespace dem2d::stress_path
