// Time step choice and the single-contact critical step (central difference: dt < 2/w, with
// damping ratio zeta dt < (2/w)(sqrt(1 + zeta^2) - zeta).
#pragma once
#include "world/world.hpp"
#include <string>

namespace dem2d {

struct TimeStepInfo {
  double dt = 0.0;
  double dt_critical = 0.0;  // smallest single-contact critical step of the scene
  std::string limiting;      // which oscillator sets dt_critical
};

// Central difference on one oscillator of frequency w and damping ratio zeta is stable for
// dt < (2/w)(sqrt(1 + zeta^2) - zeta). The scene's oscillators: normal disk-disk (m* = m/2
// for the lightest grain with itself), normal disk-wall (m* = m), tangential disk-disk
// sqrt(6 kt/m) and disk-wall sqrt(3 kt/m) with free rotation (verification/critical_time_step.cpp).
double critical_step_oscillator(double w, double zeta);
TimeStepInfo choose_time_step(const World& w, const TimeStepSpec& spec);

}  // namespace dem2d
