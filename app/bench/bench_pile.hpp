// The benchmark pile of ../shared/peers (LAMMPS and LIGGGHTS on the same scene): a dense 2D
// pile of disks, d uniform in [0.5, 1] mm, walls at x = 0, x = W, y = 0, linear
// spring-dashpot kn = 1.2e7, kt = 0.8 kn with history, mu = 0.5, dt = 1.19e-8 s, g = 5e5.
#pragma once
#include "scene/scene.hpp"
#include "world/world.hpp"
#include <string>

namespace dem2d::bench {

struct PileConfig {
  std::vector<double> x, y, d;  // [m]
  double rho = 2600.0;
  double width = 0.0;  // W [m]
};

// Reads a LAMMPS data file of atom_style sphere ("id type diameter density x y z").
PileConfig read_lammps_data(const std::string& path);
// A pile made here when no peer file is given: rows of touching grains (gen_init.py's layout).
PileConfig make_rows(int n, unsigned long seed);

// Numbers the grains strip by strip along the grid: strips one grid cell wide (d_max + the
// skin of pile_scene) across the shorter side of the pile, each strip in order along it. Neighbours are then at
// most about two strips apart in index (reach = max(j - i) about 120 for this pile at any N),
// where the file's row-by-row order puts them a whole row apart (reach 1686 at N = 72000):
// the pair loop and the gather then find both grains of a pair in cache. The same pile;
// only the grains' numbering changes.
void order_along_grid(PileConfig& c);

enum class BenchModel { plain, thesis };

// The scene of the peers' benchmark. plain: spring-dashpot + tangential spring capped at
// mu Fn (LAMMPS gran/hooke/history); thesis: stick-slip (mu_s 0.5, mu_k 0.4) + shifted-normal
// rolling resistance.
// sphere: the damping is set for the peer's sphere masses (use_sphere_masses).
Scene pile_scene(const PileConfig& c, BenchModel m, bool sphere);

// LAMMPS sphere masses (m = 4/3 pi r^3 rho, I = 2/5 m r^2), for the benchmark only.
void use_sphere_masses(World& w, double rho);

}  // namespace dem2d::bench
