// The symmetric three-grain assembly of thesis 4.5.3-4.5.5 (Figs. 4.10-4.13): the scene, its
// oedometric cycle 10 -> 100 -> 10 kPa, what is measured on its two grain-grain contacts, and
// the quasi-static reference (the static equilibrium of the same springs along the load
// path). The verification case three_grain_k0 and the three_grains study both use these
// (the choices where the thesis is silent are argued in three_grain_k0.cpp).
#pragma once
#include "scene/scene_patch.hpp"
#include "contact/contact_params.hpp"
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "core/types.hpp"

#include <vector>

namespace dem2d::verify::three_grain {

inline constexpr double radius = 1e-3;             // Table 3.3, r_max = 1 mm
inline constexpr double half_gap = 1.15 * radius;  // bottom grain centres at x = +-1.15 r
inline constexpr double x_wall = half_gap + radius;
inline constexpr double width = 2 * x_wall;        // loaded length of the top plate

// sigma_v at the end of each stage [Pa]: the 10 kPa confinement, 20..100 kPa, 90..10 kPa.
std::vector<double> load_path();
inline constexpr std::size_t n_load = 10;  // path[0..9] loading, path[9..18] unloading

// What is measured on the two grain-grain contacts.
struct Point {
  double k0 = 0, f = 0, alpha = 0, cot2 = 0, mobilised = 0;  // mobilised: |Ft|/Fn
};
Point measure_contacts(const std::vector<ContactRecord>& cs);

// The quasi-static reference at the end of every stage (stage 1 frictionless, then mu).
// dense (optional): every load increment along the path, for drawing the loop.
struct RefPoint {
  double sigma_v = 0;
  std::size_t stage = 0;  // index into load_path(); 0 is the frictionless confinement
  bool loading = true;
  Point p;
};
std::vector<Point> reference_path(const ContactParams& c, double mu, std::vector<RefPoint>* dense = nullptr);

// A run of the scene with grain-grain friction mu from the first loading stage on.
struct CycleOptions {
  double mu = 0;
  double dt_factor = 1;
  double max_speed = 5e-4;   // plate speed cap [m/s]
  double stage_s = 0.025;    // each 10 kPa stage; the confinement twice that
  long long trace_every = 0; // > 0: also the plate stress and the contacts every n steps
  bool keep_states = false;  // the grains, walls and contacts at the end of every stage
  ScenePatchPtr patch;       // an audit's or a study's settings (scene/scene_patch.hpp)
};
struct State {
  Grains grains;
  std::vector<std::pair<Vec2, Vec2>> walls;  // end points
  std::vector<ContactRecord> contacts;
};
struct Run {
  std::vector<Point> points;   // end of each stage
  std::vector<double> sigma_v; // plate stress measured at the end of each stage [Pa]
  std::vector<double> trace_t, trace_sigma_v;
  std::vector<Point> trace;
  std::vector<State> states;   // keep_states: end of each stage
  double wall_s = 0, dt = 0;
};
Run simulate(const CycleOptions& o);

}  // namespace dem2d::verify::three_grain
