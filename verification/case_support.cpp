#include "verification/case_support.hpp"

namespace dem2d::verify {

ContactParams table_3_2() {
  ContactParams c;
  c.normal = {1.2e7, 41.38};
  c.tangential = {9.6e6, 33.10, 0.5, 0.45};
  c.rolling = {0.0, 0.5};
  return c;
}

ContactParams table_3_3() {
  ContactParams c = table_3_2();
  c.tangential.mu_k = 0.4;
  return c;
}

Scene base_scene(const ContactParams& c, double rho) {
  Scene s;
  s.source_file = "(verification case)";
  MaterialSpec m;
  m.name = "m"; m.density = rho; m.contact = c;
  s.materials.push_back(m);
  GroupSpec g;
  g.name = "g"; g.material = "m";
  s.groups.push_back(g);
  s.time_step.eps = 0.02;
  return s;
}

GrainSpec grain(double x, double y, double r, double vx, double vy, const std::string& group) {
  GrainSpec gs;
  gs.x = x; gs.y = y; gs.r = r; gs.vx = vx; gs.vy = vy; gs.group = group;
  return gs;
}

WallSpec wall(const std::string& name, Vec2 a, Vec2 b, const ContactParams& c) {
  WallSpec w;
  w.name = name; w.a = a; w.b = b; w.contact = c;
  return w;
}

StageSpec stage(const std::string& name, double duration) {
  StageSpec st;
  st.name = name;
  st.end.duration = duration;
  return st;
}

double run_in_memory(const Scene& s, const std::function<void(const World&)>& hook, const ScenePatchPtr& patch) {
  RunOptions opt;
  opt.quiet = true;
  opt.write_file = false;
  opt.patch = patch;
  Simulation sim(s, opt);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(hook);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double vel_x(const World& w, std::size_t k) { return w.g.vx[k] + 0.5 * w.dt * w.g.fx[k] * w.g.inv_mx[k]; }
double vel_y(const World& w, std::size_t k) { return w.g.vy[k] + 0.5 * w.dt * w.g.fy[k] * w.g.inv_my[k]; }
double spin(const World& w, std::size_t k) { return w.g.omega[k] + 0.5 * w.dt * w.g.torque[k] * w.g.inv_i[k]; }

}  // namespace dem2d::verify
