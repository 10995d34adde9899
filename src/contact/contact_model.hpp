// A contact model is a composition of three laws chosen once per run (miniMD style: the
// runtime choice becomes template arguments outside the loop, so an absent law costs nothing).
#pragma once
#include "contact/normal_linear.hpp"
#include "contact/rolling_none.hpp"
#include "contact/rolling_shifted_normal.hpp"
#include "contact/rolling_shifted_normal_literal.hpp"
#include "contact/rolling_viscous.hpp"
#include "contact/tangential_coulomb.hpp"
#include "contact/tangential_stick_slip.hpp"
#include "contact/tangential_visco_elastic.hpp"
#include "contact/tangential_visco_plastic.hpp"
#include <type_traits>

namespace dem2d {

// Frictionless contacts: no tangential force, no history.
struct TangentialNone {
  using History = NoHistory;
  template <class T> using HistoryT = NoHistory;
  static constexpr const char* name = "none";
  template <class T>
  static TangentialForceT<T> force(const TangentialParams&, const KinematicsT<T>&, History&, T) {
    return {};
  }
};

template <bool ClipNormal, class TangentialLaw, class RollingLaw>
struct ContactModel {
  using Normal = NormalLinear<ClipNormal>;
  using Tangential = TangentialLaw;
  using Rolling = RollingLaw;
  using History = typename TangentialLaw::History;
  template <class T> using HistoryT = typename TangentialLaw::template HistoryT<T>;
  template <class T> using RollHistoryT = typename RollingLaw::template HistoryT<T>;
  static constexpr bool has_history = !std::is_empty_v<History>;       // the tangential spring
  static constexpr bool has_roll_history = RollingLaw::has_history;   // the rolling spring
  static constexpr bool clip_normal = ClipNormal;
};

}  // namespace dem2d
