// No rolling resistance: the type exists so the step compiles every rolling term away.
#pragma once
#include "contact/contact_kinematics.hpp"
#include "contact/rolling_params.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct RollingNone {
  static constexpr bool active = false;
  static constexpr bool has_history = false;
  static constexpr bool same_lever = true;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "none";
  template <class T, class P>
  static RollingTorqueT<T> torque(const P&, const KinematicsT<T>&, T, NoHistory&) {
    return {};
  }
};

}  // namespace dem2d
