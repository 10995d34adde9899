#include "validation/laws/laws_study.hpp"

#include "core/types.hpp"
#include "validation/laws/laws_data.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"
#include "verification/tangential_incline_onset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace dem2d::laws {

namespace {

using study::Check;
using study::Item;
using study::Metric;
using study::no_value;
using study::Options;
using study::Report;

// ---------------------------------------------------------------------------------------
// The plan. Every scene is small (one or two grains), so both sizes run the verification
// cases' default step (eps = 0.02, thesis eq. 2.27); full adds the visco-elastic law of
// Table 3.1 to the tray (the thesis draws three laws) and holds the plate longer.
// ---------------------------------------------------------------------------------------

constexpr double thesis_vp_bottom = 2.65;  // s, thesis 3.5.2: visco-plastic grain 1 reaches the bottom
constexpr double thesis_ft_hold = 0.6;     // N, thesis 3.5.2: stick-slip tangential force "close to 0.6 N"

struct Plan {
  std::vector<TangentialLawKind> tray_laws;
  double hold_s = 0.06;             // plate held at tan(beta) = mu_s [s]
  std::size_t tray_bin = 500;       // steps per recorded bin of the tray (1.3 ms)
  bool find_gap = false;            // search the tray gap for the thesis's visco-plastic time
};

Plan plan_for(const std::string& size) {
  Plan p;
  p.tray_laws = {TangentialLawKind::coulomb, TangentialLawKind::visco_plastic, TangentialLawKind::stick_slip};
  if (size == "full") {
    p.tray_laws.insert(p.tray_laws.begin() + 2, TangentialLawKind::visco_elastic);
    p.hold_s = 0.1;
    p.find_gap = true;
  }
  return p;
}

std::string law_name(TangentialLawKind k) {
  switch (k) {
    case TangentialLawKind::coulomb: return "coulomb";
    case TangentialLawKind::visco_plastic: return "visco_plastic";
    case TangentialLawKind::visco_elastic: return "visco_elastic";
    case TangentialLawKind::stick_slip: return "stick_slip";
    default: return "none";
  }
}
std::string law_title(TangentialLawKind k) {
  switch (k) {
    case TangentialLawKind::coulomb: return "Coulomb";
    case TangentialLawKind::visco_plastic: return "visco-plastic";
    case TangentialLawKind::visco_elastic: return "visco-elastic";
    case TangentialLawKind::stick_slip: return "stick-slip";
    default: return "none";
  }
}

// One independent run of the study.
struct Job {
  enum Kind { driven, tray, incline, vp_gap } kind;
  TangentialLawKind law = TangentialLawKind::stick_slip;
};
struct JobResult {
  verify::DrivenGrainRun driven;
  verify::TrayRun tray;
  InclineFigures incline;
  double incline_wall_s = 0, incline_dt = 0;
  // incline reductions (the per-step rows are not kept)
  double tan_first_slip = 0, pre_onset_dev = 0, steady_friction = 0, steady_accel = 0, early_mean = 0;
  double stick_slip_mean = 0, steady_after = 0;
  int early_teeth = 0;
  // vp_gap: the gap e at which the visco-plastic grain reaches the bottom at the thesis's time
  double gap_e = 0, gap_lo = 0, gap_hi = 0;
  int gap_runs = 0;
};

// The visco-plastic fall time grows without bound as the gap e = 4 r - L closes on the least
// gap e* at which normal forces alone hold grain 1 (20.3 um, tangential_laws_tray.cpp): its
// friction is viscous, so it only slows the fall, and near e* the weight the wedge leaves to
// it is small. Bisection on e for t_bottom = 2.65 s between a gap that falls fast (20.2 um:
// 0.26 s) and one that holds (21 um); keeps the run closest to the thesis's time.
void find_vp_gap(const verify::TrayGeometry& geo0, std::size_t bin, const ScenePatchPtr& patch, JobResult& R) {
  double lo = 20.2e-6, hi = 21e-6, best = -1;
  for (int i = 0; i < 14; ++i) {
    verify::TrayGeometry g = geo0;
    g.e = 0.5 * (lo + hi);
    verify::TrayRun t = verify::tray_run(TangentialLawKind::visco_plastic, 1.0, g, 3.0, bin, patch);
    ++R.gap_runs;
    if (t.t_bottom > 0 && (best < 0 || std::abs(t.t_bottom - thesis_vp_bottom) < std::abs(best - thesis_vp_bottom))) {
      best = t.t_bottom;
      R.gap_e = g.e;
      R.tray = std::move(t);
    }
    if (R.tray.t_bottom > 0 && std::abs(best - thesis_vp_bottom) < 0.01) break;
    if (t.t_bottom < 0 || t.t_bottom > thesis_vp_bottom) hi = g.e; else lo = g.e;
  }
  R.gap_lo = lo;
  R.gap_hi = hi;
}

double rel(double v, double ref) { return (v - ref) / std::abs(ref); }

// Coulomb at the tray: the hold budget grows as 1/dt (the creep speed is proportional to dt,
// see verification/tangential_laws_tray.cpp); 3 s, the thesis's Fig. 3.11 window, for the others.
double tray_hold(TangentialLawKind k) { return k == TangentialLawKind::coulomb ? 8.0 : 3.0; }

// The tilting plate: runs the scene and reduces its per-step rows to the figures' series and
// the phases of thesis 3.5.3 (before the onset, transition, stick-slip, steady sliding).
void run_incline(double hold_s, const ScenePatchPtr& patch, JobResult& R) {
  const verify::InclineRun run = verify::incline_run(1.0, hold_s, patch);
  const auto& rows = run.rows;
  InclineFigures& F = R.incline;
  F.P = run.P; F.mu_s = run.mu_s; F.mu_k = run.mu_k; F.g = run.g;
  R.incline_wall_s = run.wall_s;
  R.incline_dt = run.dt;
  std::size_t k_stop = rows.size() - 1;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].beta == rows[k - 1].beta) { k_stop = k - 1; break; }
  F.t_stop = rows[k_stop].t;
  F.beta_hold = rows[k_stop].beta;
  std::size_t k_slip = rows.size() - 1, k_last_stick = k_stop;
  for (std::size_t k = 0; k < rows.size(); ++k) if (rows[k].slip) { k_slip = k; break; }
  for (std::size_t k = k_stop; k < rows.size(); ++k) if (!rows[k].slip) k_last_stick = k;
  F.t_first_slip = rows[k_slip].t;
  R.tan_first_slip = std::tan(rows[k_slip].beta);
  const std::size_t k_steady = std::min(k_last_stick + 1, rows.size() - 1);
  F.t_steady = rows[k_steady].t;
  F.v_steady = -rows[k_steady].vt;
  // before the onset: Fs against P sin(beta), leaving out the first 0.05 s (the contact
  // oscillators excited by the start of the rotation)
  for (std::size_t k = 0; k < k_stop; ++k)
    if (rows[k].t >= 0.05)
      R.pre_onset_dev = std::max(R.pre_onset_dev, std::abs(rows[k].ft - run.P * std::sin(rows[k].beta)) /
                                                      (run.P * std::sin(rows[k].beta)));
  // steady sliding: mean Fs / Fn and the down-slope acceleration (least squares), from
  // 0.02 s after the stop (the normal bounce of the sudden stop has decayed by e^-12)
  double sf = 0, sn = 0, n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = k_steady; k < rows.size(); ++k) {
    if (rows[k].t < F.t_stop + 0.02) continue;
    sf += rows[k].ft / rows[k].fn; sn += rows[k].fn; n += 1;
    const double v = -rows[k].vt;
    sx += rows[k].t; sy += v; sxx += rows[k].t * rows[k].t; sxy += rows[k].t * v;
  }
  R.steady_friction = n > 0 ? sf / n : no_value;
  F.fn_hold = n > 0 ? sn / n : no_value;
  R.steady_accel = n > 10 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : no_value;
  R.steady_after = F.t_steady - F.t_stop;
  // stick-slip phase: the teeth between consecutive slips from the first slip to the
  // steady sliding; the mean Fs / Fn of the first teeth (well resolved, thesis: close to
  // mu_k) and of the whole phase
  std::vector<std::size_t> S;
  for (std::size_t k = k_slip; k <= k_steady; ++k) if (rows[k].slip && (k == 0 || !rows[k - 1].slip)) S.push_back(k);
  // the first tooth follows the transition (the normal bounce): start from the second
  const std::size_t first = S.size() > 3 ? 1 : 0;
  const std::size_t last = std::min<std::size_t>(S.size() - 1, first + 3);
  double se = 0, ne = 0;
  for (std::size_t k = (S.empty() ? 0 : S[first]); !S.empty() && k < S[last]; ++k) { se += rows[k].ft / rows[k].fn; ne += 1; }
  R.early_mean = ne > 0 ? se / ne : no_value;
  R.early_teeth = S.empty() ? 0 : int(last - first);
  double sm = 0, nm = 0;
  for (std::size_t k = k_slip; k < k_steady; ++k) { sm += rows[k].ft / rows[k].fn; nm += 1; }
  R.stick_slip_mean = nm > 0 ? sm / nm : no_value;
  // the series of the figures
  F.fs_over_p = verify::BinnedSeries(1000);
  F.tan_beta = verify::BinnedSeries(1000);
  F.v_hold = verify::BinnedSeries(20);
  F.fs_zoom = verify::BinnedSeries(2);
  F.v_zoom = verify::BinnedSeries(2);
  // the zoom: four times the stick-slip phase, at least 2 ms
  const double t_zoom = F.t_stop + std::max(2e-3, 4 * (F.t_steady - F.t_stop));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    F.fs_over_p.add(rows[k].t, rows[k].ft / run.P);
    F.tan_beta.add(rows[k].t, std::tan(rows[k].beta));
    if (k >= k_stop) F.v_hold.add(rows[k].t, -rows[k].vt);
    if (k >= k_stop && rows[k].t <= t_zoom) { F.fs_zoom.add(rows[k].t, rows[k].ft); F.v_zoom.add(rows[k].t, -rows[k].vt); }
  }
  for (auto* b : {&F.fs_over_p, &F.tan_beta, &F.v_hold, &F.fs_zoom, &F.v_zoom}) b->finish();
}

// ---------------------------------------------------------------------------------------
// Reductions of the driven grain (Fig. 3.9): every tooth between consecutive slips.
// ---------------------------------------------------------------------------------------
struct Teeth {
  int n = 0;
  double max_mean = 0, max_dev = 0;  // stick maxima: mean, and max |max - mu_s Fn| / (mu_s Fn)
  double min_mean = 0, min_dev = 0;  // minima (the slip step), max |min - Fs_min| / Fs_min
  double mean = 0;                   // force over whole teeth
  double period = 0;                 // mean displacement per tooth
  double slip_jump = 0;              // mean slip per event
};

Teeth teeth_of(const verify::DrivenGrainRun& d) {
  Teeth T;
  std::vector<std::size_t> S;
  for (std::size_t k = 0; k < d.slip.size(); ++k) if (d.slip[k]) S.push_back(k);
  if (S.size() < 3) return T;
  const double hi = d.mu_s * d.Fn, lo = (2 * d.mu_k - d.mu_s) * d.Fn;
  for (std::size_t i = 0; i + 1 < S.size(); ++i) {
    double mx = -1e300, mn = 1e300;
    for (std::size_t k = S[i]; k < S[i + 1]; ++k) { mx = std::max(mx, d.ft[k]); mn = std::min(mn, d.ft[k]); }
    T.max_mean += mx; T.min_mean += mn;
    T.max_dev = std::max(T.max_dev, std::abs(mx - hi) / hi);
    T.min_dev = std::max(T.min_dev, std::abs(mn - lo) / lo);
    T.period += d.x[S[i + 1]] - d.x[S[i]];
    // slip = displacement - spring; its jump at the slip step S[i + 1]
    T.slip_jump += std::abs(d.ds[S[i + 1] - 1]) - std::abs(d.ds[S[i + 1]]);
  }
  T.n = int(S.size() - 1);
  T.max_mean /= T.n; T.min_mean /= T.n; T.period /= T.n; T.slip_jump /= T.n;
  double s = 0;
  for (std::size_t k = S.front(); k < S.back(); ++k) s += d.ft[k];
  T.mean = s / double(S.back() - S.front());
  return T;
}

Metric metric(std::string name, double v, double thesis, std::string unit, std::string note) {
  return Metric{std::move(name), v, thesis, std::move(unit), std::move(note)};
}

// ---------------------------------------------------------------------------------------
Report run_study(const Options& o, Data& data) {
  const Plan plan = plan_for(o.size);
  std::vector<Job> jobs = {{Job::incline}, {Job::driven}};
  for (auto k : plan.tray_laws) jobs.push_back({Job::tray, k});
  if (plan.find_gap) jobs.push_back({Job::vp_gap, TangentialLawKind::visco_plastic});
  // cost: simulated steps (the Coulomb tray runs longest)
  auto cost = [](const Job& j) {
    if (j.kind == Job::driven) return 0.1;
    if (j.kind == Job::vp_gap) return 10.0;
    if (j.kind == Job::incline) return 1.0;
    return j.law == TangentialLawKind::coulomb ? 1.2 : 1.1;
  };
  auto run = [&](const Job& j) {
    JobResult R;
    if (j.kind == Job::driven) {
      R.driven = verify::driven_grain_run(1.0, 20.5, o.patch);
      study::say(o, fmt::format("laws: driven grain, {} steps in {:.2f} s", R.driven.x.size(), R.driven.wall_s));
    } else if (j.kind == Job::vp_gap) {
      find_vp_gap(data.geo, plan.tray_bin, o.patch, R);
      study::say(o, fmt::format("laws: tray gap for the thesis's visco-plastic time, {} runs: e = {:.5f} um, bottom at {:.3f} s",
                                R.gap_runs, R.gap_e * 1e6, R.tray.t_bottom));
    } else if (j.kind == Job::tray) {
      R.tray = verify::tray_run(j.law, 1.0, data.geo, tray_hold(j.law), plan.tray_bin, o.patch);
      study::say(o, fmt::format("laws: tray, {} law, in {:.2f} s", law_title(j.law), R.tray.wall_s));
    } else {
      run_incline(plan.hold_s, o.patch, R);
      study::say(o, fmt::format("laws: tilting plate in {:.2f} s", R.incline_wall_s));
    }
    return R;
  };
  std::vector<JobResult> res = study::run_pool<JobResult>(jobs, o.jobs, cost, run);

  Report r;
  r.grains = 2;
  data.out = o.out;
  data.incline = res[0].incline;
  data.driven = std::move(res[1].driven);
  for (std::size_t k = 0; k < plan.tray_laws.size(); ++k)
    data.tray.push_back({law_name(plan.tray_laws[k]), law_title(plan.tray_laws[k]), std::move(res[2 + k].tray)});
  const JobResult* gap = plan.find_gap ? &res.back() : nullptr;
  if (gap)
    data.tray.push_back({"visco_plastic_critical", fmt::format("visco-plastic, e = {:.4f} um", gap->gap_e * 1e6), gap->tray});
  const JobResult& inc = res[0];
  const auto& d = data.driven;

  // --- Fig. 3.9 ---
  const Teeth T = teeth_of(d);
  const double hi = d.mu_s * d.Fn, lo = (2 * d.mu_k - d.mu_s) * d.Fn;
  const double inc_f = d.ks * d.V * d.dt;  // force added per step while sticking
  r.metrics.push_back(metric("driven_tooth_max", T.max_mean, hi, "N/m",
                             fmt::format("mean stick maximum over {} teeth; thesis mu_s Fn (3.5.1) with Table 3.2, Fn = m g = {:.5g} N/m", T.n, d.Fn)));
  r.metrics.push_back(metric("driven_tooth_min", T.min_mean, lo, "N/m", "mean tooth minimum; thesis (2 mu_k - mu_s) Fn (3.4)"));
  r.metrics.push_back(metric("driven_tooth_mean", T.mean, d.mu_k * d.Fn, "N/m",
                             fmt::format("over whole teeth; thesis mu_k Fn (3.4); the law's dashpot offset adds nu_s V / 2 = {:.2g} N/m", 0.5 * d.nu_s * d.V)));
  r.metrics.push_back(metric("driven_tooth_period", T.period * 1e9, d.period_ref * 1e9, "nm",
                             fmt::format("displacement per tooth; 2 (mu_s - mu_k) Fn / Ks; the law gives {:.5g} nm with the dashpot offset", d.period_law * 1e9)));
  r.metrics.push_back(metric("driven_slip_per_event", T.slip_jump * 1e9, d.period_ref * 1e9, "nm",
                             "slip (displacement minus spring) gained at each slip, the vertical segments of the thesis's slip curve"));
  r.checks.push_back({"sawtooth_top_at_mu_s_Fn", T.n >= 10 && T.max_dev <= 1e-3,
                      fmt::format("{} teeth; max |peak - mu_s Fn| / (mu_s Fn) = {:.2e} <= 1e-3 (one step adds Ks V dt = {:.1e} of it)",
                                  T.n, T.max_dev, inc_f / hi)});
  r.checks.push_back({"sawtooth_bottom_at_2mu_k_minus_mu_s_Fn", T.n >= 10 && T.min_dev <= 1e-9,
                      fmt::format("max |min - (2 mu_k - mu_s) Fn| / ((2 mu_k - mu_s) Fn) = {:.2e} <= 1e-9 (eq. 3.8 sets it exactly)", T.min_dev)});
  r.checks.push_back({"sawtooth_mean_mu_k_Fn", std::abs(rel(T.mean, d.mu_k * d.Fn)) <= 2e-3,
                      fmt::format("tooth mean / (mu_k Fn) - 1 = {:+.2e}, within 2e-3 (the dashpot offset is {:.1e})",
                                  rel(T.mean, d.mu_k * d.Fn), 0.5 * d.nu_s * d.V / (d.mu_k * d.Fn))});

  // --- Figs. 3.11-3.12 ---
  const double r1 = data.geo.r, dy0 = data.geo.dy0();
  const double m = 2600.0 * pi * r1 * r1, W = m * 9.81;
  const TrayLaw* vp = nullptr;
  const TrayLaw* ss = nullptr;
  const TrayLaw* cb = nullptr;
  for (const auto& t : data.tray) {
    if (t.name == "visco_plastic") vp = &t;
    if (t.name == "stick_slip") ss = &t;
    if (t.name == "coulomb") cb = &t;
  }
  auto fall = [&](const verify::TrayRun& t) { return (r1 + dy0 - t.y_end) / dy0; };
  r.metrics.push_back(metric("tray_visco_plastic_t_bottom", vp->run.t_bottom, thesis_vp_bottom, "s",
                             fmt::format("grain 1 reaches the floor; {:+.3f} s ({:+.1f} %) from the thesis, whose L is not given",
                                         vp->run.t_bottom - thesis_vp_bottom, 100 * rel(vp->run.t_bottom, thesis_vp_bottom))));
  if (gap) {
    r.metrics.push_back(metric("tray_visco_plastic_gap_for_thesis_time", gap->gap_e * 1e6, no_value, "um",
                               fmt::format("4 r - L at which the visco-plastic grain 1 reaches the bottom at {:.3f} s ({} runs of a "
                                           "bisection; held from {:.5f} um): the thesis's 2.65 s needs the tray within a few "
                                           "nanometres of the widest that normal forces alone cannot hold",
                                           gap->tray.t_bottom, gap->gap_runs, gap->gap_hi * 1e6)));
    r.checks.push_back({"visco_plastic_thesis_time_at_critical_gap", std::abs(gap->tray.t_bottom - thesis_vp_bottom) <= 0.1,
                        fmt::format("bottom at {:.3f} s with e = {:.5f} um (thesis 2.65 s)", gap->tray.t_bottom, gap->gap_e * 1e6), false});
  }
  r.metrics.push_back(metric("tray_coulomb_t_bottom", cb->run.t_bottom, no_value, "s",
                             "thesis: reaches the bottom (no time given); the creep by sign chatter scales with dt"));
  // Coulomb band: over the wedged part before the bottom, (hi - lo) / 2 of Ft per bin over Fn
  {
    const auto& b = cb->run.ft_gg;
    const auto& f = cb->run.fn_gg;
    double s = 0, n = 0;
    for (std::size_t k = 0; k < b.size(); ++k)
      if (b.t[k] > 0.5 && b.t[k] < cb->run.t_bottom - 0.05 && f.mean[k] > 0) { s += 0.5 * (b.hi[k] - b.lo[k]) / f.mean[k]; n += 1; }
    r.metrics.push_back(metric("tray_coulomb_ft_band_over_fn", n > 0 ? s / n : no_value, 0.45, "-",
                               "half the band Ft fills per 1.3 ms bin, over Fn, from 0.5 s to the bottom; thesis: Ft alternates between +mu Fn and -mu Fn (mu = mu_k)"));
  }
  double vp_initial = 0;
  for (std::size_t k = 0; k < vp->run.ft_gg.size() && vp->run.ft_gg.t[k] < 0.5; ++k)
    vp_initial = std::max(vp_initial, -vp->run.ft_gg.lo[k]);
  r.metrics.push_back(metric("tray_visco_plastic_ft_initial", vp_initial, thesis_ft_hold, "N/m",
                             "largest friction holding grain 1 up in the first 0.5 s; thesis: 'initially close to 0.6 N'"));
  r.metrics.push_back(metric("tray_stick_slip_ft_end", -ss->run.ft_gg_end, thesis_ft_hold, "N/m",
                             fmt::format("grain-grain friction holding grain 1 at the end; grain 1's weight is m g = {:.4g} N/m, carried "
                                         "by the grain-grain normal {:.3g}, grain-grain friction {:.3g} and right wall {:.3g} N/m",
                                         W, ss->run.w_normal_gg, ss->run.w_friction_gg, ss->run.w_walls)));
  r.metrics.push_back(metric("tray_stick_slip_height_end", (ss->run.y_end - r1) * 1e3, no_value, "mm",
                             fmt::format("y1 - r at the end (start {:.4g} mm); thesis: held above the bottom", dy0 * 1e3)));
  r.checks.push_back({"coulomb_reaches_bottom", fall(cb->run) > 0.999,
                      fmt::format("fall fraction {:.5f} (1: on the floor), bottom at {:.3f} s", fall(cb->run), cb->run.t_bottom)});
  r.checks.push_back({"visco_plastic_reaches_bottom_within_3s", vp->run.t_bottom > 0 && vp->run.t_bottom < 3.0,
                      fmt::format("bottom at {:.3f} s (thesis 2.65 s; its Fig. 3.11 spans 3 s)", vp->run.t_bottom)});
  r.checks.push_back({"visco_plastic_bottom_time_within_20pc_of_thesis",
                      std::abs(rel(vp->run.t_bottom, thesis_vp_bottom)) <= 0.2,
                      fmt::format("{:.3f} s against 2.65 s: {:+.1f} %", vp->run.t_bottom, 100 * rel(vp->run.t_bottom, thesis_vp_bottom)),
                      false});
  r.checks.push_back({"stick_slip_holds_grain_1", fall(ss->run) < 0.1 && ss->run.t_bottom < 0,
                      fmt::format("fall fraction {:.4f} < 0.1 at t = 3.2 s", fall(ss->run))});
  r.checks.push_back({"stick_slip_weight_carried", std::abs(rel(ss->run.fy_contacts, W)) < 1e-9,
                      fmt::format("vertical contact force on grain 1 {:.10g} N/m, m g = {:.10g}", ss->run.fy_contacts, W)});
  r.checks.push_back({"stick_slip_friction_constant", ss->run.ft_gg_dev <= 1e-9 * std::abs(ss->run.ft_gg_end),
                      fmt::format("max |Ft - Ft_end| over the last second = {:.2e} N/m", ss->run.ft_gg_dev)});

  // --- Figs. 3.14-3.15 ---
  const InclineFigures& F = data.incline;
  const double a_steady_ref = F.g * (std::sin(F.beta_hold) - (2 * F.mu_k - F.mu_s) * std::cos(F.beta_hold));
  r.metrics.push_back(metric("incline_tan_beta_first_slip", inc.tan_first_slip, F.mu_s, "-", "thesis: sliding starts when tan(beta) = mu_s"));
  r.metrics.push_back(metric("incline_friction_vs_P_sin_beta", inc.pre_onset_dev, 0.0, "-",
                             "max |Fs - P sin beta| / (P sin beta) while the plate turns (t > 0.05 s); the grain's inertia on the turning plate gives 5e-5"));
  r.metrics.push_back(metric("incline_early_stick_slip_friction", inc.early_mean, F.mu_k, "Fs/Fn",
                             fmt::format("mean over the {} teeth after the first; thesis: close to mu_k while the stick is resolved", inc.early_teeth)));
  r.metrics.push_back(metric("incline_stick_slip_phase_friction", inc.stick_slip_mean, no_value, "Fs/Fn",
                             "mean over the whole stick-slip phase, first slip to steady sliding (thesis: decreasing with the velocity)"));
  r.metrics.push_back(metric("incline_steady_friction", inc.steady_friction, 2 * F.mu_k - F.mu_s, "Fs/Fn", "steady sliding; thesis Fs = Fs_min = (2 mu_k - mu_s) Fn"));
  // The thesis gives no number for the acceleration: the analytic value goes in the note.
  r.metrics.push_back(metric("incline_steady_acceleration", inc.steady_accel, no_value, "m/s^2",
                             fmt::format("least squares over the steady sliding; analytic g (sin b - (2 mu_k - mu_s) cos b) "
                                         "= {:.6g} at the held angle",
                                         a_steady_ref)));
  r.metrics.push_back(metric("incline_steady_after", inc.steady_after * 1e3, no_value, "ms",
                             fmt::format("from the stop to the last stick, at a down-slope speed of {:.3g} mm/s", F.v_steady * 1e3)));
  r.checks.push_back({"incline_friction_follows_P_sin_beta", inc.pre_onset_dev <= 2e-4,
                      fmt::format("max rel. deviation {:.2e} <= 2e-4", inc.pre_onset_dev)});
  r.checks.push_back({"incline_onset_at_tan_beta_mu_s", std::abs(inc.tan_first_slip / F.mu_s - 1) <= 2e-4,
                      fmt::format("tan(beta) at the first slip {:.6f}", inc.tan_first_slip)});
  r.checks.push_back({"incline_steady_friction_2mu_k_minus_mu_s", std::abs(inc.steady_friction - (2 * F.mu_k - F.mu_s)) <= 1e-9,
                      fmt::format("Fs/Fn in steady sliding {:.12f}", inc.steady_friction)});
  r.checks.push_back({"incline_steady_acceleration", std::abs(rel(inc.steady_accel, a_steady_ref)) <= 1e-4,
                      fmt::format("{:.6f} m/s^2 against {:.6f}", inc.steady_accel, a_steady_ref)});
  r.checks.push_back({"incline_stick_slip_mean_between_bounds",
                      inc.early_mean > 2 * F.mu_k - F.mu_s && inc.early_mean < F.mu_s && inc.stick_slip_mean <= inc.early_mean,
                      fmt::format("early teeth {:.4f}, whole phase {:.4f}: inside ((2 mu_k - mu_s), mu_s) and not rising", inc.early_mean,
                                  inc.stick_slip_mean)});

  // --- the thesis index ---
  auto passed = [&](std::initializer_list<const char*> names) {
    for (const char* n : names)
      for (const auto& c : r.checks)
        if (c.name == n && c.asserted && !c.pass) return false;
    return true;
  };
  r.items.push_back({"Fig 3.9", "fig_3_09_friction.png", "driven_tooth_max",
                     passed({"sawtooth_top_at_mu_s_Fn", "sawtooth_bottom_at_2mu_k_minus_mu_s_Fn", "sawtooth_mean_mu_k_Fn"}) ? "reproduced" : "differs",
                     "sawtooth between mu_s Fn and (2 mu_k - mu_s) Fn, slip in fig_3_09_slip.png"});
  const bool vp_close = std::abs(rel(vp->run.t_bottom, thesis_vp_bottom)) <= 0.1;
  r.items.push_back({"Fig 3.11", "fig_3_11_height.png", "tray_visco_plastic_t_bottom",
                     vp_close && passed({"coulomb_reaches_bottom", "stick_slip_holds_grain_1"}) ? "reproduced" : "differs",
                     fmt::format("visco-plastic reaches the bottom at {:.3f} s with e = {:.0f} um (thesis 2.65 s){}; Coulomb at {:.2f} s; stick-slip held",
                                 vp->run.t_bottom, data.geo.e * 1e6,
                                 gap ? fmt::format(", at {:.2f} s with e = {:.4f} um", gap->tray.t_bottom, gap->gap_e * 1e6) : std::string(),
                                 cb->run.t_bottom)});
  const double ft_end = -ss->run.ft_gg_end;
  r.items.push_back({"Fig 3.12", "fig_3_12_ft.png", "tray_stick_slip_ft_end",
                     std::abs(rel(ft_end, thesis_ft_hold)) <= 0.1 ? "reproduced" : "differs",
                     fmt::format("stick-slip holds {:.3f} N/m (thesis near 0.6 N, {:+.0f} %); Coulomb alternates +-mu_k Fn", ft_end,
                                 100 * rel(ft_end, thesis_ft_hold))});
  r.items.push_back({"Fig 3.14", "fig_3_14_friction_tanb.png", "incline_tan_beta_first_slip",
                     passed({"incline_friction_follows_P_sin_beta", "incline_onset_at_tan_beta_mu_s", "incline_steady_friction_2mu_k_minus_mu_s"})
                         ? "reproduced" : "differs",
                     "Fs = P sin(beta) to the onset at tan(beta) = mu_s, transition, stick-slip, steady Fs_min; zoom in fig_3_14b_zoom.png"});
  r.items.push_back({"Fig 3.15", "fig_3_15_velocity.png", "incline_steady_acceleration",
                     passed({"incline_steady_acceleration", "incline_stick_slip_mean_between_bounds"}) ? "reproduced" : "differs",
                     fmt::format("stick-slip phase {:.2f} ms (fig_3_15b_velocity_start.png), then constant acceleration {:.4f} m/s^2", inc.steady_after * 1e3, inc.steady_accel)});

  // --- the words ---
  study::Text& x = r.text;
  x.title = "Friction laws: stick-slip, two grains in a tray, tilting plate (thesis 3.4-3.5)";
  x.setup = fmt::format(
      "Three scenes, the same as the verification cases `tangential_stick_slip_driven`, `tangential_laws_tray` and "
      "`tangential_incline_onset` (one function builds and records each, `verification/*.hpp`), with the parameters of "
      "Table 3.2 (kn = 1.2e7, ks = 9.6e6 N/m^2, nu_n = 41.38, nu_s = 33.10 kg/s, mu_s = 0.5, mu_k = 0.45, rho = 2600 kg/m^3, "
      "g = 9.81 m/s^2), per unit thickness (2D masses rho pi r^2), rotations locked (thesis 3.5: pure translation), "
      "dt = 0.02 sqrt(m/kn) (eq. 2.27).\n\n"
      "- **Fig. 3.9**: one grain r = 2 mm at its equilibrium overlap on a horizontal wall, x driven at V = 1e-5 m/s, "
      "stick-slip law (eq. 3.5-3.8), for the first rise and 20 teeth (dt = {:.3g} s). Slip is the displacement minus the "
      "spring Ds (what the contact has slid).\n"
      "- **Figs. 3.11-3.12**: two grains r = 5 mm in a tray of inner width L = 4 r - e. The thesis gives no L, only that "
      "normal forces alone must not hold grain 1; without friction they hold it for e >= 20.3 um with Table 3.2 "
      "(derived in the verification case), so we take e = {:.0f} um (L = {:.2f} mm), half of that. Grain 1 starts "
      "touching grain 2 and the right wall, {:.3f} mm above the bottom position; the height drawn is y1 - r (0: on the "
      "floor). The tangential force is the grain-grain friction on grain 1, positive when it holds grain 1 up. The thesis "
      "draws three laws; {} Coulomb's run has a time budget of 8 s (its creep is a time-step artefact, below).\n"
      "- **Figs. 3.14-3.15**: one grain r = 2 mm on a plate turned at 0.5 rad/s about the point under the grain until "
      "tan(beta) = mu_s = 0.5 (0.93 s), then held for {:.2f} s. The thesis gives neither the angular speed nor the hold; "
      "0.5 rad/s keeps the grain's inertia on the turning plate at 5e-5 of its weight.\n\n"
      "Sizes: the scenes are one or two grains and run in seconds, so both sizes use the same step; `full` adds the "
      "visco-elastic law to the tray, holds the plate 0.1 s instead of 0.06 s, and searches the tray gap e at which the "
      "visco-plastic grain takes the thesis's 2.65 s to reach the bottom.",
      d.dt, data.geo.e * 1e6, data.geo.L() * 1e3, dy0 * 1e3,
      o.size == "full" ? "the full size adds the visco-elastic law of Table 3.1;" : "smoke runs those three;",
      plan.hold_s);
  x.results = fmt::format(
      "- **Fig. 3.9** (`fig_3_09_friction.png`, `fig_3_09_slip.png`): the force rises linearly to mu_s Fn = {:.5f} N/m "
      "and then saws between {:.5f} (mean of the tooth tops) and {:.5f} N/m (bottoms; thesis (2 mu_k - mu_s) Fn = {:.5f}), "
      "mean {:.5f} (mu_k Fn = {:.5f}), {} teeth of {:.4g} nm each (2 (mu_s - mu_k) Fn / Ks = {:.4g} nm). The slip "
      "climbs in vertical steps of {:.4g} nm with flat stick segments, as the thesis describes. The analytic sawtooth is "
      "drawn with the law's dashpot offset (the stick after a slip starts at Fs_min + nu_s V).\n"
      "- **Fig. 3.11** (`fig_3_11_height.png`): the visco-plastic grain reaches the floor at {:.3f} s (thesis 2.65 s); "
      "Coulomb at {:.3f} s; stick-slip holds grain 1 {:.4f} mm above the floor after falling {:.1f} % of the way{}.\n"
      "- **Fig. 3.12** (`fig_3_12_ft.png`, the laws other than Coulomb at their own scale in `fig_3_12b_ft_small.png`): Coulomb's force fills the band +-mu_k Fn (half-band / Fn = {:.3f}); "
      "visco-plastic starts at {:.3f} N/m and decays; stick-slip settles at a constant {:.4f} N/m (thesis: near 0.6 N).\n"
      "- **Fig. 3.14** (`fig_3_14_friction_tanb.png`, zoom `fig_3_14b_zoom.png`): Fs / P follows sin(beta) within "
      "{:.1e} until the first slip at tan(beta) = {:.5f}; then the transition, stick-slip teeth (mean Fs/Fn of the first "
      "teeth {:.4f}, thesis: close to mu_k = 0.45; over the whole phase {:.4f}), and steady sliding from {:.1f} ms after "
      "the stop at Fs/Fn = {:.6f} (thesis 2 mu_k - mu_s = 0.4).\n"
      "- **Fig. 3.15** (`fig_3_15_velocity.png`, its first milliseconds in `fig_3_15b_velocity_start.png`): the down-slope velocity with the two analytic slopes, g (sin b - mu_k cos b) "
      "= {:.4f} m/s^2 (the resolved stick-slip, mean friction mu_k Fn) and g (sin b - (2 mu_k - mu_s) cos b) = {:.4f} m/s^2 "
      "(steady sliding); the steady slope measured is {:.6f} m/s^2.",
      hi, T.max_mean, T.min_mean, lo, T.mean, d.mu_k * d.Fn, T.n, T.period * 1e9, d.period_ref * 1e9, T.slip_jump * 1e9,
      vp->run.t_bottom, cb->run.t_bottom, (ss->run.y_end - r1) * 1e3, 100 * fall(ss->run),
      data.tray.size() > 3 ? "; visco-elastic holds it as well" : "",
      study::metric_value(r.metrics, "tray_coulomb_ft_band_over_fn"), vp_initial, ft_end,
      inc.pre_onset_dev, inc.tan_first_slip, inc.early_mean, inc.stick_slip_mean, inc.steady_after * 1e3, inc.steady_friction,
      F.g * (std::sin(F.beta_hold) - F.mu_k * std::cos(F.beta_hold)), a_steady_ref, inc.steady_accel);
  const std::string gap_words =
      gap ? fmt::format("The full size searches the gap by bisection: the visco-plastic grain reaches the bottom at {:.2f} s with "
                        "e = {:.5f} um, and is held from {:.5f} um on; the thesis's time pins its tray to within a few nanometres "
                        "of that limit (drawn in Figs. 3.11-3.12 as a second visco-plastic curve, which shows the thesis's "
                        "story: a fast start, a slow creep with the friction near zero, then a faster fall).",
                        gap->tray.t_bottom, gap->gap_e * 1e6, gap->gap_hi * 1e6)
          : "The full size searches the gap at which it takes the thesis's 2.65 s (a bisection of 14 runs).";
  x.discussion = fmt::format(
      "The sawtooth, the onset on the plate and the steady sliding are exact consequences of eq. 3.5-3.8 and come out to "
      "round-off or to one step's increment. What differs from the thesis is what depends on choices it does not state:\n\n"
      "- The visco-plastic fall time ({:.3f} s against 2.65 s at e = {:.0f} um; a free fall over the same height takes "
      "{:.1f} ms). The visco-plastic friction min(nu_s |Vs|, mu Fn) is zero at rest, so it only slows the fall; how much "
      "depends on the part of the weight the wedge's normal forces leave to it, which vanishes as the gap e = 4 r - L closes "
      "on the least gap that holds grain 1 without friction (about 20.37 um here). The thesis gives no L. {}\n"
      "- The stick-slip holding force ({:.3f} N/m against about 0.6 N) is set by statics: with the wedge nearly flat "
      "(branch angle about 2.6 deg) friction at the grain-grain and wall contacts carries nearly all of the weight "
      "m g = {:.3f} N/m, about half each. 0.6 N would need a steeper wedge (a narrower tray, in which normal forces "
      "alone would hold the grain, against the thesis's set-up) or another mass per unit thickness.\n"
      "- Coulomb's law (Fs = -mu_k Fn sign(Vs), sign(0) = 0) has no friction at rest: wedged, Vs changes sign nearly every "
      "step and the force fills the band +-mu_k Fn (thesis Fig. 3.12a), and grain 1 creeps down at a speed proportional "
      "to dt (the verification case measures 0.73, 2.9 and 11.6 s to the bottom at dt x4, x1, x0.25). So the thesis's "
      "Coulomb result holds at any finite step but is a property of the time discretisation.\n"
      "- The stick-slip phase on the plate: its first teeth average {:.4f} Fn (thesis: close to mu_k = 0.45), and the mean "
      "falls as the grain speeds up and fewer steps stick ({:.4f} over the whole phase), as the thesis says, until every "
      "step slips and Fs = (2 mu_k - mu_s) Fn.",
      vp->run.t_bottom, data.geo.e * 1e6, 1e3 * std::sqrt(2 * dy0 / 9.81), gap_words, ft_end, W, inc.early_mean,
      inc.stick_slip_mean);
  x.regenerate = "`dem2d reproduce laws --size full` (a few seconds); every figure's data and gnuplot script are beside it.";
  return r;
}

}  // namespace

study::Study study() {
  study::Study s = study::study_with_series<Data>(
      "laws", "friction laws: driven stick-slip grain, two grains in a tray, tilting plate",
      "3.4-3.5, Figs 3.9, 3.11-3.12, 3.14-3.15", run_study, draw_figures);
  // the tray's grain height per law, the tilting plate's velocity
  s.overlay = {{"fig_3_11_height", {"Coulomb", "visco-plastic", "stick-slip"}},
               {"fig_3_15_velocity", {"simulation"}}};
  return s;
}

}  // namespace dem2d::laws
