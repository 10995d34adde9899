// Basic types shared by every subsystem.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dem2d {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using index_t = std::int32_t;

constexpr double pi = 3.14159265358979323846;

// An error meant for a person: names what was wrong and what was expected (docs/scenes.md shows the messages).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that went unstable: the step, the grain and the likely cause.
struct InstabilityError : std::runtime_error {
  long long step;
  index_t grain;
  InstabilityError(const std::string& what, long long s, index_t g)
      : std::runtime_error(what), step(s), grain(g) {}
};

}  // namespace dem2d
