#include "validation/conclusions/thesis_conclusions.hpp"

#include "core/types.hpp"
#include "validation/study/json_file.hpp"
#include "validation/wall/rankine.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

namespace dem2d::conclusions {

namespace fs = std::filesystem;

namespace {

// A metric as a summary gives it: one run's value, or an ensemble's mean with its sd and 95 %
// interval of the mean.
struct Num {
  double v = NAN, sd = NAN, lo = NAN, hi = NAN;
  int n = 1;
  bool ok() const { return std::isfinite(v); }
  std::string str(int digits = 3) const {
    if (!ok()) return "-";
    if (n > 1 && std::isfinite(sd))
      return fmt::format("{:.{}f} +- {:.{}f} [{:.{}f}, {:.{}f}]", v, digits, sd, digits, lo, digits, hi, digits);
    return fmt::format("{:.{}f}", v, digits);
  }
};

struct Summary {
  bool present = false;
  int samples = 1;
  std::map<std::string, Num> m;
  std::map<std::string, bool> checks;  // name -> pass
  Num get(const std::string& k) const {
    auto it = m.find(k);
    return it == m.end() ? Num{} : it->second;
  }
  // every check whose name starts with prefix passes (nullopt: none of that name)
  std::optional<bool> checks_pass(const std::string& prefix) const {
    std::optional<bool> r;
    for (const auto& [n, p] : checks)
      if (n.rfind(prefix, 0) == 0) r = r.value_or(true) && p;
    return r;
  }
};

Summary read(const std::string& path) {
  Summary s;
  if (!fs::exists(path)) return s;
  const study::Json d = study::read_json_file(path);
  s.present = true;
  s.samples = int(study::number_or(d, "samples", 1));
  for (const study::Json& x : study::array_of(d, "metrics", path)) {
    Num n;
    const study::Json* v = study::member(x, "value");
    n.v = v ? study::as_number(*v) : NAN;
    n.sd = study::number_or(x, "sd", NAN);
    n.n = int(study::number_or(x, "n", 1));
    if (const study::Json* c = study::member(x, "ci95"); c && c->is_array() && c->size() == 2) {
      n.lo = study::as_number((*c)[0]);
      n.hi = study::as_number((*c)[1]);
    }
    s.m[study::string_or(x, "name", "")] = n;
  }
  for (const study::Json& c : study::array_of(d, "checks", path)) {
    const study::Json* p = study::member(c, "pass");
    s.checks[study::string_or(c, "name", "")] = p && p->is_boolean() && p->get<bool>();
  }
  return s;
}

// Relative difference |a - b| / b.
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// "Matches" a formula: within this relative difference (the thesis calls 3.0 against 3.0 a match
// and 0.40 against 0.33 or 0.49, 18-21 % off, not one).
constexpr double match_rel = 0.15;

std::string yes(bool b) { return b ? "holds" : "does not hold"; }

struct Reading {
  std::string name, folder;
  Summary biaxial, oedometer, wall, stress_path;
};

Verdict missing(const Reading& r, const std::string& what) {
  return {r.name, "not run", "-", what + " not in " + r.folder};
}

Verdict c1(const Reading& r) {
  const Summary &o = r.oedometer, &b = r.biaxial;
  if (!o.present || !b.present) return missing(r, "oedometer or biaxial summary");
  const Num phi = b.get("phi_peak"), k0 = o.get("k0_plateau"), spread = o.get("cycles_k0_nc_spread");
  const double jaky = 1 - std::sin(phi.v * M_PI / 180);
  const Num u1 = o.get("cycle1_k0_unload_50kPa"), u3 = o.get("cycle3_k0_unload_50kPa");
  const Num za = o.get("zeng_ni_a"), zb = o.get("zeng_ni_b"), rms = o.get("zeng_ni_rms");
  const bool below = k0.v < jaky && k0.v > jaky - 0.1;
  const bool same = spread.v <= 0.03;
  const bool grows = u3.v > u1.v;
  const bool fits = rms.v <= 0.05;
  Verdict v{r.name, yes(below && same && grows && fits),
            fmt::format("NC K0 {} against Jaky {:.3f} (phi_peak {:.2f}); NC spread over 3 cycles {}; unloading K0 at "
                        "50 kPa {} (cycle 1) -> {} (cycle 3); Zeng-Ni fit a = {}, b = {}, rms {}",
                        k0.str(), jaky, phi.v, spread.str(), u1.str(), u3.str(), za.str(2), zb.str(2), rms.str()),
            ""};
  if (!below) v.why = fmt::format("the NC K0 is {:.3f} below Jaky, more than 'slightly' (0.1).", jaky - k0.v);
  else if (!same) v.why = "the NC K0 differs between cycles by more than 0.03.";
  else if (!grows) v.why = "the unloading K0 does not grow from cycle to cycle.";
  else if (!fits) v.why = "the Zeng-Ni form does not fit the loop (rms above 0.05).";
  return v;
}

Verdict c2(const Reading& r) {
  const Summary& o = r.oedometer;
  if (!o.present) return missing(r, "oedometer summary");
  const Num nh = o.get("n_0_10_100kPa"), nv = o.get("n_80_90_100kPa"), nh_end = o.get("n_0_10_end"),
            nv_end = o.get("n_80_90_end"), k0 = o.get("k0_plateau"), k0_end = o.get("k0_end_unloading");
  // "horizontal" contacts in the thesis's wording: contact planes horizontal, normals within
  // 10 deg of the vertical (80-90 deg), the family the vertical load compresses
  const bool nc = nv.v > nh.v;
  const bool oc = (nh_end.v - nh.v) > (nv_end.v - nv.v) && k0_end.v > k0.v;
  Verdict v{r.name, yes(nc && oc),
            fmt::format("at 100 kPa (NC) {} contacts with normals 80-90 deg, {} at 0-10 deg; after unloading (OC) "
                        "{} and {}; K0 {} (NC) -> {} (OC)",
                        nv.str(0), nh.str(0), nv_end.str(0), nh_end.str(0), k0.str(), k0_end.str()),
            ""};
  if (!nc) v.why = "in the NC state the contacts with near-vertical normals do not outnumber the others.";
  else if (!oc) v.why = "on unloading the other family does not gain on the first, or K0 does not rise.";
  return v;
}

Verdict c3(const Reading& r) {
  const Summary& w = r.wall;
  if (!w.present) return missing(r, "wall summary");
  const Num k = w.get("k_ramp_15_30kPa");
  // arching: the five layer pressures at rest against their least-squares line in depth
  std::vector<double> p;
  for (int j = 1; j <= 5; ++j) p.push_back(w.get(fmt::format("layer_{}_rest", j)).v);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int j = 0; j < 5; ++j) { sx += j; sy += p[j]; sxx += j * j; sxy += j * p[j]; }
  const double slope = (5 * sxy - sx * sy) / (5 * sxx - sx * sx), icpt = (sy - slope * sx) / 5;
  double dev = 0;
  for (int j = 0; j < 5; ++j) dev = std::max(dev, std::abs(p[j] - (icpt + slope * j)));
  const double nonlin = dev / (sy / 5);
  const bool near = std::abs(k.v - 0.5) <= 0.05;
  const bool arching = nonlin > 0.10;
  Verdict v{r.name, yes(near && arching),
            fmt::format("K over q_u = 15-30 kPa {}; at rest the layer pressures (bottom to top) {:.1f}, {:.1f}, {:.1f}, "
                        "{:.1f}, {:.1f} kPa, largest departure from a straight line {:.0f} % of their mean",
                        k.str(), p[0], p[1], p[2], p[3], p[4], 100 * nonlin),
            ""};
  if (!near) v.why = fmt::format("K from 15 kPa on is {:.3f}, more than 0.05 from 0.5.", k.v);
  else if (!arching) v.why = "the pressure is within 10 % of linear in depth.";
  return v;
}

Verdict c4(const Reading& r) {
  if (!r.wall.present || !r.biaxial.present) return missing(r, "wall or biaxial summary");
  const Num kp = r.wall.get("kp_peak"), phi = r.biaxial.get("phi_peak"), s = r.wall.get("passive_peak_s_over_h");
  const double kr = wall::rankine_kp(phi.v);
  const bool ok = rel(kp.v, kr) <= match_rel;
  Verdict v{r.name, yes(ok),
            fmt::format("K_p peak {} at S/H = {}; Rankine K_p({:.2f} deg) = {:.2f}: {:+.0f} %", kp.str(2), s.str(3),
                        phi.v, kr, 100 * (kp.v / kr - 1)),
            ""};
  if (!ok)
    v.why = fmt::format("our K_p differs from Rankine's with the CBCT phi_peak by {:.0f} %, more than {:.0f} %.",
                        100 * rel(kp.v, kr), 100 * match_rel);
  return v;
}

Verdict c5(const Reading& r) {
  if (!r.wall.present || !r.biaxial.present) return missing(r, "wall or biaxial summary");
  const Num ka = r.wall.get("ka"), pp = r.biaxial.get("phi_peak"), pc = r.biaxial.get("phi_c");
  const double ap = wall::rankine_ka(pp.v), ac = wall::rankine_ka(pc.v);
  const bool neither = rel(ka.v, ap) > match_rel && rel(ka.v, ac) > match_rel;
  Verdict v{r.name, yes(neither),
            fmt::format("K_a {}; Rankine K_a({:.2f} deg, phi_peak) = {:.3f} ({:+.0f} %), K_a({:.2f} deg, phi_c) = {:.3f} "
                        "({:+.0f} %)",
                        ka.str(3), pp.v, ap, 100 * (ka.v / ap - 1), pc.v, ac, 100 * (ka.v / ac - 1)),
            ""};
  if (!neither)
    v.why = fmt::format("our K_a is within {:.0f} % of Rankine's with {}.", 100 * match_rel,
                        rel(ka.v, ap) <= match_rel ? "phi_peak" : "phi_c");
  return v;
}

Verdict c6(const Reading& r) {
  const Summary& s = r.stress_path;
  if (!s.present) return missing(r, "stress-path summary");
  const Num pb = s.get("phi_buct"), pp = s.get("phi_cbct_peak"), pc = s.get("phi_cbct_c"), ka = r.wall.get("ka");
  const bool between = pc.v < pb.v && pb.v < pp.v;
  const auto nopeak = s.checks_pass("buct_no_distinct_peak_"), dil = s.checks_pass("buct_dilates_throughout_");
  const bool shape = nopeak.value_or(false) && dil.value_or(false);
  // the Rankine part needs the wall's K_a; the BUCT's own parts decide alone when one fails
  const bool wall = r.wall.present;
  const double kab = wall::rankine_ka(pb.v);
  const bool matches = wall && rel(ka.v, kab) <= match_rel;
  const std::string rankine =
      wall ? fmt::format("Rankine K_a(phi_BUCT) = {:.3f} against the wall's K_a {} ({:+.0f} %)", kab, ka.str(3),
                         100 * (ka.v / kab - 1))
           : std::string("the wall's K_a: not run");
  Verdict v{r.name, !wall && between && shape ? "not run" : yes(between && matches && shape),
            fmt::format("phi_BUCT {} between phi_c {} and phi_peak {} (the stress path's CBCT); {}; no distinct peak: "
                        "{}; dilates throughout: {}",
                        pb.str(2), pc.str(2), pp.str(2), rankine, nopeak ? (*nopeak ? "yes" : "no") : "-",
                        dil ? (*dil ? "yes" : "no") : "-"),
            ""};
  const std::string no_wall = wall ? "" : " (the wall's K_a part not run)";
  if (!between) v.why = "phi_BUCT is not between the CBCT's phi_c and phi_peak" + no_wall + ".";
  else if (wall && !matches)
    v.why = fmt::format("Rankine with phi_BUCT misses the wall's K_a by {:.0f} %.", 100 * rel(ka.v, kab));
  else if (!shape)
    v.why = "the BUCT softens after its maximum (q falls below 95 % of q_max) or contracts somewhere" + no_wall + ".";
  else if (!wall) v.why = "the wall summary is not in " + r.folder + " (the Rankine part needs its K_a).";
  return v;
}

}  // namespace

std::vector<Conclusion> evaluate(const std::string& reports) {
  std::vector<Reading> rs;
  for (const auto& [name, folder] : std::vector<std::pair<std::string, std::string>>{
           {"thesis", reports}, {"calibrated", reports + "/calibrated"}}) {
    Reading r{name, fs::relative(folder, reports).string() == "." ? "reports/" : "reports/calibrated/", {}, {}, {}, {}};
    r.biaxial = read(folder + "/biaxial/summary.json");
    r.oedometer = read(folder + "/oedometer/summary.json");
    r.wall = read(folder + "/wall/summary.json");
    r.stress_path = read(folder + "/stress_path/summary.json");
    rs.push_back(r);
  }
  std::vector<Conclusion> cs = {
      {1, "Oedometer: K0 on loading (NC) sits slightly below Jaky's 1 - sin(phi) with the CBCT phi; on unloading it "
          "rises with OCR as Mayne-Kulhawy / Zeng-Ni say; the NC value is the same in each of three cycles and the "
          "unloading K0 grows slightly from cycle to cycle (4.6).",
       "NC plateau below Jaky at the biaxial phi_peak by less than 0.1; NC spread over three cycles <= 0.03; unloading "
       "K0 at 50 kPa larger in cycle 3 than in cycle 1; the Zeng-Ni form fits the loop with rms <= 0.05.",
       {}},
      {2, "Micromechanics: in the NC state the \"horizontal\" contacts dominate; after unloading (OC) the other "
          "family grows and K0 rises (4.6).",
       "\"horizontal\" read as horizontal contact planes (normals 80-90 deg): they outnumber the 0-10 deg normals at "
       "100 kPa; on unloading the 0-10 deg count gains on the 80-90 deg count, and K0 at the end exceeds the NC plateau. "
       "(The friction the families carry is not measured by the oedometer study.)",
       {}},
      {3, "At rest behind the wall: K about 0.5 from sigma_v = 15 kPa; the pressure on the wall is not linear in depth "
          "(arching) (5.9).",
       "K over q_u = 15-30 kPa within 0.05 of 0.5; the five layer pressures depart from their least-squares line in "
       "depth by more than 10 % of their mean.",
       {}},
      {4, "Passive: K_p at its peak matches Rankine with the CBCT phi_peak (K_p = 3 at 30 deg) (5.9).",
       "|K_p peak / Rankine K_p(phi_peak) - 1| <= 15 %.", {}},
      {5, "Active: K_a (0.4) matches Rankine neither with the CBCT phi_peak (0.33) nor with phi_c (0.49) (5.9).",
       "K_a more than 15 % from both Rankine values.", {}},
      {6, "Stress path: the BUCT gives a friction angle between the CBCT's phi_c and phi_peak (25 deg), Rankine with it "
          "matches the wall's K_a; the BUCT shows no peak and dilates throughout (5.10).",
       "phi_c < phi_BUCT < phi_peak (the stress path's own CBCT); |K_a / Rankine K_a(phi_BUCT) - 1| <= 15 %; the study's "
       "checks buct_no_distinct_peak_* and buct_dilates_throughout_* pass.",
       {}}};
  for (const auto& r : rs) {
    cs[0].verdicts.push_back(c1(r));
    cs[1].verdicts.push_back(c2(r));
    cs[2].verdicts.push_back(c3(r));
    cs[3].verdicts.push_back(c4(r));
    cs[4].verdicts.push_back(c5(r));
    cs[5].verdicts.push_back(c6(r));
  }
  return cs;
}

int write_conclusions(const std::string& reports) {
  const std::vector<Conclusion> cs = evaluate(reports);
  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  fmt::format_to(o,
                 "# The thesis's conclusions, tested at both readings\n\n"
                 "Each conclusion the thesis draws (sections 4.6, 5.9-5.10) compares one study with another or with a "
                 "formula, so it can hold at one reading of the model and not at another. **thesis**: the parameters "
                 "as written (reports/STUDY/); **calibrated**: psi of eq. 4.6 calibrated on the biaxial phi_peak "
                 "(reports/calibrated/STUDY/, [calibration/report.md](calibration/report.md)). Every number is read "
                 "from the studies' summary.json (an ensemble's mean +- sd [95 % interval of the mean] where the "
                 "study ran several samples); the criterion of each verdict is stated beside it. This page is "
                 "rewritten with the index after every `dem2d reproduce`.\n\n");
  for (const auto& c : cs) {
    fmt::format_to(o, "## {}. {}\n\nCriterion: {}\n\n| reading | verdict | ours | why not |\n|---|---|---|---|\n",
                   c.number, c.statement, c.criterion);
    for (const auto& v : c.verdicts)
      fmt::format_to(o, "| {} | **{}** | {} | {} |\n", v.reading, v.state, v.numbers, v.why.empty() ? "-" : v.why);
    fmt::format_to(o, "\n");
  }
  const std::string path = reports + "/conclusions.md";
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
  f << fmt::to_string(b);
  return int(cs.size());
}

}  // namespace dem2d::conclusions
