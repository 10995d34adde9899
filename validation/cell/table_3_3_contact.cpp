// The Table 3.3 contacts of grains and walls (table_3_3_contact.hpp).
#include "validation/cell/table_3_3_contact.hpp"

namespace dem2d::cell {

ContactParams table_3_3_contact() {
  ContactParams c;
  c.normal = {1.2e7, 41.38};               // Table 3.3: kn [N/m/m], nu_n [kg/s/m]
  c.tangential = {9.6e6, 33.10, 0.5, 0.4};  // Table 3.3: ks, nu_s, mu_s, mu_k
  c.rolling = {0.0, 0.5, 1.0};              // thesis eq. 4.6: psi = 0.5; k_r = ks r_eff^2
  return c;
}

ContactParams smooth_wall_contact() {
  ContactParams c = table_3_3_contact();
  c.tangential.mu_s = c.tangential.mu_k = 0.0;
  c.rolling.psi = 0.0;
  return c;
}

}  // namespace dem2d::cell
