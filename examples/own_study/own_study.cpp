// A study built on the dem2d engine: a pile of grains dropped into a box settles, and the study
// measures the share of the pile's weight that the bottom carries. The walls have friction, so
// the side walls hold up part of it (Janssen's effect in a silo); at rest the walls together
// carry the whole weight, which the study prints alongside as a check of equilibrium.
//   own_study [steps]
#include "core/build_info.hpp"
#include "measure/wall_pressure.hpp"
#include "scene/scene.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace dem2d;

namespace {

// n disks of radius 0.5-0.95 mm on a grid, dropped into a box as wide as the grid: the
// thesis's contact model (stick-slip friction, shifted-normal rolling resistance) and a strong
// gravity so that the pile settles in a few ten thousand steps (a fraction of a second).
Scene pile(int n) {
  Scene s;
  s.source_file = "(own_study)";
  MaterialSpec m;
  m.name = "sand";
  m.contact.normal = {1.2e7, 41.38};
  m.contact.tangential = {9.6e6, 33.10, 0.5, 0.4};
  m.contact.rolling = {0.0, 0.5};
  s.materials.push_back(m);
  GroupSpec g;
  g.name = "g";
  g.material = "sand";
  s.groups.push_back(g);
  s.tangential = TangentialLawKind::stick_slip;
  s.rolling = RollingLawKind::shifted_normal;
  s.gravity = Vec2(0, -9.81 * 1000);
  const int cols = int(std::sqrt(double(n))) + 1;
  const double d = 2.2e-3;
  for (int k = 0; k < n; ++k) {
    GrainSpec gs;
    const int i = k % cols, j = k / cols;
    gs.r = 0.5e-3 + 0.45e-3 * std::fmod(0.618034 * k, 1.0);
    gs.x = d * (i + 0.5) + 0.2e-3 * (j % 2);
    gs.y = d * (j + 0.5);
    s.grains.inline_grains.push_back(gs);
  }
  const double w = d * cols;
  auto wall = [&](const char* name, Vec2 a, Vec2 b) {
    WallSpec ws;
    ws.name = name;
    ws.a = a;
    ws.b = b;
    ws.contact = m.contact;
    s.walls.push_back(ws);
  };
  wall("bottom", Vec2(-0.001, 0), Vec2(w + 0.001, 0));
  wall("left", Vec2(0, 0), Vec2(0, 1.5 * w));
  wall("right", Vec2(w, 0), Vec2(w, 1.5 * w));
  StageSpec st;
  st.name = "settle";
  st.end.duration = 1.0;
  s.stages.push_back(st);
  s.time_step.eps = 0.1;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const long long steps = argc > 1 ? std::atoll(argv[1]) : 40000;
  const Scene s = pile(300);
  World w = build_world(s);
  with_model(w, [&](auto model) {
    using S = Stepper<decltype(model)>;
    for (long long k = 0; k < steps; ++k) S::step(w);
  });

  // The weight, and what each wall receives from the grains (measure/wall_pressure.hpp).
  double weight = 0.0;
  for (double m : w.g.mass) weight += m * -s.gravity.y();
  const auto contacts = w.contact_records(true);
  double carried[3];
  for (index_t k = 0; k < 3; ++k) {
    const auto load = measure::wall_load(contacts, k, w.walls[k].a, w.walls[k].b);
    carried[k] = -load.force.y();  // the grains push the walls down
  }
  const double walls = carried[0] + carried[1] + carried[2];
  std::printf("engine %s %s\n", dem2d::build_version(), dem2d::build_commit());
  std::printf("grains %zu\n", w.g.r.size());
  std::printf("steps %lld\n", steps);
  std::printf("time_s %.6g\n", w.t);
  std::printf("kinetic_energy_J_per_m %.6g\n", w.kinetic_energy());
  std::printf("weight_N_per_m %.9g\n", weight);
  std::printf("walls_carry_N_per_m %.9g\n", walls);
  std::printf("bottom_share %.6f\n", carried[0] / weight);
  std::printf("side_walls_share %.6f\n", (carried[1] + carried[2]) / weight);
  return 0;
}
