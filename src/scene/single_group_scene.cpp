#include "scene/single_group_scene.hpp"

namespace dem2d {

Scene single_group_scene(const SingleGroupSpec& spec, const Grains& g) {
  Scene s;
  s.source_file = spec.source;
  s.title = spec.title;
  s.gravity = Vec2::Zero();
  s.tangential = spec.tangential;
  s.rolling = spec.rolling;
  s.rolling_lever = spec.rolling_lever;
  s.clip_normal = true;
  MaterialSpec m;
  m.name = spec.material;
  m.density = spec.density;
  m.contact = spec.contact;
  s.materials.push_back(m);
  GroupSpec gr;
  gr.name = "grains";
  gr.material = spec.material;
  s.groups.push_back(gr);
  s.grains.inline_grains.reserve(g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    GrainSpec gs;
    gs.x = g.x[k];
    gs.y = g.y[k];
    gs.r = g.r[k];
    gs.vx = g.vx[k];
    gs.vy = g.vy[k];
    gs.omega = g.omega[k];
    gs.theta = g.theta[k];
    gs.group = "grains";
    s.grains.inline_grains.push_back(gs);
  }
  return s;
}

}  // namespace dem2d
