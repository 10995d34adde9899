#include "validation/three_grains/three_grains_study.hpp"

#include "core/types.hpp"
#include "validation/study/job_pool.hpp"
#include "validation/study/progress.hpp"
#include "validation/three_grains/three_grains_data.hpp"
#include "verification/case_support.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace dem2d::three_grains {

namespace tg = verify::three_grain;

const char* branch_title(Branch b) {
  switch (b) {
    case Branch::confinement: return "confinement (mu = 0)";
    case Branch::locked_loading: return "(1) locked loading";
    case Branch::sliding_loading: return "(2) sliding loading";
    case Branch::locked_unloading: return "(3) locked unloading";
    case Branch::sliding_unloading: return "(4) sliding unloading";
  }
  return "";
}

namespace {

using study::Check;
using study::Metric;
using study::no_value;
using study::Options;
using study::Report;

// The plan: smoke runs the verification case's three coefficients, full adds three between
// them for Fig. 4.13b. Both use the case's load path (10 kPa steps of 25 ms, plate speed
// capped at 0.5 mm/s) and its default step.
std::vector<double> mus_for(const std::string& size) {
  if (size == "full") return {0.0, 0.02, 0.05, 0.1, 0.2, 0.4};
  return {0.0, 0.02, 0.4};
}

// A contact slides when its force is on the cone: |Ft|/Fn = mu to the reference's round-off.
Branch classify(const tg::RefPoint& p, double mu) {
  if (p.stage == 0) return Branch::confinement;
  const bool sliding = mu > 0 && p.p.mobilised >= mu * (1 - 1e-9);
  if (p.loading) return sliding ? Branch::sliding_loading : Branch::locked_loading;
  return sliding ? Branch::sliding_unloading : Branch::locked_unloading;
}

// Loop area: integral over sigma_v of (K0_unload - K0_load), from the stage ends (10 kPa
// steps), in kPa; > 0 when unloading K0 lies above loading K0 (thesis 4.5.4b).
double loop_area(const std::vector<tg::Point>& pts, const std::vector<double>& path, double (*get)(const tg::Point&)) {
  const std::size_t n = tg::n_load;  // path[0..n-1] loading; unloading mirrors it
  double a = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t u0 = path.size() - 1 - k, u1 = u0 - 1;
    const double g0 = get(pts[u0]) - get(pts[k]), g1 = get(pts[u1]) - get(pts[k + 1]);
    a += 0.5 * (g0 + g1) * (path[k + 1] - path[k]) / 1e3;
  }
  return a;
}
double k0_of(const tg::Point& p) { return p.k0; }
double f_of(const tg::Point& p) { return p.f; }

Metric metric(std::string name, double v, double thesis, std::string unit, std::string note) {
  return Metric{std::move(name), v, thesis, std::move(unit), std::move(note)};
}

Report run_study(const Options& o, Data& data) {
  const std::vector<double> mus = mus_for(o.size);
  const std::vector<double> path = tg::load_path();
  auto cost = [](double) { return 1.0; };
  auto run = [&](double mu) {
    MuRun m;
    m.mu = mu;
    tg::CycleOptions co;
    co.mu = mu;
    co.keep_states = (mu == 0.0 || mu == data.mu_high);
    co.patch = o.patch;
    m.run = tg::simulate(co);
    m.ref = tg::reference_path(verify::table_3_3(), mu, &m.dense);
    for (const auto& p : m.dense) m.branch.push_back(classify(p, mu));
    study::say(o, fmt::format("three_grains: mu = {} in {:.2f} s", mu, m.run.wall_s));
    return m;
  };
  data.runs = study::run_pool<MuRun>(mus, o.jobs, cost, run);
  data.out = o.out;

  Report r;
  r.grains = 3;
  const MuRun& m0 = data.runs[0];
  auto find = [&](double mu) -> const MuRun* {
    for (const auto& m : data.runs) if (m.mu == mu) return &m;
    return nullptr;
  };
  const MuRun* ml = find(data.mu_low);
  const MuRun* mh = find(data.mu_high);
  if (m0.run.points.size() != path.size() || !ml || !mh)
    throw InputError("reproduce three_grains: a run stopped before the end of its load path");

  // --- frictionless: K0 = F = cot^2 alpha on one path (eq. 4.10-4.11) ---
  double dk = 0, df = 0, same = 0;
  for (const auto& p : m0.run.points) {
    dk = std::max(dk, std::abs(p.k0 - p.cot2) / p.cot2);
    df = std::max(df, std::abs(p.f - p.cot2) / p.cot2);
  }
  for (std::size_t k = 0; k + 1 < tg::n_load; ++k) same = std::max(same, std::abs(m0.run.points[path.size() - 1 - k].k0 - m0.run.points[k].k0));
  const double area0 = loop_area(m0.run.points, path, k0_of);
  r.metrics.push_back(metric("mu0_k0_vs_cot2alpha_max_dev", dk, 0.0, "-", "max |K0 - cot^2 alpha| / cot^2 alpha over the cycle; thesis eq. 4.10: equal"));
  r.metrics.push_back(metric("mu0_f_vs_cot2alpha_max_dev", df, 0.0, "-", "max |F - cot^2 alpha| / cot^2 alpha; thesis eq. 4.11: equal"));
  r.metrics.push_back(metric("mu0_k0_10kPa", m0.run.points.front().k0, no_value, "-",
                             fmt::format("K0 = cot^2 alpha after the 10 kPa confinement, alpha = {:.3f} deg (side walls 2.15 r from the axis)",
                                         m0.run.points.front().alpha * 180 / pi)));
  r.metrics.push_back(metric("mu0_k0_100kPa", m0.run.points[tg::n_load - 1].k0, no_value, "-",
                             "K0 = cot^2 alpha at 100 kPa: the wall springs give way, the bottom grains part and alpha falls"));
  r.metrics.push_back(metric("mu0_loop_area", area0, 0.0, "kPa", "integral of K0_unload - K0_load over sigma_v; thesis: the same path both ways"));
  r.checks.push_back({"frictionless_k0_equals_cot2alpha", dk <= 1e-12 && df <= 1e-12,
                      fmt::format("max rel. deviation K0 {:.1e}, F {:.1e} (<= 1e-12)", dk, df)});
  r.checks.push_back({"frictionless_same_path", same <= 1e-10 && std::abs(area0) <= 1e-8,
                      fmt::format("max |K0_unload - K0_load| = {:.1e} (<= 1e-10), loop area {:.1e} kPa", same, area0)});

  // --- with friction: the loop, against the quasi-static reference ---
  double min_area = 1e300;
  for (const auto& m : data.runs) {
    if (m.mu == 0) continue;
    const double ak = loop_area(m.run.points, path, k0_of), af = loop_area(m.run.points, path, f_of);
    const double ak_ref = loop_area(m.ref, path, k0_of);
    min_area = std::min(min_area, ak);
    double dev = 0;
    for (std::size_t k = 0; k < path.size(); ++k) dev = std::max(dev, std::abs(m.run.points[k].k0 - m.ref[k].k0));
    r.metrics.push_back(metric(fmt::format("mu{}_loop_area", m.mu), ak, no_value, "kPa",
                               fmt::format("K0 loop (unload above load > 0; the thesis gives no number); quasi-static reference "
                                           "{:.4g} kPa; F loop {:.4g} kPa", ak_ref, af)));
    r.metrics.push_back(metric(fmt::format("mu{}_k0_end", m.mu), m.run.points.back().k0, no_value, "-",
                               fmt::format("K0 back at 10 kPa (started at {:.4f}); quasi-static reference {:.4f}",
                                           m.run.points.front().k0, m.ref.back().k0)));
    r.checks.push_back({fmt::format("mu{}_matches_quasi_static", m.mu), dev <= 1.5e-3,
                        fmt::format("max |K0 - K0_ref| at the stage ends {:.1e} <= 1.5e-3 (the rate effect of the 0.5 mm/s plate)", dev)});
    r.checks.push_back({fmt::format("mu{}_loop_open", m.mu), ak > 100 * std::abs(area0) && ak > 0,
                        fmt::format("K0 loop area {:.4g} kPa > 0 and > 100 x the frictionless {:.1e}", ak, area0)});
  }
  // the four branches of the low-friction loop, and what the thesis says of each
  {
    const MuRun& m = *ml;
    struct Span { double s0 = 1e300, s1 = -1e300, k0a = 0, k0b = 0, fa = 0, fb = 0; int n = 0; };
    Span sp[5];
    for (std::size_t k = 0; k < m.dense.size(); ++k) {
      Span& s = sp[int(m.branch[k])];
      const auto& p = m.dense[k];
      if (s.n == 0) { s.k0a = p.p.k0; s.fa = p.p.f; }
      s.k0b = p.p.k0; s.fb = p.p.f;
      s.s0 = std::min(s.s0, p.sigma_v); s.s1 = std::max(s.s1, p.sigma_v);
      ++s.n;
    }
    bool all = true;
    std::string words;
    for (int b = 1; b <= 4; ++b) {
      const Span& s = sp[b];
      all = all && s.n > 0;
      if (s.n == 0) continue;
      const double dk0 = (s.k0b - s.k0a) / s.k0a, dfr = (s.fb - s.fa) / s.fa;
      words += fmt::format("{}: {:.1f}-{:.1f} kPa, K0 {:.4f} -> {:.4f} ({:+.2f} %), F {:.4f} -> {:.4f} ({:+.2f} %); ",
                           branch_title(Branch(b)), s.s0 / 1e3, s.s1 / 1e3, s.k0a, s.k0b, 100 * dk0, s.fa, s.fb, 100 * dfr);
      r.metrics.push_back(metric(fmt::format("mu{}_branch{}_dK0", m.mu, b), 100 * dk0, no_value, "%",
                                 fmt::format("{} over {:.1f}-{:.1f} kPa; F changes by {:+.3f} %", branch_title(Branch(b)), s.s0 / 1e3,
                                             s.s1 / 1e3, 100 * dfr)));
    }
    r.checks.push_back({fmt::format("mu{}_four_branches", m.mu), all, words});
    // thesis 4.5.5: on the locked branches F stays almost constant while K0 moves (down on
    // loading, up on unloading)
    const Span &l1 = sp[1], &l3 = sp[3];
    const bool locked_ok = l1.n > 0 && l3.n > 0 && l1.k0b < l1.k0a && l3.k0b > l3.k0a &&
                           std::abs(l1.fb / l1.fa - 1) < 0.1 * std::abs(l1.k0b / l1.k0a - 1) &&
                           std::abs(l3.fb / l3.fa - 1) < 0.1 * std::abs(l3.k0b / l3.k0a - 1);
    r.checks.push_back({"locked_branches_F_constant_K0_moves", locked_ok,
                        "on (1) K0 falls and on (3) K0 rises, each with F changing by less than a tenth as much (thesis 4.5.5)"});
  }

  // --- the thesis index ---
  auto passed = [&](const std::string& prefix) {
    for (const auto& c : r.checks)
      if (c.asserted && !c.pass && c.name.rfind(prefix, 0) == 0) return false;
    return true;
  };
  const bool all_pass = passed("");
  r.items.push_back({"Fig 4.10", "fig_4_10_forces.png", "",
                     all_pass ? "reproduced" : "differs",
                     fmt::format("the friction force on the contacts turns from helping the vertical component (loading) to the "
                                 "other side (unloading), drawn as Ft/Fn against sigma_v for mu = {}", data.mu_high)});
  r.items.push_back({"Fig 4.11", "fig_4_11_assembly.png", "mu0_k0_10kPa", "reproduced",
                     "the assembly at the end of the confinement and at 100 kPa (mu = 0.4)"});
  r.items.push_back({"Fig 4.12", "fig_4_12_anisotropy.png", "mu0_f_vs_cot2alpha_max_dev",
                     passed("frictionless") && passed(fmt::format("mu{}", data.mu_low)) ? "reproduced" : "differs",
                     "F = cot^2 alpha on one path without friction, a loop with friction; here F rises with sigma_v as the "
                     "walls give way (see the report)"});
  r.items.push_back({"Fig 4.13", "fig_4_13_k0.png", fmt::format("mu{}_loop_area", data.mu_low),
                     all_pass ? "reproduced" : "differs",
                     "K0 loop with the four branches for mu = 0.02 (a); several mu in fig_4_13b_k0_mu.png"});

  // --- the words ---
  study::Text& x = r.text;
  x.title = "Three grains: K0 and the structural anisotropy F through an oedometric cycle (thesis 4.5.3-4.5.5)";
  std::string mus_list;
  for (double mu : mus) mus_list += fmt::format("{}{}", mus_list.empty() ? "" : ", ", mu);
  x.setup = fmt::format(
      "The scene of the verification case `three_grain_k0` (one function builds and runs it, `verification/three_grain_k0.hpp`): "
      "two bottom grains on a smooth floor between two fixed smooth side walls 2.15 r from the axis, a top grain under a "
      "servo-controlled plate; r = 1 mm, Table 3.3 (kn = 1.2e7, ks = 9.6e6, nu_n = 41.38, nu_s = 33.10), gravity off, "
      "rotations locked, the one-mu visco-elastic law of chapter 4 between the grains. Load path: 10 kPa with mu = 0 "
      "(the thesis's frictionless isotropic confinement), then friction mu on and sigma_v = 20 ... 100 ... 10 kPa in 10 kPa "
      "steps of 25 ms, the plate speed capped at 0.5 mm/s. K0 = sigma_xx / sigma_yy of the two grain-grain contacts "
      "(Love-Weber, eq. 4.7, 4.9), F = Phi_xx / Phi_yy (eq. 4.8), measured at the end of every step.\n\n"
      "Choices where the thesis is silent or ambiguous:\n"
      "- the side walls are fixed, not servo-controlled: an isotropic servo on them cannot hold the bottom grains apart "
      "(argued in the verification case), so 'isotropic 10 kPa' is read as the plate at 10 kPa;\n"
      "- rotations are locked: with smooth walls a free bottom grain would roll until its friction vanished, and the "
      "thesis's force diagrams keep the friction force;\n"
      "- friction coefficients {} ('a larger mu' of Fig. 4.13b: 0.4, the thesis's natural soils; the full size adds "
      "values between);\n"
      "- the reference curve is the static equilibrium of the same springs solved along the load path in small "
      "increments (the analytic cot^2 alpha without friction; with friction the tangential spring capped at mu Fn); "
      "its points are classified into the thesis's four branches by whether |Ft| = mu Fn;\n"
      "- Fig. 4.10 is a drawing of forces in the thesis; we draw what it shows, the direction of the friction force "
      "against the normal force, |Ft| / (mu Fn), on loading and on unloading.",
      mus_list);
  const auto& p0 = m0.run.points;
  std::string loops;
  for (const auto& m : data.runs)
    if (m.mu > 0)
      loops += fmt::format("mu = {}: loop {:.3f} kPa, K0 from {:.4f} to {:.4f} at 100 kPa and {:.4f} back at 10 kPa; ", m.mu,
                           loop_area(m.run.points, path, k0_of), m.run.points.front().k0, m.run.points[tg::n_load - 1].k0,
                           m.run.points.back().k0);
  x.results = fmt::format(
      "- **Fig. 4.13a** (`fig_4_13_k0.png`): without friction K0 = cot^2 alpha to {:.0e} at every step, {:.4f} at 10 kPa "
      "and {:.4f} at 100 kPa, on one path (largest loading-unloading gap {:.0e}). With mu = {} K0 follows a loop "
      "with the four branches of thesis 4.5.5 (the reference curve is coloured by branch).\n"
      "- **Fig. 4.13b** (`fig_4_13b_k0_mu.png`): {}\n"
      "- **Fig. 4.12** (`fig_4_12_anisotropy.png`): F = cot^2 alpha without friction; with friction F moves only on the "
      "sliding branches and stays nearly constant on the locked ones, a loop again.\n"
      "- **Fig. 4.10** (`fig_4_10_forces.png`): |Ft| / (mu Fn) of the grain-grain contacts: it climbs to 1 on loading "
      "(sliding), falls through zero when unloading starts (the friction force turns, thesis Fig. 4.10b-c) and, for the "
      "low friction, reaches 1 again on the other side (sliding unloading).\n"
      "- **Fig. 4.11** (`fig_4_11_assembly.png`): the assembly.",
      dk, p0.front().k0, p0[tg::n_load - 1].k0, same, data.mu_low, loops);
  x.discussion =
      "The thesis's analytic statements hold exactly: K0 = F = cot^2 alpha without friction (the two contacts mirror each "
      "other, eq. 4.10-4.11), the same path on loading and unloading, and a loop with friction whose unloading K0 lies "
      "above its loading K0. The dynamic run follows the quasi-static equilibrium of the same springs to about 1e-3 in K0 "
      "(the remaining difference is first order in the plate speed, measured in the verification case).\n\n"
      "One statement reads differently here. The thesis writes that the contacts 'tend to become vertical' under load and "
      "F grows; in this assembly the top grain pushes the bottom grains apart against the side-wall springs, so alpha "
      "falls (the contacts turn towards the horizontal) and F = cot^2 alpha rises. With fixed rigid side walls and "
      "deformable contacts the other way would need the bottom grains to close, which the walls prevent. The thesis "
      "gives no numbers for Figs. 4.12-4.13, so the comparison is of shape: the four branches, their order and the "
      "direction of K0 and F on each.";
  x.regenerate = "`dem2d reproduce three_grains --size full` (a few seconds per friction coefficient).";
  return r;
}

}  // namespace

study::Study study() {
  study::Study s = study::study_with_series<Data>(
      "three_grains", "three-grain assembly: K0 and F through an oedometric cycle, mu = 0, 0.02, 0.4 (full: more)",
      "4.5.3-4.5.5, Figs 4.10-4.13", run_study, draw_figures);
  s.overlay = {{"fig_4_13_k0", {"simulation, mu = 0", "simulation, mu = 0.02"}}};  // K0 against sigma_v
  return s;
}

}  // namespace dem2d::three_grains
