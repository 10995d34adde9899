// The verification cases in report order. Each lives in its own file, named law_case, and
// defines `Case case_<name>()`.
#include "verification/case.hpp"

namespace dem2d::verify {

Case case_normal_rest_on_plane() __attribute__((weak));
Case case_normal_collision_restitution() __attribute__((weak));
Case case_tangential_stick_slip_driven() __attribute__((weak));
Case case_tangential_laws_tray() __attribute__((weak));
Case case_tangential_incline_onset() __attribute__((weak));
Case case_rolling_incline() __attribute__((weak));
Case case_three_grain_k0() __attribute__((weak));
Case case_conservation() __attribute__((weak));
Case case_critical_time_step() __attribute__((weak));
Case case_bond_two_grain_oscillation() __attribute__((weak));
Case case_bond_chain_cantilever() __attribute__((weak));
Case case_bond_chain_floor_load() __attribute__((weak));

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> v;
    for (auto* f : {case_normal_rest_on_plane, case_normal_collision_restitution, case_tangential_stick_slip_driven,
                    case_tangential_laws_tray, case_tangential_incline_onset, case_rolling_incline,
                    case_three_grain_k0, case_conservation, case_critical_time_step, case_bond_two_grain_oscillation,
                    case_bond_chain_cantilever, case_bond_chain_floor_load})
      if (f) v.push_back(f());
    return v;
  }();
  return cases;
}

const Case* find_case(const std::string& name) {
  for (const auto& c : all_cases()) if (c.name == name) return &c;
  return nullptr;
}

}  // namespace dem2d::verify
