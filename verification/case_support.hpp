// What the cases share: the thesis's parameter sets as Scene pieces, and an in-memory run
// that hands every step to the case (no file written).
#pragma once
#include "run/simulation.hpp"
#include "scene/scene.hpp"
#include "verification/case.hpp"
#include <chrono>
#include <functional>

namespace dem2d::verify {

// Thesis Table 3.2 (single-grain tests): kn 1.2e7, ks 9.6e6, nu_n 41.38, nu_s 33.10,
// mu_s 0.5, mu_k 0.45, rho 2600.
ContactParams table_3_2();
// Thesis Table 3.3 (granular samples): as 3.2 with mu_k = 0.4.
ContactParams table_3_3();

// A scene with one material "m" (density rho, contact params c), one group "g".
Scene base_scene(const ContactParams& c, double rho = 2600.0);
GrainSpec grain(double x, double y, double r, double vx = 0, double vy = 0, const std::string& group = "");
WallSpec wall(const std::string& name, Vec2 a, Vec2 b, const ContactParams& c);
StageSpec stage(const std::string& name, double duration);

// Runs the scene in memory; hook sees the world at every step (observer time: positions,
// forces and v_k of time t). Returns the wall time [s].
// patch: the settings of an audit (verify::Options::patch), applied to the scene first.
double run_in_memory(const Scene& s, const std::function<void(const World&)>& hook,
                     const ScenePatchPtr& patch = nullptr);

// Velocity of grain k at observer time (mean of the half steps, eq. 2.20).
double vel_x(const World& w, std::size_t k);
double vel_y(const World& w, std::size_t k);
double spin(const World& w, std::size_t k);

}  // namespace dem2d::verify
