// Intervals of simulated time as step counts. A count goes through llround, which gives
// LLONG_MIN for anything beyond 2^63 or not finite (a stage of 1e300 s would run no step,
// an output interval of inf would write every step), so every interval is checked first.
// The limit is 2^53 steps: beyond it t = step * dt no longer tells neighbouring steps apart.
#pragma once
#include "core/types.hpp"
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace dem2d {

constexpr double kMaxSteps = 9007199254740992.0;  // 2^53

// Steps in `interval` seconds of dt, at least `at_least`. `key` names the scene key in the message.
inline long long steps_of(double interval, double dt, const std::string& key, long long at_least = 1) {
  if (!std::isfinite(interval))
    throw InputError(fmt::format("{} = {}: expected a finite time in seconds", key, interval));
  const double n = interval / dt;
  if (!(n <= kMaxSteps))
    throw InputError(fmt::format("{} = {:.6g} s is {:.3g} steps of dt = {:.4g} s; at most 2^53 = {:.4g} steps can be "
                                 "counted (a shorter interval, or a larger dt: check kn, density and eps, which set dt)",
                                 key, interval, n, dt, kMaxSteps));
  const long long k = std::llround(n);
  return k < at_least ? at_least : k;
}

}  // namespace dem2d
