#include "bench/bench_pile.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <sstream>

namespace dem2d::bench {

PileConfig read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("bench: cannot open '{}': no such file", path));
  PileConfig c;
  std::string line;
  long natoms = -1;
  bool atoms = false;
  double xlo = 0, xhi = 0;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    if (!atoms) {
      if (line.find("atoms") != std::string::npos && natoms < 0) ss >> natoms;
      if (line.find("xlo xhi") != std::string::npos) ss >> xlo >> xhi;
      if (line.rfind("Atoms", 0) == 0) { atoms = true; std::getline(in, line); }
      continue;
    }
    if (line.empty()) { if (long(c.x.size()) >= natoms) break; continue; }
    if (!std::isdigit(static_cast<unsigned char>(line[0]))) break;
    long id, type;
    double d, rho, x, y, z;
    if (!(ss >> id >> type >> d >> rho >> x >> y >> z))
      throw InputError(fmt::format("bench: '{}': an Atoms line is not 'id type diameter density x y z': {}", path, line));
    c.x.push_back(x); c.y.push_back(y); c.d.push_back(d); c.rho = rho;
  }
  if (natoms > 0 && long(c.x.size()) != natoms)
    throw InputError(fmt::format("bench: '{}': read {} atoms, the header says {}", path, c.x.size(), natoms));
  c.width = xhi - xlo;
  if (c.width <= 0) {
    double xm = 0;
    for (std::size_t k = 0; k < c.x.size(); ++k) xm = std::max(xm, c.x[k] + 0.5 * c.d[k]);
    c.width = xm;
  }
  return c;
}

PileConfig make_rows(int n, unsigned long seed) {
  PileConfig c;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ud(0.5e-3, 1.0e-3), ug(0.0, 0.02e-3);
  // width as the peers: 50 mm per 4500 grains
  c.width = 0.05 * double(n) / 4500.0;
  double y = 0.5e-3, x = 0;
  while (int(c.x.size()) < n) {
    const double d = ud(rng);
    if (x + ug(rng) + d > c.width) { x = 0; y += 0.87e-3; continue; }
    x += ug(rng);
    c.x.push_back(x + 0.5 * d); c.y.push_back(y); c.d.push_back(d);
    x += d;
  }
  return c;
}

namespace {
constexpr double pile_skin = 1e-4;  // [m], the neighbour skin of pile_scene
}

void order_along_grid(PileConfig& c) {
  const std::size_t n = c.x.size();
  if (n == 0) return;
  const double cell = *std::max_element(c.d.begin(), c.d.end()) + pile_skin;  // the grid's cell
  const auto [xlo, xhi] = std::minmax_element(c.x.begin(), c.x.end());
  const auto [ylo, yhi] = std::minmax_element(c.y.begin(), c.y.end());
  // strips across the shorter side: columns of a wide pile, rows of a tall one
  const bool columns = *xhi - *xlo >= *yhi - *ylo;
  const std::vector<double>& across = columns ? c.x : c.y;
  const std::vector<double>& along = columns ? c.y : c.x;
  const double lo = columns ? *xlo : *ylo;
  std::vector<std::size_t> order(n);
  std::vector<long> strip(n);
  for (std::size_t k = 0; k < n; ++k) { order[k] = k; strip[k] = long(std::floor((across[k] - lo) / cell)); }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return strip[a] != strip[b] ? strip[a] < strip[b] : along[a] < along[b];
  });
  PileConfig s = c;
  for (std::size_t k = 0; k < n; ++k) { s.x[k] = c.x[order[k]]; s.y[k] = c.y[order[k]]; s.d[k] = c.d[order[k]]; }
  c = std::move(s);
}

Scene pile_scene(const PileConfig& c, BenchModel model, bool sphere) {
  Scene s;
  s.source_file = "(bench pile)";
  MaterialSpec m;
  m.name = "grain";
  m.density = c.rho;
  // LAMMPS gamma_n = 7.642e6 1/s times the effective mass; for a constant nu_n take the
  // effective mass of two mean (0.75 mm) grains, with the masses in use.
  const double rm = 0.375e-3;
  const double mm = sphere ? c.rho * 4.0 / 3.0 * pi * rm * rm * rm : c.rho * pi * rm * rm;
  m.contact.normal = {1.2e7, 7.642e6 * 0.5 * mm};
  m.contact.tangential = {0.8 * 1.2e7, 0.0, 0.5, model == BenchModel::plain ? 0.5 : 0.4};
  m.contact.rolling = {0.0, 0.5};
  s.materials.push_back(m);
  GroupSpec g;
  g.name = "g"; g.material = "grain";
  s.groups.push_back(g);
  s.tangential = model == BenchModel::plain ? TangentialLawKind::visco_elastic : TangentialLawKind::stick_slip;
  s.rolling = model == BenchModel::plain ? RollingLawKind::none : RollingLawKind::shifted_normal;
  s.gravity = Vec2(0, -5e5);
  s.neighbour = NeighbourKind::cell_grid;
  s.skin = pile_skin;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    GrainSpec gs;
    gs.x = c.x[k]; gs.y = c.y[k]; gs.r = 0.5 * c.d[k];
    s.grains.inline_grains.push_back(gs);
  }
  double ymax = 0;
  for (std::size_t k = 0; k < c.y.size(); ++k) ymax = std::max(ymax, c.y[k]);
  const double h = 2.0 * ymax + 0.01;
  auto wall = [&](const char* name, Vec2 a, Vec2 b) {
    WallSpec ws;
    ws.name = name; ws.a = a; ws.b = b; ws.contact = m.contact;
    s.walls.push_back(ws);
  };
  wall("bottom", Vec2(-0.01, 0), Vec2(c.width + 0.01, 0));
  wall("left", Vec2(0, -0.001), Vec2(0, h));
  wall("right", Vec2(c.width, -0.001), Vec2(c.width, h));
  s.time_step.dt = 1.19e-8;
  s.time_step.force = true;
  StageSpec st;
  st.name = "bench";
  st.end.duration = 1.0;
  s.stages.push_back(st);
  s.max_overlap_fraction = 0.5;
  return s;
}

void use_sphere_masses(World& w, double rho) {
  Grains& g = w.g;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double r = g.r[k];
    g.mass[k] = 4.0 / 3.0 * pi * r * r * r * rho;
    g.inertia[k] = 0.4 * g.mass[k] * r * r;
    g.inv_mx[k] = g.inv_my[k] = 1.0 / g.mass[k];
    g.inv_i[k] = 1.0 / g.inertia[k];
  }
}

}  // namespace dem2d::bench
