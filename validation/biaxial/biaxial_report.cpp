// The biaxial study's report: figures (gnuplot, via plot/), the data behind them (HDF5 and
// the .dat text each figure is drawn from), summary.json and report.md. Every number written
// here comes from the StudyResult of the run; the thesis's numbers come from the constants
// in biaxial_study.cpp through the metrics.
#include "validation/biaxial/biaxial_study.hpp"
#include "core/build_info.hpp"
#include "validation/biaxial/row_series.hpp"
#include "validation/cell/mohr_plot.hpp"

#include "io/h5_file.hpp"
#include "plot/gnuplot.hpp"
#include "validation/study/commit_stamp.hpp"
#include "validation/study/report_writer.hpp"
#include "plot/pictures.hpp"
#include "sample/voivret_psd.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace dem2d::biaxial {

namespace {

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

std::string test_id(const TestSummary& s) { return s.role == "main" ? s.name : s.role + "_" + s.name; }

std::string role_label(const std::string& role) {
  if (role == "main") return "study";
  if (role == "rate_check") return "rate check";
  if (role == "small_ref") return "smoke-sample reference";
  if (role == "eps_check") return "time-step check";
  if (role == "psi_0") return "R0: psi = 0, no rolling resistance";
  if (role == "psi_1") return "psi = 1";
  if (role == "literal") return "eq. 4.5 literal: -lambda Fn sign(w'), no history";
  if (role == "lever_own") return "R1b: each grain's own radius as the lever";
  if (role == "rough_platens") return "rough platens";
  if (role == "sens_no_stick_slip") return "sensitivity: mu_k = mu_s";
  return role;
}

// A table cell: "-" for a number the thesis does not give.
std::string cell(double v, int prec = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : std::string("-");
}

const Metric* metric(const StudyResult& r, const std::string& name) { return study::find_metric(r.metrics, name); }
double mval(const StudyResult& r, const std::string& name) { return study::metric_value(r.metrics, name); }
double mval_thesis(const StudyResult& r, const std::string& name) { return study::metric_thesis(r.metrics, name); }


const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a"};

// ------------------------------------------------------------------------------- figures

// The grains coloured by the rotation accumulated since the start of shearing. The colour
// range is clipped at the 98th percentile of |rotation| so the few rattlers that spin freely
// do not wash out the shear band.
double plot_rotation(const Snapshot& s, const std::string& title, const std::string& out_png) {
  Grains g;
  g.resize(s.x.size());
  std::vector<double> mag;
  for (double v : s.rot_accum) mag.push_back(std::abs(v));
  std::sort(mag.begin(), mag.end());
  const double clip = mag.empty() ? 1.0 : mag[std::min(mag.size() - 1, std::size_t(0.98 * double(mag.size())))];
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    g.x[k] = s.x[k];
    g.y[k] = s.y[k];
    g.r[k] = s.r[k];
    g.rot_accum[k] = std::clamp(s.rot_accum[k], -clip, clip);
  }
  std::vector<plot::WallLine> walls = {{Vec2(s.xmin, s.ymin), Vec2(s.xmin, s.ymax)},
                                       {Vec2(s.xmax, s.ymin), Vec2(s.xmax, s.ymax)},
                                       {Vec2(s.xmin, s.ymin), Vec2(s.xmax, s.ymin)},
                                       {Vec2(s.xmin, s.ymax), Vec2(s.xmax, s.ymax)}};
  plot::PictureOptions o;
  o.title = title;
  o.colour_by = "rotation";
  plot::plot_grains(g, walls, out_png, o);
  return clip;
}

// ------------------------------------------------------------------------------- data

void write_snapshot(h5::File& f, const std::string& g, const Snapshot& s) {
  f.ensure_group(g);
  f.write(g + "/x", s.x);
  f.write(g + "/y", s.y);
  f.write(g + "/r", s.r);
  f.write(g + "/rot_accum", s.rot_accum);
  f.set_attr(g, "eps_a", s.eps_a);
  f.set_attr(g, "q", s.q);
  f.set_attr(g, "box", std::vector<double>{s.xmin, s.xmax, s.ymin, s.ymax});
}

void write_h5(const StudyResult& R, const std::string& path, const std::string& commit, double wall_s) {
  h5::File f = h5::File::create(path);
  f.set_attr("/", "program", "dem2d reproduce biaxial");
  f.set_attr("/", "version", build_version());
  f.set_attr("/", "git_commit", commit);
  f.set_attr("/", "size", R.options.size);
  f.set_attr("/", "grains", (long long)R.sample.grains.size());
  f.set_attr("/", "wall_s", wall_s);
  f.set_attr("/", "threads", R.options.jobs);
  f.set_attr("/", "residual_window", R.residual_window);
  f.ensure_group("/sample");
  f.write("/sample/diameters", R.sample.diameters);
  f.set_attr("/sample", "porosity", R.sample.porosity);
  f.set_attr("/sample", "coordination", R.sample.coordination);
  f.set_attr("/sample", "file", "sample.h5");
  for (std::size_t k = 0; k < R.tests.size(); ++k) {
    const TestResult& t = R.tests[k];
    const TestSummary& s = R.summaries[k];
    const std::string g = "/tests/" + test_id(s);
    f.ensure_group(g);
    f.set_attr(g, "role", s.role);
    f.set_attr(g, "sigma3_target", t.spec.sigma3);
    f.set_attr(g, "strain_rate", t.spec.strain_rate);
    f.set_attr(g, "max_axial_strain", t.spec.max_axial_strain);
    f.set_attr(g, "eps", t.spec.eps);
    f.set_attr(g, "dt", t.dt);
    f.set_attr(g, "dt_critical", t.dt_critical);
    f.set_attr(g, "grains", (long long)t.grains);
    f.set_attr(g, "wall_s", t.wall_s);
    f.set_attr(g, "shear_steps", t.shear_steps);
    f.set_attr(g, "consolidation_time", t.consolidation.sim_time);
    f.set_attr(g, "consolidation_steps", t.consolidation.steps);
    f.set_attr(g, "q_peak", s.q_peak);
    f.set_attr(g, "eps_a_peak", s.eps_a_peak);
    f.set_attr(g, "sigma1_peak", s.sigma1_peak);
    f.set_attr(g, "sigma3_peak", s.sigma3_peak);
    f.set_attr(g, "q_res", s.q_res);
    f.set_attr(g, "sigma1_res", s.sigma1_res);
    f.set_attr(g, "sigma3_res", s.sigma3_res);
    f.set_attr(g, "eps_v_min", s.eps_v_min);
    f.set_attr(g, "eps_v_end", s.eps_v_end);
    const std::string series = g + "/series";
    f.series_create(series, row_columns());
    for (const auto& r : t.rows) {
      const std::vector<double> v = row_values(r);
      f.series_append(series, v.data());
    }
    write_snapshot(f, g + "/peak", t.peak);
    write_snapshot(f, g + "/end", t.end);
  }
  auto circles = [&](const std::string& name, bool peak) {
    std::vector<double> v;
    for (const auto& s : R.summaries)
      if (s.role == "main") {
        v.push_back(peak ? s.sigma1_peak : s.sigma1_res);
        v.push_back(peak ? s.sigma3_peak : s.sigma3_res);
      }
    f.write("/mohr/" + name, v, 2);
    const cell::Envelope& e = peak ? R.peak : R.residual;
    f.set_attr("/mohr/" + name, "columns", "sigma1,sigma3");
    f.set_attr("/mohr/" + name, "phi_deg", e.phi_deg);
    f.set_attr("/mohr/" + name, "c", e.c);
    f.set_attr("/mohr/" + name, "r2", e.r2);
  };
  circles("peak", true);
  circles("residual", false);
}

// ------------------------------------------------------------------------------- report.md

std::string fmt_time(double s) { return study::format_duration(s); }

study::Text write_report_md(const StudyResult& R, double wall_s, const std::map<std::string, double>& clips) {
  const auto& S = R.sample;
  const auto& rc = S.recipe;
  const TestResult* mid = nullptr;
  const TestSummary* mids = nullptr;
  std::vector<const TestSummary*> mains;
  for (std::size_t k = 0; k < R.tests.size(); ++k)
    if (R.summaries[k].role == "main") {
      mains.push_back(&R.summaries[k]);
      if (std::abs(R.summaries[k].sigma3_target - 100e3) < 1) { mid = &R.tests[k]; mids = &R.summaries[k]; }
    }
  const TestResult& t0 = R.tests.front();
  // the grain contact as run: a reading or --set may have changed the spec's psi
  ContactParams gc = t0.spec.grain_contact;
  gc.rolling.psi = t0.ran_psi;
  const ContactParams& wc = t0.spec.wall_contact;
  const double m_min = rc.density * pi * std::pow(0.5 * rc.dmin, 2);

  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  (void)wall_s;  // the layer's header gives the study's run time
  fmt::format_to(o, "The sample preparation {}.\n\n",
                 R.sample_reused ? fmt::format("was reused from `sample.h5`, where it took {}", fmt_time(R.prep_wall_s))
                                 : fmt::format("took {}", fmt_time(R.prep_wall_s)));
  // ---- set-up
  fmt::format_to(o, "## Set-up\n\n### Sample (Fig. 3.16)\n\n");
  fmt::format_to(o,
                 "- Box asked {:.0f} x {:.0f} mm (thesis: L = 6 cm, h = 12 cm for the full size; the smoke size keeps "
                 "h = 2 L); reached {:.2f} x {:.2f} mm.\n",
                 rc.width * 1e3, rc.height * 1e3, (S.walls[1].a.x() - S.walls[0].a.x()) * 1e3,
                 (S.walls[3].a.y() - S.walls[2].a.y()) * 1e3);
  fmt::format_to(o,
                 "- **{} grains**, diameters in [{:.3g}, {:.3g}] mm from the Voivret et al. (2007) cumulative volume "
                 "distribution with a = {}, b = {} (uniform by area; the thesis gives no shape parameters), "
                 "Kolmogorov-Smirnov distance to the target {:.4f}; seed {}.\n",
                 S.grains.size(), rc.dmin * 1e3, rc.dmax * 1e3, rc.a, rc.b, S.ks_distance, rc.seed);
  fmt::format_to(o,
                 "- Isotropic compression (thesis 3.7): grains placed by the '{}' method, four servo-controlled walls at "
                 "{:.0f} kPa, mu = 0, g = 0, Table 3.3 stiffness and damping, eps = {} (dt = {:.4g} s), wall speed "
                 "capped by an inertial number of {}; equilibrium when the unbalanced force ratio < {} and every wall "
                 "within {:.0f} % of the target. Reached after {:.4f} s simulated ({} steps): porosity **{:.4f}** "
                 "(void ratio {:.4f}), coordination Z = {:.3f} ({:.3f} without the {} rattlers).\n\n",
                 rc.placement, rc.pressure / 1e3, rc.eps, S.dt, rc.inertial_number, rc.unbalanced_tolerance,
                 100 * rc.stress_tolerance, S.sim_time, S.steps, S.porosity, S.void_ratio, S.coordination,
                 S.coordination_mech, S.rattlers);
  fmt::format_to(o, "![grain size distribution](fig_3_16_gsd.png)\n\n");

  fmt::format_to(o, "### Contact model during the tests (Table 3.3)\n\n");
  fmt::format_to(o, "| parameter | grain-grain | grain-wall |\n|---|---|---|\n");
  fmt::format_to(o, "| kn [N/m per m] | {:.4g} | {:.4g} |\n", gc.normal.kn, wc.normal.kn);
  fmt::format_to(o, "| nu_n [kg/s per m] | {:.4g} | {:.4g} |\n", gc.normal.nu_n, wc.normal.nu_n);
  fmt::format_to(o, "| ks [N/m per m] | {:.4g} | {:.4g} |\n", gc.tangential.ks, wc.tangential.ks);
  fmt::format_to(o, "| nu_s [kg/s per m] | {:.4g} | {:.4g} |\n", gc.tangential.nu_s, wc.tangential.nu_s);
  fmt::format_to(o, "| tangential law | stick-slip, mu_s = {}, mu_k = {} | same law, mu = {} (smooth) |\n",
                 gc.tangential.mu_s, gc.tangential.mu_k, wc.tangential.mu_s);
  fmt::format_to(o, "| rolling resistance | shifted normal force, psi = {} (eq. 4.5-4.6) | psi = {} |\n",
                 gc.rolling.psi, wc.rolling.psi);
  fmt::format_to(o, "| density [kg/m^3], gravity | {}, 0 | - |\n\n", rc.density);
  fmt::format_to(
      o,
      "Walls are smooth (our choice; the thesis does not describe its platens): sigma_1 and sigma_3 are then "
      "principal stresses and the platens do not confine the ends of the sample.\n\n");

  fmt::format_to(o, "### Loading\n\n");
  fmt::format_to(
      o,
      "1. **Friction on, consolidation to sigma_3.** The sample of 10 kPa is rebuilt with the model above "
      "and its four walls servo-controlled to sigma_3 (speed capped by an inertial number of {}) until the "
      "unbalanced force ratio < {} and every wall within {:.0f} % of sigma_3.\n",
      t0.spec.consolidation_inertial_number, t0.spec.unbalanced_tolerance, 100 * t0.spec.stress_tolerance);
  fmt::format_to(
      o,
      "2. **Shearing.** The accumulated rotations are set to zero; the platens move towards each other at "
      "+-v/2 each, v = eps_dot H0 with **eps_dot = {:.4g} 1/s** (H0 the height after consolidation), up to an "
      "axial strain of **{:.0f} %**; the lateral walls stay servo-controlled to sigma_3, their loaded length "
      "the current height. Inertial number I = eps_dot d_mean sqrt(rho / sigma_3) with d_mean = {:.2g} mm: "
      "{:.2g} at 50 kPa (the largest), well below the quasi-static bound 1e-3.\n",
      t0.spec.strain_rate, 100 * t0.spec.max_axial_strain, t0.d_mean * 1e3,
      t0.spec.strain_rate * t0.d_mean * std::sqrt(rc.density / 50e3));
  fmt::format_to(
      o,
      "3. **Time step.** dt = eps sqrt(m_min / kn) (thesis eq. 2.27) with **eps = {}**: dt = {:.4g} s for "
      "m_min = {:.4g} kg/m. This is the \"50 steps per period\" reading of the thesis (2 pi sqrt(m_min / (2 kn)) "
      "/ dt = {:.0f} steps per period of the stiffest normal oscillator), not the \"eps close to 1/50\" reading "
      "(2 pi times smaller); it is {:.1f} times below the single-contact critical step {:.4g} s. "
      "A halved eps is run on the 100 kPa test (below).\n\n",
      t0.spec.eps, t0.dt, m_min, 2 * pi * std::sqrt(m_min / (2 * gc.normal.kn)) / t0.dt, t0.dt_critical / t0.dt,
      t0.dt_critical);
  fmt::format_to(
      o,
      "Measured every {:.3g} % of axial strain: sigma_1 = mean over the interval of the platen loads "
      "(|F_y| of top and bottom averaged) over the current width; sigma_3 likewise from the lateral walls over "
      "the current height; q = sigma_1 - sigma_3; axial strain (H0 - H)/H0; volumetric strain (A - A0)/A0 with "
      "A = H W, **dilation positive** (the sign of the thesis text: \"contraction, where the volumetric strain "
      "decreases\"); the Love-Weber stress of all contacts (thesis eq. 4.7) over the wall box as a cross-check. "
      "Peak: the recorded row of largest q. Residual state: the mean over the last {:.0f} % of axial strain.\n\n",
      100 * t0.spec.record_every, 100 * R.residual_window);

  fmt::format_to(o, "| test | sigma_3 [kPa] | grains | eps_dot [1/s] | eps | dt [s] | consolidation [s sim.] | "
                    "shear steps | wall time |\n|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t k = 0; k < R.tests.size(); ++k) {
    const auto& t = R.tests[k];
    fmt::format_to(o, "| {} ({}) | {:.0f} | {} | {:.4g} | {} | {:.4g} | {:.4f} | {} | {} |\n", t.spec.name,
                   role_label(R.summaries[k].role), t.spec.sigma3 / 1e3, t.grains, t.spec.strain_rate, t.spec.eps,
                   t.dt, t.consolidation.sim_time, t.shear_steps, fmt_time(t.wall_s));
  }
  fmt::format_to(o, "\n");

  // ---- results
  fmt::format_to(o, "## Results\n\n");
  fmt::format_to(o, "![q against axial strain](fig_3_19_q_axial.png)\n\n");
  fmt::format_to(o, "![volumetric strain against axial strain](fig_3_20_volumetric_axial.png)\n\n");
  fmt::format_to(o, "![Mohr circles at peak](fig_3_20_mohr_peak.png)\n\n");
  fmt::format_to(o, "![Mohr circles at the residual state](fig_5_23_mohr_residual.png)\n\n");
  if (mid) {
    fmt::format_to(o,
                   "![rotations at the end](fig_3_18_rotation_end.png)\n\nGrains of the {} test at the end "
                   "(eps_a = {:.1f} %) coloured by the rotation accumulated since the start of shearing (colour "
                   "range clipped at the 98th percentile of |rotation|, {:.3g} rad); the same at the peak "
                   "(eps_a = {:.2f} %): [fig_3_18_rotation_peak.png](fig_3_18_rotation_peak.png).\n\n",
                   mid->spec.name, 100 * mid->end.eps_a, clips.at("end"), 100 * mid->peak.eps_a);
  }

  fmt::format_to(o, "### Ours against the thesis\n\n| quantity | ours | thesis | source of the thesis value |\n"
                    "|---|---|---|---|\n");
  for (const auto* s : mains) {
    const Metric* m1 = metric(R, "sigma1_peak_" + s->name);
    const Metric* mq = metric(R, "q_peak_" + s->name);
    const Metric* mp = metric(R, "phi_mob_peak_" + s->name);
    fmt::format_to(o, "| sigma_1 at peak, sigma_3 = {:.0f} kPa [kPa] | {} | {} | Table 3.4 |\n", s->sigma3_target / 1e3,
                   cell(m1->value, 1), cell(m1->thesis, 0));
    fmt::format_to(o, "| q at peak, sigma_3 = {:.0f} kPa [kPa] | {} | {} | Table 3.4 (sigma_1 - sigma_3) |\n",
                   s->sigma3_target / 1e3, cell(mq->value, 1), cell(mq->thesis, 0));
    fmt::format_to(o, "| mobilised friction at peak, sigma_3 = {:.0f} kPa [deg] | {} | {} | Table 3.4 with eq. 1.6 |\n",
                   s->sigma3_target / 1e3, cell(mp->value), cell(mp->thesis));
  }
  fmt::format_to(o, "| phi_peak (envelope, c free) [deg] | {} | {} | text of 3.7, Table 3.5 (30) |\n",
                 cell(R.peak.phi_deg), cell(thesis::phi_peak));
  fmt::format_to(o, "| c at peak [kPa] | {} | {} | Table 3.5 |\n", cell(R.peak.c / 1e3), cell(0.0, 0));
  fmt::format_to(o, "| phi_peak with c = 0 [deg] | {} | {} | |\n", cell(R.phi_peak_c0), cell(thesis::phi_peak));
  fmt::format_to(o, "| phi_c (residual envelope, c free) [deg] | {} | {} | Table 5.3 |\n", cell(R.residual.phi_deg),
                 cell(thesis::phi_c, 0));
  fmt::format_to(o, "| c at the residual state [kPa] | {} | - | |\n", cell(R.residual.c / 1e3));
  fmt::format_to(o, "| phi_c with c = 0 [deg] | {} | {} | |\n", cell(R.phi_res_c0), cell(thesis::phi_c, 0));
  fmt::format_to(o, "| grains | {} | more than 4000 | 3.7 |\n\n", S.grains.size());
  fmt::format_to(o,
                 "Envelope fits: least squares of t = (s1 - s3)/2 on s = (s1 + s3)/2 (GSL gsl_fit_linear), "
                 "sin phi = slope, c = intercept / cos phi; peak: R^2 = {:.4f}, standard error of phi {:.2g} deg and "
                 "of c {:.2g} kPa; residual: R^2 = {:.4f}, {:.2g} deg, {:.2g} kPa. Three circles leave one degree "
                 "of freedom, so these standard errors say how straight the three points lie, not how far "
                 "another sample would move them (the rate and time-step checks below say more).\n\n",
                 R.peak.r2, R.peak.phi_se_deg, R.peak.c_se / 1e3, R.residual.r2, R.residual.phi_se_deg,
                 R.residual.c_se / 1e3);

  fmt::format_to(o, "| sigma_3 [kPa] | eps_a at peak [%] | q_res [kPa] (sd) | phi_mob residual [deg] | "
                    "dq/d eps_a over the window [kPa per %] | eps_v min [%] (at eps_a [%]) | eps_v end [%] | "
                    "max dilatancy angle [deg] | mean I | max dev. of sigma_3 |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto* s : mains)
    fmt::format_to(o, "| {:.0f} | {:.2f} | {:.1f} ({:.1f}) | {:.2f} | {:+.2f} | {:+.3f} ({:.2f}) | {:+.3f} | {:.1f} | {:.2g} | {:.2f} % |\n",
                   s->sigma3_target / 1e3, 100 * s->eps_a_peak, s->q_res / 1e3, s->q_res_sd / 1e3, s->phi_mob_res,
                   s->q_res_slope / 1e3 / 100, 100 * s->eps_v_min, 100 * s->eps_a_at_eps_v_min, 100 * s->eps_v_end,
                   s->dilatancy_max_deg, s->inertial_number, 100 * s->sigma3_max_dev);
  fmt::format_to(o, "\n");

  // ---- checks
  fmt::format_to(o, "### Checks of the method\n\n");
  auto check_rows = [&](const std::string& role, const char* what) {
    for (const auto& c : R.summaries) {
      if (c.role != role) continue;
      const std::string p = role + "_";
      fmt::format_to(o,
                     "- **{}** ({}): q_peak {:+.2f} %, q_res {:+.2f} %, mobilised friction at peak {:+.2f} deg, final "
                     "volumetric strain {:+.3f} % (strain) against the reference.\n",
                     what, c.name, mval(R, p + "q_peak_rel_diff"), mval(R, p + "q_res_rel_diff"),
                     mval(R, p + "phi_mob_peak_diff"), mval(R, p + "eps_v_end_diff"));
    }
  };
  const TestResult* rate_t = nullptr;
  const TestResult* eps_t = nullptr;
  for (std::size_t k = 0; k < R.tests.size(); ++k) {
    if (R.summaries[k].role == "rate_check") rate_t = &R.tests[k];
    if (R.summaries[k].role == "eps_check") eps_t = &R.tests[k];
  }
  if (rate_t)
    fmt::format_to(o, "Strain rate: the {} test again at eps_dot = {:.4g} 1/s ({:.2g} times the study's rate).\n\n",
                   rate_t->spec.name, rate_t->spec.strain_rate, rate_t->spec.strain_rate / t0.spec.strain_rate);
  check_rows("rate_check", "half the strain rate");
  fmt::format_to(o, "\n![rate check, q](check_rate_q.png)\n![rate check, volumetric](check_rate_ev.png)\n\n");
  if (eps_t)
    fmt::format_to(o, "Time step: the study's sample ({} grains) at sigma_3 = {:.0f} kPa with eps = {} and eps = {}.\n\n",
                   eps_t->grains, eps_t->spec.sigma3 / 1e3, t0.spec.eps, eps_t->spec.eps);
  check_rows("eps_check", "half the time step");
  fmt::format_to(o, "\n![time-step check, q](check_eps_q.png)\n![time-step check, volumetric](check_eps_ev.png)\n\n");
  if (mids)
    fmt::format_to(o,
                   "Stress measures: over the {} test the Love-Weber deviator (s1 - s2 of eq. 4.7 over the wall "
                   "box) differs from the wall deviator by {:.2f} % of q_peak on average (instantaneous against "
                   "interval-mean values), and sigma_3 stays within {:.2f} % of its target.\n\n",
                   mids->name, 100 * mids->lw_vs_wall_q, 100 * mids->sigma3_max_dev);
  fmt::format_to(o, "![Love-Weber against wall stresses](check_lw_stress.png)\n\n");
  fmt::format_to(o, "The qualitative shape of a dense sand is asserted by `--size smoke` (the checks below).\n\n");
  // the readings the thesis leaves open, and the sensitivities
  {
    const TestSummary* ref = nullptr;
    std::vector<const TestSummary*> sens;
    for (const auto& s : R.summaries) {
      if (s.role == "psi_0" || s.role == "psi_1" || s.role == "lever_own" || s.role == "rough_platens" ||
          s.role == "sens_no_stick_slip" || s.role == "literal")
        sens.push_back(&s);
      if (s.role == "main" && s.name == "s3_100kPa") ref = &s;
    }
    const TestSummary* small_ref = ref;
    for (const auto& s : R.summaries)
      if (s.role == "small_ref") small_ref = &s;
    if (ref && !sens.empty()) {
      fmt::format_to(o,
                     "### Readings the thesis leaves open (sigma_3 = 100 kPa)\n\n"
                     "One run each on the study's sample ({} grains; the mu_k = mu_s row on the smoke sample at the "
                     "full size, against its own reference). R1 is the headline model; R0 reads chapter 3 "
                     "literally (no rolling resistance); R1b takes each grain's own radius as the lever of eq. 4.6 "
                     "(the thesis writes r_i) instead of the harmonic mean of the pair.\n\n"
                     "| reading | phi_mob at peak [deg] | phi_mob residual [deg] | q_peak [kPa] | change of q_peak | "
                     "contacts at lambda Fn at peak | eps_v end [%] |\n|---|---|---|---|---|---|---|\n",
                     R.sample.grains.size());
      fmt::format_to(o, "| R1: psi = {}, harmonic lever, smooth platens | {:.2f} | {:.2f} | {:.1f} | - | {:.1f} % | {:+.2f} |\n",
                     gc.rolling.psi, ref->phi_mob_peak, ref->phi_mob_res, ref->q_peak / 1e3, 100 * ref->roll_cap_peak,
                     100 * ref->eps_v_end);
      for (const auto* s : sens) {
        const TestSummary* base = s->role == "sens_no_stick_slip" ? small_ref : ref;
        fmt::format_to(o, "| {} | {:.2f} | {:.2f} | {:.1f} | {:+.1f} % | {:.1f} % | {:+.2f} |\n",
                       s->role == "sens_no_stick_slip" ? std::string("mu_k = mu_s (no stick-slip tooth)")
                                                       : role_label(s->role),
                       s->phi_mob_peak, s->phi_mob_res, s->q_peak / 1e3, 100 * (s->q_peak / base->q_peak - 1.0),
                       100 * s->roll_cap_peak, 100 * s->eps_v_end);
      }
      fmt::format_to(o, "\n");
      for (std::size_t k = 0; k < R.summaries.size(); ++k)
        if (R.summaries[k].role == "literal")
          fmt::format_to(o,
                         "The literal row runs eq. 4.5 as written (contact/rolling_shifted_normal_literal.hpp): its "
                         "consolidation ends when the unbalanced force ratio is below {} (it was {:.3g}; the law's "
                         "torques flip sign from step to step and never let it reach the {} of the other rows). At "
                         "the peak the median |M| / (lambda Fn) is {:.2f}: the torque is at its cap, but its sign "
                         "follows the spin of the step, so it adds {:+.2f} deg to R0 (no rolling resistance) where "
                         "the spring adds {:+.2f} deg.\n\n",
                         R.tests[k].consolidation.unbalanced_tolerance, R.tests[k].consolidation.unbalanced,
                         R.tests[k].spec.unbalanced_tolerance, R.summaries[k].roll_mob_peak,
                         R.summaries[k].phi_mob_peak - mval(R, "psi_0_phi_mob_peak"),
                         ref->phi_mob_peak - mval(R, "psi_0_phi_mob_peak"));
    }
  }
  // contact mobilisation
  {
    fmt::format_to(o,
                   "### Contact mobilisation\n\nOver the loaded grain-grain contacts: the rolling torque against its "
                   "cap, |M| / (lambda Fn) (eq. 4.5-4.6; 1 = rolling), and the friction against its cap, "
                   "|Ft| / (mu_s Fn); at the peak row and as the mean of the rows of the residual window.\n\n"
                   "| sigma_3 [kPa] | at lambda Fn, peak | median \\|M\\|/(lambda Fn), peak | at lambda Fn, residual | "
                   "median, residual | median \\|Ft\\|/(mu_s Fn), peak | same, residual |\n|---|---|---|---|---|---|---|\n");
    for (const auto* s : mains)
      fmt::format_to(o, "| {:.0f} | {:.1f} % | {:.3f} | {:.1f} % | {:.3f} | {:.3f} | {:.3f} |\n", s->sigma3_target / 1e3,
                     100 * s->roll_cap_peak, s->roll_mob_peak, 100 * s->roll_cap_res, s->roll_mob_res, s->fric_mob_peak,
                     s->fric_mob_res);
    fmt::format_to(o, "\n![rolling mobilisation](rolling_mobilisation.png)\n\n");
  }
  // phi_c at fixed strains, stresses on the initial dimensions
  {
    fmt::format_to(o, "### phi_c read at fixed axial strains, and the peak on the initial dimensions\n\n"
                      "| reading | phi [deg] | thesis [deg] |\n|---|---|---|\n");
    for (std::size_t k = 0; k < R.phi_c_strains.size(); ++k)
      fmt::format_to(o, "| phi_c at eps_a = {:.0f} % (circles of the mean stresses over +-1 %) | {:.2f} | {:.0f} |\n",
                     100 * R.phi_c_strains[k], R.phi_c_at_strain[k], thesis::phi_c);
    fmt::format_to(o, "| phi_c, residual window (last {:.0f} %) | {:.2f} | {:.0f} |\n", 100 * R.residual_window,
                   R.residual.phi_deg, thesis::phi_c);
    fmt::format_to(o, "| phi_peak, stresses on the current dimensions (headline) | {:.2f} | {:.2f} |\n", R.peak.phi_deg,
                   thesis::phi_peak);
    fmt::format_to(o, "| phi_peak, forces over the initial width and height (c = {:.2f} kPa) | {:.2f} | {:.2f} |\n\n",
                   R.peak_initial.c / 1e3, R.peak_initial.phi_deg, thesis::phi_peak);
  }

  // ---- discussion
  fmt::format_to(o, "## Discussion\n\n");
  const double dphi = R.peak.phi_deg - thesis::phi_peak;
  const double dphic = R.residual.phi_deg - thesis::phi_c;
  double lever_peak = 0, overlap_peak = 0;
  if (mid) {
    // rolling lever of eq. 4.6 and overlap at the peak row of the middle test
    for (const auto& r : mid->rows)
      if (r.eps_a == mid->peak.eps_a) { lever_peak = r.rolling_lever; overlap_peak = r.overlap_ratio; }
  }
  auto lo_hi = [&](auto f) {
    double lo = 1e300, hi = -1e300;
    for (const auto* s : mains) { lo = std::min(lo, f(*s)); hi = std::max(hi, f(*s)); }
    return std::make_pair(lo, hi);
  };
  const auto ep = lo_hi([](const TestSummary& s) { return 100 * s.eps_a_peak; });
  const auto vmin = lo_hi([](const TestSummary& s) { return 100 * s.eps_v_min; });
  const auto vend = lo_hi([](const TestSummary& s) { return 100 * s.eps_v_end; });
  bool all_pass = true;
  for (const auto& c : R.checks) all_pass = all_pass && (c.pass || !c.asserted);
  fmt::format_to(o,
                 "**Shape.** {} The deviator rises to a peak at {:.1f} to {:.1f} % axial strain and then softens; "
                 "the volumetric strain first contracts (its minimum is {:.2f} to {:.2f} %) and then dilates "
                 "(to {:+.2f} to {:+.2f} % at the end of the test), the behaviour the thesis describes for its "
                 "dense samples (3.7, 5.9.2).\n\n",
                 all_pass ? "Every qualitative check passes." : "Not every qualitative check passes (see Checks).",
                 ep.first, ep.second, vmin.second, vmin.first, vend.first, vend.second);

  const double rate_dq = mval(R, "rate_check_q_peak_rel_diff"), eps_dq = mval(R, "eps_check_q_peak_rel_diff");
  const double sens_ss = mval(R, "sens_no_stick_slip_phi_mob_peak_diff");
  fmt::format_to(o,
                 "**Peak strength.** Our peak envelope gives phi_peak = {:.2f} deg against the thesis's {:.2f} deg "
                 "({:+.2f} deg), and c = {:.2f} kPa against 0; sigma_1 at peak is {} against 153, 307 and "
                 "452 kPa. ",
                 R.peak.phi_deg, thesis::phi_peak, dphi, R.peak.c / 1e3,
                 [&] {
                   std::string t;
                   for (std::size_t k = 0; k < mains.size(); ++k)
                     t += fmt::format("{}{:.0f}", k ? (k + 1 == mains.size() ? " and " : ", ") : "",
                                      mains[k]->sigma1_peak / 1e3);
                   return t + " kPa";
                 }());
  if (std::abs(dphi) <= 1.0) {
    fmt::format_to(o, "The two agree to within a degree.\n\n");
  } else {
    fmt::format_to(
        o,
        "Our sample is {} by {:.1f} deg. The difference is larger than what our own checks move: the fit's "
        "standard error is {:.2f} deg, half the strain rate changes q_peak by {:+.1f} % and half the time step by "
        "{:+.1f} %. The thesis does not give everything that sets the peak; what we chose, and how much it "
        "matters where we measured it:\n\n",
        dphi < 0 ? "weaker" : "stronger", std::abs(dphi), R.peak.phi_se_deg, rate_dq, eps_dq);
    fmt::format_to(
        o,
        "- *Rolling resistance* (eq. 4.5-4.6, psi = {}, as an elastic-plastic rolling spring). At the peak of "
        "the {} test {:.1f} % of the loaded contacts roll at lambda Fn (median |M| / (lambda Fn) {:.2f}); the "
        "mean overlap is {:.3g} r and the mean lever {:.3g} r. psi = 0 changes the mobilised friction at peak by "
        "{:+.2f} deg, psi = 1 by {:+.2f} deg, each grain's own lever by {:+.2f} deg (table above). The lever "
        "grows only as the square root of the overlap, so at these stresses it stays a small fraction of r.\n",
        gc.rolling.psi, mid ? mid->spec.name : "", mids ? 100 * mids->roll_cap_peak : nan_v,
        mids ? mids->roll_mob_peak : nan_v, overlap_peak, lever_peak, mval(R, "psi_0_phi_mob_peak_diff"),
        mval(R, "psi_1_phi_mob_peak_diff"), mval(R, "lever_own_phi_mob_peak_diff"));
    fmt::format_to(
        o,
        "- *Stick-slip friction* (eq. 3.5-3.8). A sliding contact saws between mu_s Fn and (2 mu_k - mu_s) Fn "
        "= {:.2g} Fn, mean mu_k Fn = {:.2g} Fn. Running with mu_k = mu_s = {:.2g} instead changes the "
        "mobilised friction at peak by {:+.2f} deg on the smoke sample.\n",
        2 * gc.tangential.mu_k - gc.tangential.mu_s, gc.tangential.mu_k, gc.tangential.mu_s, sens_ss);
    fmt::format_to(
        o,
        "- *Boundaries.* Our platens and lateral walls are smooth (not described in the thesis). Rough platens "
        "(the grains' friction) change the mobilised friction at peak by {:+.2f} deg and q_peak by {:+.1f} %.\n",
        mval(R, "rough_platens_phi_mob_peak_diff"), mval(R, "rough_platens_q_peak_rel_diff"));
    fmt::format_to(
        o,
        "- *Sample.* {} grains (the thesis: more than 4000) from a Voivret distribution with a = b = {} (the "
        "thesis gives no shape parameters), porosity {:.3f} and coordination {:.2f} after the frictionless "
        "compression (the thesis gives neither). A denser or better-connected sample peaks higher.\n\n",
        S.grains.size(), rc.a, S.porosity, S.coordination);
    // which reading comes closest to the thesis at 100 kPa (Table 3.4 with eq. 1.6)
    const double th_mob = mval_thesis(R, "phi_mob_peak_s3_100kPa");
    std::string best;
    double best_d = 1e300;
    std::string rows;
    auto reading = [&](const std::string& label, const std::string& key) {
      const Metric* m = metric(R, key);
      if (!m || !std::isfinite(m->value)) return;
      const double d = m->value - th_mob;
      rows += fmt::format("{}{} {:.2f} deg ({:+.2f})", rows.empty() ? "" : ", ", label, m->value, d);
      if (std::abs(d) < best_d) { best_d = std::abs(d); best = label; }
    };
    reading("R1", "phi_mob_peak_s3_100kPa");
    reading("R0", "psi_0_phi_mob_peak");
    reading("R1b", "lever_own_phi_mob_peak");
    reading("rough platens", "rough_platens_phi_mob_peak");
    reading("psi = 1", "psi_1_phi_mob_peak");
    fmt::format_to(o,
                   "**Against the thesis, reading by reading** (mobilised friction at the 100 kPa peak; thesis "
                   "{:.2f} deg): {}. The closest is {}, {:.1f} deg away; none of the readings the thesis leaves "
                   "open reaches it, and the thesis's value lies between R0 (no rolling resistance) and R1. {}\n\n",
                   th_mob, rows, best, best_d,
                   R.options.settings.empty()
                       ? "With a rolling resistance that acts, psi = 0.5 makes our sample stronger than the thesis's; "
                         "psi is a parameter the thesis gives, so this reading does not tune it (the calibrated "
                         "reading does, in the open: reports/calibration/)."
                       : "This run is at the reading " + R.options.reading_label() +
                             ", not the thesis's parameters as written.");
  }
  {
    const auto ph = lo_hi([](const TestSummary& s) { return s.phi_mob_peak; });
    const double trend = mains.back()->phi_mob_peak - mains.front()->phi_mob_peak;
    fmt::format_to(o,
                   "The mobilised friction at peak runs from {:.2f} to {:.2f} deg over the three confinements ({}); "
                   "the thesis's Table 3.4 gives {:.2f}, {:.2f} and {:.2f} deg.\n\n",
                   ph.first, ph.second,
                   std::abs(trend) < 1.0 ? "nearly constant, as a straight envelope through the origin needs"
                                         : (trend > 0 ? "rising with sigma_3" : "falling with sigma_3"),
                   mval_thesis(R, "phi_mob_peak_" + mains[0]->name), mval_thesis(R, "phi_mob_peak_" + mains[1]->name),
                   mval_thesis(R, "phi_mob_peak_" + mains[2]->name));
  }
  {
    const auto sl = lo_hi([](const TestSummary& s) { return s.q_res_slope / 1e5; });  // kPa per %
    const auto sd = lo_hi([](const TestSummary& s) { return s.q_res_sd / 1e3; });
    const auto pr = lo_hi([](const TestSummary& s) { return s.phi_mob_res; });
    double worst = 0;  // change of q over the window relative to q_res
    for (const auto* s : mains) worst = std::max(worst, std::abs(s->q_res_slope) * R.residual_window / s->q_res);
    fmt::format_to(o,
                   "**Residual state.** phi_c = {:.2f} deg (c = {:.2f} kPa; {:.2f} deg with c = 0) against the "
                   "thesis's 20 deg (Table 5.3; {:+.2f} deg); the mobilised friction of the residual circles is "
                   "{:.2f} to {:.2f} deg. Over the last {:.0f} % of strain q changes by {:+.2f} to {:+.2f} kPa per "
                   "% of strain (at most {:.0f} % of q_res across the window) with a standard deviation of {:.1f} to "
                   "{:.1f} kPa: {}. Once a shear band carries the deformation the platen load reflects that band, "
                   "some grains wide, so the residual values of a 2D sample fluctuate more than the "
                   "peak; the residual envelope's fit has R^2 = {:.3f} and a standard error of phi of {:.2g} "
                   "deg.\n\n",
                   R.residual.phi_deg, R.residual.c / 1e3, R.phi_res_c0, dphic, pr.first, pr.second,
                   100 * R.residual_window, sl.first, sl.second, 100 * worst, sd.first, sd.second,
                   worst < 0.1 ? "the tests end on a plateau"
                               : "at least one test is still drifting, so its residual value is an estimate",
                   R.residual.r2, R.residual.phi_se_deg);
  }
  {
    const double rate_dr = mval(R, "rate_check_q_res_rel_diff"), eps_dr = mval(R, "eps_check_q_res_rel_diff");
    const double sd_rel = mids ? 100 * mids->q_res_sd / mids->q_res : nan_v;
    const bool peak_ok = std::abs(rate_dq) <= 5 && std::abs(eps_dq) <= 5;
    const bool res_ok = std::abs(rate_dr) <= 10 && std::abs(eps_dr) <= 10;
    fmt::format_to(o,
                   "**Quasi-static and converged.** Halving the strain rate changes q_peak by {:+.1f} % and the "
                   "residual q by {:+.1f} %; halving the time step changes them by {:+.1f} % and {:+.1f} % (one "
                   "run each; a granular sample's trajectory diverges from round-off on, so some difference "
                   "remains between any two runs, and within one test the residual q has a standard deviation of "
                   "{:.0f} % of its mean at 100 kPa). {} {} The mean inertial number of a test is at most {:.2g}.\n",
                   rate_dq, rate_dr, eps_dq, eps_dr, sd_rel,
                   peak_ok ? "The peak moves by less than 5 %, small against the differences to the thesis."
                           : "The peak moves by more than 5 %: it is not yet independent of that choice.",
                   res_ok ? "The residual state moves by less than 10 %, of the order of its own fluctuation."
                          : "The residual state moves by more than 10 %: phi_c is uncertain by more than the "
                            "fit's standard error says.",
                   std::max({mains[0]->inertial_number, mains[1]->inertial_number, mains[2]->inertial_number}));
  }
  // The sections: the study layer writes the title line, the header, the metric table, the
  // checks and the index around them (validation/study/report_writer.hpp).
  const std::string md = fmt::to_string(b);
  auto between = [&](const std::string& from, const std::string& to) {
    const std::size_t a = md.find(from);
    if (a == std::string::npos) return std::string();
    const std::size_t s0 = a + from.size();
    const std::size_t e = to.empty() ? md.size() : md.find(to, s0);
    return md.substr(s0, e == std::string::npos ? std::string::npos : e - s0);
  };
  study::Text t;
  t.title = "# Conventional biaxial compression (thesis 3.7, Figs. 3.16-3.20, Tables 3.4-3.5)";
  t.setup = md.substr(0, md.find("## Set-up\n\n")) + between("## Set-up\n\n", "## Results\n\n");
  t.results = between("## Results\n\n", "## Discussion\n\n");
  t.discussion = between("## Discussion\n\n", "");
  t.regenerate = fmt::format(
      "The HDF5 files (`biaxial.h5`: every recorded row of every test and the grain snapshots; `sample.h5`: the "
      "prepared sample{}) are written beside this report but not kept in the repository (several MB each). "
      "`dem2d reproduce biaxial --size {} --jobs 2` regenerates them with everything else; add `--reuse-sample` "
      "to start from an existing `sample.h5` of the same recipe. The PDF twins of the two rotation pictures (a few MB "
      "each) are not kept either: `gnuplot fig_3_18_rotation_end.gp` in this folder redraws them from the `.dat` "
      "beside them.\n",
      R.has_separate_eps_sample ? "; `sample_eps_check.h5`: the smoke sample of the time-step check" : "", R.options.size);
  return t;
}

}  // namespace

study::Text write_report(const StudyResult& R, double wall_s) {
  namespace fs = std::filesystem;
  const std::string dir = R.options.out;
  fs::create_directories(dir);
  // PDF twins: an SVG of a few thousand circles weighs several MB (plot/gnuplot.hpp).
  const plot::VectorFormat saved = plot::vector_format();
  plot::set_vector_format(plot::VectorFormat::pdf);

  // Fig. 3.16: grain size distribution
  const sample::VoivretPsd psd{R.sample.recipe.dmin, R.sample.recipe.dmax, R.sample.recipe.a, R.sample.recipe.b};
  plot::plot_gsd(sample::empirical_cumulative(R.sample.diameters),
                 [&](double d) { return psd.cumulative_area_fraction(d); }, psd.dmin, psd.dmax,
                 dir + "/fig_3_16_gsd.png");

  // Figs. 3.19, 3.20: the three main tests
  std::vector<plot::Line> q, ev;
  std::vector<cell::Circle> pk, rs;
  std::vector<std::string> labels;
  int c = 0;
  const TestResult* mid = nullptr;
  for (std::size_t k = 0; k < R.tests.size(); ++k) {
    const auto& s = R.summaries[k];
    if (s.role != "main") continue;
    const auto& t = R.tests[k];
    const std::string style = fmt::format("lines lc rgb 0x{}", colours[c++ % 4] + 1);
    const std::string lab = fmt::format("sigma_3 = {:.0f} kPa", s.sigma3_target / 1e3);
    q.push_back(line_of(t, lab, style, [](const Row& r) { return 100 * r.eps_a; }, [](const Row& r) { return r.q / 1e3; }));
    ev.push_back(line_of(t, lab, style, [](const Row& r) { return 100 * r.eps_a; }, [](const Row& r) { return 100 * r.eps_v; }));
    pk.push_back({s.sigma1_peak, s.sigma3_peak});
    rs.push_back({s.sigma1_res, s.sigma3_res});
    labels.push_back(lab);
    if (std::abs(s.sigma3_target - 100e3) < 1) mid = &t;
  }
  plot::plot_lines(q, "axial strain [%]", "deviatoric stress q = sigma_1 - sigma_3 [kPa]",
                   dir + "/fig_3_19_q_axial.png", false, false, "deviatoric stress against axial strain");
  plot::plot_lines(ev, "axial strain [%]", "volumetric strain (dilation > 0) [%]",
                   dir + "/fig_3_20_volumetric_axial.png", false, false, "volumetric strain against axial strain");
  cell::plot_mohr({{"", pk, labels, R.peak}}, "Mohr circles at peak", dir + "/fig_3_20_mohr_peak.png");
  cell::plot_mohr({{"", rs, labels, R.residual}},
            fmt::format("Mohr circles at the residual state (last {:.0f} % of axial strain)", 100 * R.residual_window),
            dir + "/fig_5_23_mohr_residual.png");

  // Fig. 3.18: rotations in the middle test
  std::map<std::string, double> clips;
  if (mid) {
    clips["end"] = plot_rotation(mid->end,
                                 fmt::format("{}: accumulated rotation at eps_a = {:.1f} %", mid->spec.name,
                                             100 * mid->end.eps_a),
                                 dir + "/fig_3_18_rotation_end.png");
    clips["peak"] = plot_rotation(mid->peak,
                                  fmt::format("{}: accumulated rotation at the peak, eps_a = {:.2f} %",
                                              mid->spec.name, 100 * mid->peak.eps_a),
                                  dir + "/fig_3_18_rotation_peak.png");
  }

  // checks: rate and time step against their references
  auto pair_plot = [&](const std::string& role, const std::string& ref_role, const std::string& stem,
                       const std::string& what) {
    const TestResult *a = nullptr, *b = nullptr;
    for (std::size_t k = 0; k < R.tests.size(); ++k)
      if (R.summaries[k].role == role) b = &R.tests[k];
    if (!b) return;
    for (std::size_t k = 0; k < R.tests.size(); ++k)
      if (R.summaries[k].role == ref_role && R.tests[k].spec.name == b->spec.name &&
          R.tests[k].grains == b->grains)
        a = &R.tests[k];
    if (!a)
      for (std::size_t k = 0; k < R.tests.size(); ++k)
        if (R.summaries[k].role == "main" && R.tests[k].spec.name == b->spec.name && R.tests[k].grains == b->grains)
          a = &R.tests[k];
    if (!a) return;
    auto lab = [&](const TestResult& t) {
      return fmt::format("eps_dot = {:.3g} 1/s, eps = {}", t.spec.strain_rate, t.spec.eps);
    };
    std::vector<plot::Line> lq = {
        line_of(*a, lab(*a), "lines lc rgb 0x1b9e77", [](const Row& r) { return 100 * r.eps_a; },
                [](const Row& r) { return r.q / 1e3; }),
        line_of(*b, lab(*b), "lines lc rgb 0xd95f02", [](const Row& r) { return 100 * r.eps_a; },
                [](const Row& r) { return r.q / 1e3; })};
    std::vector<plot::Line> lv = {
        line_of(*a, lab(*a), "lines lc rgb 0x1b9e77", [](const Row& r) { return 100 * r.eps_a; },
                [](const Row& r) { return 100 * r.eps_v; }),
        line_of(*b, lab(*b), "lines lc rgb 0xd95f02", [](const Row& r) { return 100 * r.eps_a; },
                [](const Row& r) { return 100 * r.eps_v; })};
    const std::string title = fmt::format("{}: {} ({} grains)", what, b->spec.name, b->grains);
    plot::plot_lines(lq, "axial strain [%]", "q [kPa]", dir + "/" + stem + "_q.png", false, false, title);
    plot::plot_lines(lv, "axial strain [%]", "volumetric strain (dilation > 0) [%]", dir + "/" + stem + "_ev.png",
                     false, false, title);
  };
  pair_plot("rate_check", "main", "check_rate", "strain-rate check");
  pair_plot("eps_check", "main", "check_eps", "time-step check");
  if (mid && !mid->peak.rolling_mob.empty()) {
    // distribution of |M| / (lambda Fn) over the loaded contacts, at the peak and at the end
    auto hist = [](const std::vector<double>& v, const std::string& label, const std::string& style) {
      constexpr int bins = 20;
      std::vector<double> c(bins, 0.0);
      for (double m : v) c[std::min(bins - 1, int(std::min(m, 1.0) * bins))] += 1.0;
      plot::Line l;
      l.title = label;
      l.style = style;
      for (int k = 0; k < bins; ++k) {
        l.x.push_back((k + 0.5) / bins);
        l.y.push_back(100.0 * c[std::size_t(k)] / double(std::max<std::size_t>(1, v.size())));
      }
      return l;
    };
    std::vector<plot::Line> l = {
        hist(mid->peak.rolling_mob, fmt::format("peak (eps_a = {:.1f} %)", 100 * mid->peak.eps_a), "linespoints lc rgb 0x1b9e77"),
        hist(mid->end.rolling_mob, fmt::format("end (eps_a = {:.1f} %)", 100 * mid->end.eps_a), "linespoints lc rgb 0xd95f02")};
    plot::plot_lines(l, "|M| / (lambda Fn)", "contacts [%] per bin of 0.05", dir + "/rolling_mobilisation.png", false,
                     false, fmt::format("{}: rolling mobilisation of the loaded grain-grain contacts", mid->spec.name));
  }

  if (mid) {
    auto ea = [](const Row& r) { return 100 * r.eps_a; };
    std::vector<plot::Line> l = {
        line_of(*mid, "q from the walls (interval mean)", "lines lc rgb 0x1b9e77", ea, [](const Row& r) { return r.q / 1e3; }),
        line_of(*mid, "s1 - s2, Love-Weber (eq. 4.7, at the row)", "lines lc rgb 0xd95f02", ea,
                [](const Row& r) { return (r.lw_s1 - r.lw_s2) / 1e3; }),
        line_of(*mid, "sigma_3 from the lateral walls", "lines lc rgb 0x7570b3", ea, [](const Row& r) { return r.sigma3 / 1e3; }),
        line_of(*mid, "s2, Love-Weber", "lines lc rgb 0xe7298a", ea, [](const Row& r) { return r.lw_s2 / 1e3; })};
    plot::plot_lines(l, "axial strain [%]", "stress [kPa]", dir + "/check_lw_stress.png", false, false,
                     fmt::format("{}: wall stresses and the Love-Weber stress", mid->spec.name));
  }
  plot::set_vector_format(saved);

  write_h5(R, dir + "/biaxial.h5", study::source_commit(), wall_s);
  return write_report_md(R, wall_s, clips);
}

}  // namespace dem2d::biaxial
