// No rolling resistance: the type exists so the step compiles the rolling pass away.
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"

namespace dem2d {

struct RollingNone {
  static constexpr bool active = false;
  static constexpr const char* name = "none";
  template <class T>
  static T torque(const RollingParams&, const KinematicsT<T>&, const RollingInputT<T>&) {
    return splat<T>(0.0);
  }
};

}  // namespace dem2d
