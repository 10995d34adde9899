// The three-grain study's figures, one per thesis figure (Fig. 4.13 has its two panels as
// two files): simulation points at the end of every load step, the quasi-static reference
// as lines, coloured by the branch of the loop.
#include "validation/three_grains/three_grains_data.hpp"

#include "plot/pictures.hpp"

#include <fmt/format.h>

namespace dem2d::three_grains {

namespace {

namespace tg = verify::three_grain;


// The reference loop of one mu, split into its branches (one series per contiguous run of
// a branch; the legend names each branch once).
void reference_lines(const MuRun& m, double (*get)(const tg::Point&), bool by_branch, std::vector<plot::Line>& out,
                     const std::string& label) {
  static const char* colour[5] = {"gray", "dark-blue", "red", "dark-green", "orange"};
  bool named[5] = {false, false, false, false, false};
  std::vector<double> x, y;
  Branch cur = m.branch.empty() ? Branch::confinement : m.branch[0];
  auto flush = [&](Branch b) {
    if (x.size() < 2) return;
    const int i = int(b);
    std::string title;
    if (by_branch && !named[i]) { title = fmt::format("{}, {}", label, branch_title(b)); named[i] = true; }
    if (!by_branch && !named[0]) { title = label; named[0] = true; }
    out.push_back(plot::make_line(title, x, y, by_branch ? fmt::format("lines lc rgb '{}'", colour[i]) : "lines"));
  };
  for (std::size_t k = 0; k < m.dense.size(); ++k) {
    if (by_branch && m.branch[k] != cur) {
      const bool join = !x.empty();
      const double lx = join ? x.back() : 0, ly = join ? y.back() : 0;
      flush(cur);
      x.clear(); y.clear();
      if (join) { x.push_back(lx); y.push_back(ly); }  // join the branches
      cur = m.branch[k];
    }
    if (m.branch[k] == Branch::confinement) continue;
    x.push_back(m.dense[k].sigma_v / 1e3);
    y.push_back(get(m.dense[k].p));
  }
  flush(cur);
}

plot::Line stage_points(const MuRun& m, double (*get)(const tg::Point&), const std::string& title, const std::string& style) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < m.run.points.size(); ++k) {
    x.push_back(m.run.sigma_v[k] / 1e3);
    y.push_back(get(m.run.points[k]));
  }
  return plot::make_line(title, x, y, style);
}

double k0_of(const tg::Point& p) { return p.k0; }
double f_of(const tg::Point& p) { return p.f; }
double cot2_of(const tg::Point& p) { return p.cot2; }
double mob_of(const tg::Point& p) { return p.mobilised; }

const MuRun* find(const Data& d, double mu) {
  for (const auto& m : d.runs) if (m.mu == mu) return &m;
  return nullptr;
}

}  // namespace

void draw_figures(const Data& d, const std::string& out) {
  const MuRun& m0 = d.runs.front();
  const MuRun* ml = find(d, d.mu_low);
  const MuRun* mh = find(d, d.mu_high);

  // Fig. 4.13a: K0, mu = 0 and the low friction
  {
    std::vector<plot::Line> L;
    reference_lines(m0, cot2_of, false, L, "cot^2(alpha), mu = 0 (eq. 4.10)");
    reference_lines(*ml, k0_of, true, L, fmt::format("mu = {}", ml->mu));
    L.push_back(stage_points(m0, k0_of, "simulation, mu = 0", "points pt 7 ps 1.2"));
    L.push_back(stage_points(*ml, k0_of, fmt::format("simulation, mu = {}", ml->mu), "points pt 6 ps 1.5"));
    plot::plot_lines(L, "sigma_v [kPa]", "K0 = sigma_xx / sigma_yy", out + "/fig_4_13_k0.png", false, false,
                     "Fig. 4.13a: K0 through a loading-unloading cycle, low friction");
  }
  // Fig. 4.13b: K0 for every mu
  {
    std::vector<plot::Line> L;
    for (const auto& m : d.runs) reference_lines(m, k0_of, false, L, fmt::format("quasi-static, mu = {}", m.mu));
    int pt = 4;
    for (const auto& m : d.runs) L.push_back(stage_points(m, k0_of, fmt::format("simulation, mu = {}", m.mu), fmt::format("points pt {}", pt++)));
    plot::plot_lines(L, "sigma_v [kPa]", "K0 = sigma_xx / sigma_yy", out + "/fig_4_13b_k0_mu.png", false, false,
                     "Fig. 4.13b: K0 loops for several friction coefficients");
  }
  // Fig. 4.12: F, mu = 0 (a) and with friction (b)
  {
    std::vector<plot::Line> L;
    reference_lines(m0, cot2_of, false, L, "cot^2(alpha), mu = 0 (eq. 4.11)");
    reference_lines(*ml, f_of, true, L, fmt::format("mu = {}", ml->mu));
    if (mh) reference_lines(*mh, f_of, false, L, fmt::format("quasi-static, mu = {}", mh->mu));
    L.push_back(stage_points(m0, f_of, "simulation, mu = 0", "points pt 7 ps 1.2"));
    L.push_back(stage_points(*ml, f_of, fmt::format("simulation, mu = {}", ml->mu), "points pt 6 ps 1.5"));
    if (mh) L.push_back(stage_points(*mh, f_of, fmt::format("simulation, mu = {}", mh->mu), "points pt 4 ps 1.5"));
    plot::plot_lines(L, "sigma_v [kPa]", "F = Phi_xx / Phi_yy", out + "/fig_4_12_anisotropy.png", false, false,
                     "Fig. 4.12: structural anisotropy through the cycle");
  }
  // Fig. 4.10: the friction force against the normal force, loading and unloading. The sign:
  // Ft on the bottom grain along s; the curve's direction shows where it turns.
  {
    std::vector<plot::Line> L;
    for (const MuRun* m : {ml, mh}) {
      if (!m) continue;
      std::vector<double> x, y;
      for (std::size_t k = 0; k < m->dense.size(); ++k)
        if (m->branch[k] != Branch::confinement) {
          x.push_back(m->dense[k].sigma_v / 1e3);
          y.push_back(m->dense[k].p.mobilised / m->mu);
        }
      L.push_back(plot::make_line(fmt::format("quasi-static |Ft| / (mu Fn), mu = {}", m->mu), x, y));
      L.push_back(stage_points(*m, mob_of, fmt::format("simulation, mu = {}", m->mu), "points pt 6"));
      for (double& v : L.back().y) v /= m->mu;
    }
    plot::plot_lines(L, "sigma_v [kPa]", "|Ft| / (mu Fn): 1 sliding, < 1 locked", out + "/fig_4_10_forces.png", false, false,
                     "Fig. 4.10: friction force at the grain-grain contacts, loading then unloading");
  }
  // Fig. 4.11: the assembly at the end of the confinement and at 100 kPa
  if (mh && mh->run.states.size() >= tg::n_load) {
    for (std::size_t which : {std::size_t(0), tg::n_load - 1}) {
      const tg::State& st = mh->run.states[which];
      std::vector<plot::WallLine> walls;
      for (const auto& [a, b] : st.walls) walls.push_back({a, b});
      plot::PictureOptions po;
      po.colour_by = "none";
      po.title = which == 0 ? "Fig. 4.11: after the confinement at 10 kPa" : fmt::format("Fig. 4.11: at 100 kPa, mu = {}", mh->mu);
      plot::plot_grains(st.grains, walls, out + (which == 0 ? "/fig_4_11_assembly.png" : "/fig_4_11b_assembly_100kPa.png"), po);
    }
  }
}

}  // namespace dem2d::three_grains
