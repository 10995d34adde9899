// The rolling-resistance laws' rows (thesis eq. 2.17, 4.6) and their rules.
#include "contact/contact_param_groups.hpp"

namespace dem2d {

const std::vector<ContactParamRow>& rolling_param_rows() {
  using P = ContactParams;
  static const std::vector<ContactParamRow> rows = {
      // D_r of the viscous rolling law, thesis eq. 2.17
      {"rolling_damping", ContactLaw::rolling, [](P& p) -> double& { return p.rolling.damping; }, "N m s per m",
       0.0, false, "a rolling damping >= 0 in N m s per m", MixRule::arithmetic_mean},
      // shift coefficient of the shifted-normal law, thesis eq. 4.6
      {"psi", ContactLaw::rolling, [](P& p) -> double& { return p.rolling.psi; }, "-", 0.0, false,
       "a rolling shift coefficient psi >= 0", MixRule::arithmetic_mean},
      // k_r = rolling_stiffness ks r_eff^2 (Iwashita and Oda 1998, contact/rolling_shifted_normal.hpp)
      {"rolling_stiffness", ContactLaw::rolling, [](P& p) -> double& { return p.rolling.stiffness; }, "-", 0.0,
       true, "a positive rolling stiffness factor (k_r = factor * ks * r_eff^2)", MixRule::arithmetic_mean},
  };
  return rows;
}

// No rule within the group: each law reads one of its keys. The shifted-normal law's need of
// a spring (psi > 0 with ks * rolling_stiffness > 0) spans the tangential group and holds only
// for that law, so world/build_world.cpp checks it once the law is known.
std::string validate(const RollingParams&) { return ""; }

}  // namespace dem2d
