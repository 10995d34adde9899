// The stress-path study's figures (thesis Figs. 5.20-5.23 and the checks) and stress_path.h5,
// which keeps every test's rows (biaxial::row_columns) for redrawing.
#include "validation/stress_path/stress_path_study.hpp"

#include "io/h5_file.hpp"
#include "plot/pictures.hpp"
#include "validation/biaxial/row_series.hpp"
#include "validation/cell/mohr_plot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

namespace dem2d::stress_path {

namespace {

using biaxial::Row;

const char* colour[] = {"1b9e77", "d95f02", "7570b3"};

using biaxial::line_of;

double pct_a(const Row& r) { return 100 * r.eps_a; }
double pct_l(const Row& r) { return 100 * r.eps_l; }
double q_kpa(const Row& r) { return r.q / 1e3; }
double ev_pct(const Row& r) { return 100 * r.eps_v; }

// The BUCT of a set, k-th in ascending sigma_0.
const TestResult* buct_of(const StudyResult& R, const std::string& set, std::size_t k) {
  std::size_t n = 0;
  for (std::size_t j = 0; j < R.buct.size(); ++j)
    if (R.buct_sum[j].set == set && n++ == k) return &R.buct[j];
  return nullptr;
}

void write_h5(const StudyResult& R) {
  h5::File f = h5::File::create(R.options.out + "/stress_path.h5");
  f.set_attr("/", "study", "stress_path");
  f.set_attr("/", "size", R.options.size);
  auto put = [&](const std::string& g, const TestResult& t) {
    f.ensure_group(g);
    f.set_attr(g, "sigma3", t.spec.sigma3);
    f.set_attr(g, "path", t.spec.path == biaxial::StressPath::compression ? "compression" : "lateral_unloading");
    f.set_attr(g, "strain_rate", t.spec.strain_rate);
    f.set_attr(g, "unloading_rate", t.spec.unloading_rate);
    f.set_attr(g, "dt", t.dt);
    f.set_attr(g, "grains", (long long)t.grains);
    f.set_attr(g, "wall_s", t.wall_s);
    f.series_create(g + "/series", biaxial::row_columns());
    for (const auto& r : t.rows) {
      const std::vector<double> v = biaxial::row_values(r);
      f.series_append(g + "/series", v.data());
    }
  };
  for (const auto& t : R.cbct) put("/cbct/" + t.spec.name, t);
  for (std::size_t k = 0; k < R.buct.size(); ++k) put("/buct/" + R.buct_sum[k].set + "/" + R.buct[k].spec.name, R.buct[k]);
}

}  // namespace

void draw_figures(const StudyResult& R) {
  const std::string dir = R.options.out;
  write_h5(R);
  // Fig. 5.21: one figure per mean stress: CBCT q against axial strain, the BUCTs against
  // lateral strain
  const char* panel[] = {"a", "b", "c"};
  for (std::size_t k = 0; k < R.cbct.size() && k < 3; ++k) {
    std::vector<plot::Line> ls;
    const auto& c = R.cbct[k];
    ls.push_back(line_of(c, fmt::format("CBCT, sigma_3 = {:.0f} kPa: q against axial strain", c.spec.sigma3 / 1e3),
                         fmt::format("lines lc rgb 0x{}", colour[k]), pct_a, q_kpa));
    if (const TestResult* b = buct_of(R, "own", k))
      ls.push_back(line_of(*b, fmt::format("BUCT, sigma_0 = {:.1f} kPa (our CBCT peak): q against lateral strain",
                                           b->spec.sigma3 / 1e3),
                           fmt::format("lines dt 2 lc rgb 0x{}", colour[k]), pct_l, q_kpa));
    if (const TestResult* b = buct_of(R, "thesis", k))
      ls.push_back(line_of(*b, fmt::format("BUCT, sigma_0 = {:.0f} kPa (thesis): q against lateral strain",
                                           b->spec.sigma3 / 1e3),
                           "lines dt 3 lc rgb 'black'", pct_l, q_kpa));
    plot::plot_lines(ls, "axial strain (CBCT) or lateral strain (BUCT) [%]", "deviatoric stress q = sigma_1 - sigma_3 [kPa]",
                     dir + "/fig_5_21" + panel[k] + "_q_strain.png", false, false,
                     fmt::format("CBCT at {:.0f} kPa and the BUCT from its sigma_1 at failure", c.spec.sigma3 / 1e3));
  }
  // Fig. 5.22: volumetric strain, all pairs
  {
    std::vector<plot::Line> ls;
    for (std::size_t k = 0; k < R.cbct.size() && k < 3; ++k) {
      const auto& c = R.cbct[k];
      ls.push_back(line_of(c, fmt::format("CBCT {:.0f} kPa, against axial strain", c.spec.sigma3 / 1e3),
                           fmt::format("lines lc rgb 0x{}", colour[k]), pct_a, ev_pct));
      if (const TestResult* b = buct_of(R, "own", k))
        ls.push_back(line_of(*b, fmt::format("BUCT {:.1f} kPa, against lateral strain", b->spec.sigma3 / 1e3),
                             fmt::format("lines dt 2 lc rgb 0x{}", colour[k]), pct_l, ev_pct));
    }
    plot::plot_lines(ls, "axial strain (CBCT) or lateral strain (BUCT) [%]", "volumetric strain (dilation > 0) [%]",
                     dir + "/fig_5_22_volumetric.png", false, false, "volumetric strain, CBCT and BUCT");
  }
  // Fig. 5.23: Mohr circles at failure and the envelopes
  {
    cell::MohrSet cb{"CBCT peak", {}, {}, R.cbct_peak}, bu{"BUCT at q_max", {}, {}, R.buct_own[0]};
    for (const auto& s : R.cbct_sum) {
      cb.circles.push_back({s.sigma1_peak, s.sigma3_peak});
      cb.labels.push_back(fmt::format("sigma_3 = {:.0f} kPa", s.sigma3_target / 1e3));
    }
    for (const auto& s : R.buct_sum)
      if (s.set == "own") {
        bu.circles.push_back(s.circles[0]);
        bu.labels.push_back(fmt::format("sigma_0 = {:.1f} kPa", s.sigma0 / 1e3));
      }
    cell::plot_mohr({cb, bu}, "Mohr circles at failure: CBCT (peak) and BUCT (largest q)", dir + "/fig_5_23_mohr.png");
  }
  // Fig. 5.20 (ours): the measured paths in the p-q plane
  {
    std::vector<plot::Line> ls;
    auto p_kpa = [](const Row& r) { return r.p / 1e3; };
    for (std::size_t k = 0; k < R.cbct.size() && k < 3; ++k) {
      ls.push_back(line_of(R.cbct[k], fmt::format("CBCT {:.0f} kPa (OA)", R.cbct[k].spec.sigma3 / 1e3),
                           fmt::format("lines lc rgb 0x{}", colour[k]), p_kpa, q_kpa));
      if (const TestResult* b = buct_of(R, "own", k))
        ls.push_back(line_of(*b, fmt::format("BUCT {:.1f} kPa (OE)", b->spec.sigma3 / 1e3),
                             fmt::format("lines dt 2 lc rgb 0x{}", colour[k]), p_kpa, q_kpa));
    }
    plot::plot_lines(ls, "p = (sigma_1 + sigma_3) / 2 [kPa]", "q = sigma_1 - sigma_3 [kPa]",
                     dir + "/fig_5_20_stress_paths.png", false, false, "measured stress paths (thesis Fig. 5.20)");
  }
  // The BUCT's control: measured lateral stress and sigma_1 against the target (middle test)
  if (const TestResult* b = buct_of(R, "own", 1)) {
    auto t_of = [](const Row& r) { return r.t; };
    std::vector<plot::Line> ls;
    ls.push_back(line_of(*b, "target of the lateral walls", "lines dt 2 lc rgb 'black'", t_of,
                         [](const Row& r) { return r.target3 / 1e3; }));
    ls.push_back(line_of(*b, "sigma_3 measured (lateral walls)", "lines lc rgb 0xd95f02", t_of,
                         [](const Row& r) { return r.sigma3 / 1e3; }));
    ls.push_back(line_of(*b, "sigma_1 measured (platens)", "lines lc rgb 0x1b9e77", t_of,
                         [](const Row& r) { return r.sigma1 / 1e3; }));
    ls.push_back(line_of(*b, "lateral strain x 1000 kPa", "lines lc rgb 0x7570b3", t_of,
                         [](const Row& r) { return 1e3 * r.eps_l; }));
    plot::plot_lines(ls, "time since the start of unloading [s]", "stress [kPa]", dir + "/buct_control.png", false, false,
                     fmt::format("BUCT from {:.1f} kPa: stress control until failure, then the capped lateral speed",
                                 b->spec.sigma3 / 1e3));
  }
  // The BUCT envelope against the lateral strain it is read at, beside the thesis's 25 deg
  // and our CBCT angles
  if (!R.sweep_eps_l.empty()) {
    std::vector<double> x;
    for (double e : R.sweep_eps_l) x.push_back(100 * e);
    const std::vector<double> ends = {x.front(), x.back()};
    auto flat = [&](double v) { return std::vector<double>{v, v}; };
    std::vector<plot::Line> ls;
    ls.push_back(plot::make_line("BUCT, our sigma_0", x, R.sweep_phi_own, "lines lc rgb 0x1b9e77"));
    ls.push_back(plot::make_line("BUCT, thesis sigma_0", x, R.sweep_phi_thesis, "lines dt 2 lc rgb 0xd95f02"));
    ls.push_back(plot::make_line("thesis BUCT: 25 deg", ends, flat(thesis::buct_phi), "lines dt 3 lc rgb 'black'"));
    ls.push_back(plot::make_line(fmt::format("our CBCT peak: {:.1f} deg", R.cbct_peak.phi_deg), ends,
                                 flat(R.cbct_peak.phi_deg), "lines dt 4 lc rgb 0x7570b3"));
    ls.push_back(plot::make_line(fmt::format("our CBCT residual: {:.1f} deg", R.cbct_residual.phi_deg), ends,
                                 flat(R.cbct_residual.phi_deg), "lines dt 5 lc rgb 0x7570b3"));
    plot::plot_lines(ls, "lateral strain the BUCT circles are read at [%]", "friction angle of the envelope [deg]",
                     dir + "/buct_phi_lateral_strain.png", false, false,
                     "BUCT envelope read at fixed lateral strains (circles: mean over +-0.125 %)");
  }
  // Rate check
  {
    const TestResult* ref = buct_of(R, "thesis", 1);
    const TestResult* half = buct_of(R, "rate_check", 0);
    if (ref && half) {
      std::vector<plot::Line> ls;
      ls.push_back(line_of(*ref, fmt::format("r = {:.3g} 1/s", ref->spec.unloading_rate), "lines lc rgb 0x1b9e77",
                           pct_l, q_kpa));
      ls.push_back(line_of(*half, fmt::format("r = {:.3g} 1/s", half->spec.unloading_rate),
                           "lines dt 2 lc rgb 0xd95f02", pct_l, q_kpa));
      plot::plot_lines(ls, "lateral strain [%]", "q [kPa]", dir + "/check_rate_buct.png", false, false,
                       fmt::format("BUCT from {:.0f} kPa at two unloading rates", ref->spec.sigma3 / 1e3));
    }
  }
}

}  // namespace dem2d::stress_path
