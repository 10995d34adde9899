// The normal linear spring + dashpot's rows (thesis eq. 2.5, 3.3) and its rules.
#include "contact/contact_param_groups.hpp"

namespace dem2d {

const std::vector<ContactParamRow>& normal_param_rows() {
  using P = ContactParams;
  static const std::vector<ContactParamRow> rows = {
      // linear spring + dashpot, thesis eq. 2.5, 3.3
      {"kn", ContactLaw::normal, [](P& p) -> double& { return p.normal.kn; }, "N/m per m", 0.0, true,
       "a positive normal stiffness kn in N/m per m", MixRule::arithmetic_mean},
      {"nu_n", ContactLaw::normal, [](P& p) -> double& { return p.normal.nu_n; }, "kg/s per m", 0.0, false,
       "a normal damping nu_n >= 0 in kg/s per m", MixRule::arithmetic_mean},
  };
  return rows;
}

// No rule between kn and nu_n: eq. 3.3 takes any damping >= 0 over a stiffness > 0, and each
// range is its row's.
std::string validate(const NormalParams&) { return ""; }

}  // namespace dem2d
