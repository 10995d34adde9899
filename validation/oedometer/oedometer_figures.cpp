// The oedometer study's figures, one per thesis figure (its a/b panels as two files where
// the thesis has two), and the rows of every test as text beside them.
#include "validation/oedometer/oedometer_study.hpp"

#include "plot/gnuplot.hpp"
#include "plot/pictures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

namespace dem2d::oedometer {

namespace {

const char* sv_label = "sigma_v = sigma_yy, Love-Weber (eq. 4.7) [kPa]";

// One series per leg of a test: x = sigma_v [kPa], y = get(row).
template <class F>
plot::Line leg_line(const TestResult& t, int leg, const std::string& title, const std::string& style, F get) {
  plot::Line l;
  l.title = title;
  l.style = style;
  for (const auto& r : t.rows)
    if (r.leg == leg) {
      l.x.push_back(r.syy / 1e3);
      l.y.push_back(get(r));
    }
  return l;
}

plot::Line curve(const std::string& title, const std::string& style, const std::vector<double>& x,
                 const std::vector<double>& y) {
  plot::Line l;
  l.title = title;
  l.style = style;
  l.x = x;
  l.y = y;
  return l;
}

// A formula along the path: loading at OCR = 1 from s0 to smax, unloading smax -> s0.
plot::Line formula(const std::string& title, const std::string& style, double s0, double smax,
                   const std::function<double(double)>& k0_of_ocr) {
  std::vector<double> x, y;
  x.push_back(s0 / 1e3);
  y.push_back(k0_of_ocr(1.0));
  for (int k = 0; k <= 100; ++k) {
    const double s = smax + (s0 - smax) * k / 100.0;
    x.push_back(s / 1e3);
    y.push_back(k0_of_ocr(smax / s));
  }
  return curve(title, style, x, y);
}

void write_rows(const TestResult& t, const std::string& path) {
  std::string s = "#";
  for (const auto& c : row_columns()) s += " " + c;
  s += fmt::format("\n# oedometer test {}: {} grains, dt {:.6g} s, stress rate {:.6g} Pa/s; SI units\n", t.spec.name,
                   t.grains, t.dt, t.spec.stress_rate);
  for (const auto& r : t.rows) {
    const std::vector<double> v = row_values(r);
    for (std::size_t k = 0; k < v.size(); ++k) s += fmt::format("{}{:.9g}", k ? " " : "", v[k]);
    s += "\n";
  }
  plot::write_file(path, s);
}

void rose_pair(const RestState& st, const std::string& out, const std::string& which, const std::string& when) {
  const std::string label = when == "after" ? "at rest after the cycle" : "at rest before loading";
  std::vector<double> counts, fn;
  for (std::size_t k = 0; k < st.rose.count.size(); ++k) {
    counts.push_back(double(st.rose.count[k]));
    fn.push_back(st.rose.mean_fn[k]);
  }
  plot::plot_rose(st.rose.bin_lo_deg, counts, out + "/fig_4_8" + which + "_rose_contacts_" + when + ".png",
                  fmt::format("contacts per 10 deg of normal direction (0 deg: normal along x), {}", label));
  plot::plot_rose(st.rose.bin_lo_deg, fn, out + "/fig_4_9" + which + "_rose_fn_" + when + ".png",
                  fmt::format("mean normal force [N/m] per 10 deg of normal direction (0 deg: normal along x), {}", label));
}

}  // namespace

void draw_figures(const StudyResult& R) {
  const std::string& out = R.options.out;
  const TestResult& a = R.cycle;
  const double s0 = a.spec.path.front(), smax = R.sigma_max_a;
  write_rows(R.cycle, out + "/oedometer_cycle_100kPa.tsv");
  write_rows(R.cycle_slow, out + "/oedometer_cycle_100kPa_half_rate.tsv");
  write_rows(R.cycles3, out + "/oedometer_three_cycles_200kPa.tsv");
  write_rows(R.cycle_rough, out + "/oedometer_cycle_100kPa_rough_plates.tsv");

  // Fig. 4.4
  {
    std::vector<plot::Line> ls;
    ls.push_back(leg_line(a, 0, "DEM loading (Love-Weber)", "lines lc rgb 'dark-green'", [](const Row& r) { return r.k0; }));
    ls.push_back(leg_line(a, 1, "DEM unloading (Love-Weber)", "lines lc rgb 'dark-orange'", [](const Row& r) { return r.k0; }));
    ls.push_back(leg_line(a, 0, "walls, loading", "lines dt 3 lc rgb 'dark-green'", [](const Row& r) { return r.k0_wall; }));
    ls.push_back(leg_line(a, 1, "walls, unloading", "lines dt 3 lc rgb 'dark-orange'", [](const Row& r) { return r.k0_wall; }));
    ls.push_back(leg_line(R.cycle_slow, 0, "half rate", "lines lc rgb 'gray'", [](const Row& r) { return r.k0; }));
    ls.push_back(leg_line(R.cycle_slow, 1, "", "lines lc rgb 'gray'", [](const Row& r) { return r.k0; }));
    ls.push_back(formula("Jaky / Mayne-Kulhawy (eq. 4.3), phi = 30", "lines dt 2 lc rgb 'black'", s0, smax,
                         [](double o) { return mayne_kulhawy(thesis::phi_deg, o); }));
    const double po = R.phi_own;
    ls.push_back(formula(fmt::format("Mayne-Kulhawy, phi = {:.1f} (biaxial study)", po), "lines dt 2 lc rgb 'dark-grey'",
                         s0, smax, [po](double o) { return mayne_kulhawy(po, o); }));
    ls.push_back(formula("Zeng-Ni (eq. 4.4), a = 0.9, b = 0.8", "lines dt 4 lc rgb 'dark-violet'", s0, smax,
                         [](double o) { return zeng_ni(thesis::phi_deg, o, thesis::zn_a, thesis::zn_b); }));
    const ZengNiFit f = R.fit30;
    ls.push_back(formula(fmt::format("Zeng-Ni fitted, a = {:.3f}, b = {:.3f}", f.a, f.b), "lines lc rgb 'magenta'", s0,
                         smax, [f](double o) { return zeng_ni(thesis::phi_deg, o, f.a, f.b); }));
    plot::plot_lines(ls, sv_label, "K0 = sigma_xx / sigma_yy", out + "/fig_4_4_k0_cycle.png", false, false,
                     "K0 through one cycle 10 - 100 - 10 kPa (thesis Fig. 4.4)");
  }
  // Fig. 4.5
  {
    const char* col[3] = {"dark-green", "dark-orange", "dark-violet"};
    std::vector<plot::Line> ls;
    for (int c = 0; c < 3; ++c) {
      ls.push_back(leg_line(R.cycles3, 2 * c, fmt::format("cycle {} loading", c + 1), fmt::format("lines lc rgb '{}'", col[c]),
                            [](const Row& r) { return r.k0; }));
      ls.push_back(leg_line(R.cycles3, 2 * c + 1, fmt::format("cycle {} unloading", c + 1),
                            fmt::format("lines dt 2 lc rgb '{}'", col[c]), [](const Row& r) { return r.k0; }));
    }
    plot::plot_lines(ls, sv_label, "K0 = sigma_xx / sigma_yy", out + "/fig_4_5_k0_three_cycles.png", false, false,
                     "K0 through three cycles 10 - 200 - 10 kPa (thesis Fig. 4.5)");
  }
  // Fig. 4.6
  {
    std::vector<plot::Line> ls;
    ls.push_back(leg_line(a, 0, "Phi_xx (normals along x: thesis 'vertical contacts'), loading", "lines lc rgb 'dark-green'",
                          [](const Row& r) { return r.phi_xx; }));
    ls.push_back(leg_line(a, 1, "Phi_xx, unloading", "lines dt 2 lc rgb 'dark-green'", [](const Row& r) { return r.phi_xx; }));
    ls.push_back(leg_line(a, 0, "Phi_yy (normals along y: thesis 'horizontal contacts'), loading", "lines lc rgb 'dark-orange'",
                          [](const Row& r) { return r.phi_yy; }));
    ls.push_back(leg_line(a, 1, "Phi_yy, unloading", "lines dt 2 lc rgb 'dark-orange'", [](const Row& r) { return r.phi_yy; }));
    plot::plot_lines(ls, sv_label, "fabric tensor components (eq. 4.8)", out + "/fig_4_6a_fabric.png", false, false,
                     "Fabric through the cycle (thesis Fig. 4.6a)");
    std::vector<plot::Line> lf;
    lf.push_back(leg_line(a, 0, "loading", "lines lc rgb 'dark-green'", [](const Row& r) { return r.anisotropy; }));
    lf.push_back(leg_line(a, 1, "unloading", "lines lc rgb 'dark-orange'", [](const Row& r) { return r.anisotropy; }));
    lf.push_back(curve("F = 1", "lines dt 2 lc rgb 'black'", {s0 / 1e3, smax / 1e3}, {1.0, 1.0}));
    plot::plot_lines(lf, sv_label, "F = Phi_xx / Phi_yy (> 1: more normals along x)", out + "/fig_4_6b_anisotropy.png", false,
                     false, "Degree of fabric anisotropy (thesis Fig. 4.6b)");
  }
  // Fig. 4.7
  {
    std::vector<plot::Line> ls;
    ls.push_back(leg_line(a, 0, "normals 0-10 deg from x (thesis 'vertical contacts'), loading", "lines lc rgb 'dark-green'",
                          [](const Row& r) { return r.n_0_10; }));
    ls.push_back(leg_line(a, 1, "normals 0-10 deg, unloading", "lines dt 2 lc rgb 'dark-green'", [](const Row& r) { return r.n_0_10; }));
    ls.push_back(leg_line(a, 0, "normals 80-90 deg from x (thesis 'horizontal contacts'), loading", "lines lc rgb 'dark-orange'",
                          [](const Row& r) { return r.n_80_90; }));
    ls.push_back(leg_line(a, 1, "normals 80-90 deg, unloading", "lines dt 2 lc rgb 'dark-orange'",
                          [](const Row& r) { return r.n_80_90; }));
    plot::plot_lines(ls, sv_label, "grain-grain contacts in the band", out + "/fig_4_7_normal_bands.png", false, false,
                     "Contacts by normal direction (thesis Fig. 4.7)");
  }
  // Figs. 4.8-4.9
  rose_pair(a.initial, out, "a", "initial");
  rose_pair(a.final, out, "b", "after");
}

}  // namespace dem2d::oedometer
