// Time step choice and the single-contact critical step of the engine's own scheme
// (world/step.hpp): a leapfrog whose dashpots, tangential springs and rolling dashpots use the
// velocity estimate of eq. 2.20, v_k = v_{k-1/2} + a_{k-1} dt/2. That estimate lags, so the
// limits are below the central-difference ones (2/w)(sqrt(1 + zeta^2) - zeta); each is
// derived in time_step.cpp and checked against the eigenvalues of the one-step amplification
// matrix in tests/unit/test_time_step_limits.cpp.
#pragma once
#include "world/world.hpp"
#include <string>

namespace dem2d {

struct TimeStepInfo {
  double dt = 0.0;
  double dt_critical = 0.0;  // smallest single-contact critical step of the scene, of the engine's scheme
  std::string limiting;      // which oscillator sets dt_critical, and the limit's formula
};

// Central difference on one oscillator of frequency w and damping ratio zeta: stable for
// dt < (2/w)(sqrt(1 + zeta^2) - zeta). Not the engine's scheme; kept as the textbook reference.
double critical_step_oscillator(double w, double zeta);

// The engine's scheme on x'' = -w^2 x - 2 zeta w v, the spring on the position and the
// dashpot on the eq. 2.20 velocity (the normal law): dt < (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta).
double scheme_limit_position_spring(double w, double zeta);
// A spring that accumulates the eq. 2.20 velocity, s_k = s_{k-1} + v_k dt, with a dashpot on
// the same velocity (the tangential and rolling springs):
// dt < (sqrt(2)/w)(sqrt(1 + 2 zeta^2) - sqrt(2) zeta).
double scheme_limit_accumulated_spring(double w, double zeta);
// A dashpot alone, v' = -gamma v, on the eq. 2.20 velocity (the rolling dashpot): dt < 1/gamma.
double scheme_limit_dashpot(double gamma);

// The scene's oscillators: normal disk-disk (m* = m/2 for the lightest grain with itself),
// normal disk-wall (m* = m), tangential disk-disk w^2 = 6 ks/m and disk-wall 3 ks/m with free
// rotation (verification/critical_time_step.cpp), plus the rolling spring or dashpot.
TimeStepInfo choose_time_step(const World& w, const TimeStepSpec& spec);

}  // namespace dem2d
