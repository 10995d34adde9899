// The tangential laws' rows (thesis Tables 3.1-3.3) and the rule between their two friction
// coefficients.
#include "contact/contact_param_groups.hpp"

#include <fmt/format.h>

namespace dem2d {

const std::vector<ContactParamRow>& tangential_param_rows() {
  using P = ContactParams;
  static const std::vector<ContactParamRow> rows = {
      // tangential spring, thesis eq. 2.9, 3.7
      {"ks", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.ks; }, "N/m per m", 0.0, false,
       "a tangential stiffness ks >= 0 in N/m per m", MixRule::arithmetic_mean},
      // tangential dashpot, thesis eq. 3.5
      {"nu_s", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.nu_s; }, "kg/s per m", 0.0, false,
       "a tangential damping nu_s >= 0 in kg/s per m", MixRule::arithmetic_mean},
      // Coulomb threshold; stick-slip's upper bound, thesis eq. 3.8
      {"mu_s", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.mu_s; }, "-", 0.0, false,
       "a static friction coefficient mu_s >= 0", MixRule::arithmetic_mean},
      // stick-slip's drop to (2 mu_k - mu_s) Fn, thesis eq. 3.8; mu_k <= mu_s is validate's rule
      {"mu_k", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.mu_k; }, "-", 0.0, false,
       "a kinetic friction coefficient mu_k >= 0", MixRule::arithmetic_mean},
  };
  return rows;
}

// Stick-slip holds up to mu_s Fn and drops to (2 mu_k - mu_s) Fn once it slips (thesis eq.
// 3.8): with mu_k above mu_s the contact would hold more after slipping than before. nan
// compares false here; the rows' ranges refuse it first.
std::string validate(const TangentialParams& p) {
  if (p.mu_k > p.mu_s)
    return fmt::format("mu_k = {} > mu_s = {}: the kinetic friction coefficient must not exceed the static one",
                       p.mu_k, p.mu_s);
  return "";
}

}  // namespace dem2d
