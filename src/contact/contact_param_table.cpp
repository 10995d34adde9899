#include "contact/contact_param_table.hpp"

namespace dem2d {

const std::vector<ContactParamRow>& contact_param_table() {
  using P = ContactParams;
  static const std::vector<ContactParamRow> rows = {
      // linear spring + dashpot, thesis eq. 2.5, 3.3
      {"kn", ContactLaw::normal, [](P& p) -> double& { return p.normal.kn; }, "N/m per m", 0.0, true,
       "a positive normal stiffness kn in N/m per m", MixRule::arithmetic_mean},
      // tangential spring, thesis eq. 2.9, 3.7
      {"ks", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.ks; }, "N/m per m", 0.0, false,
       "a tangential stiffness ks >= 0 in N/m per m", MixRule::arithmetic_mean},
      {"nu_n", ContactLaw::normal, [](P& p) -> double& { return p.normal.nu_n; }, "kg/s per m", 0.0, false,
       "a normal damping nu_n >= 0 in kg/s per m", MixRule::arithmetic_mean},
      // tangential dashpot, thesis eq. 3.5
      {"nu_s", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.nu_s; }, "kg/s per m", 0.0, false,
       "a tangential damping nu_s >= 0 in kg/s per m", MixRule::arithmetic_mean},
      // Coulomb threshold; stick-slip's upper bound, thesis eq. 3.8
      {"mu_s", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.mu_s; }, "-", 0.0, false,
       "a static friction coefficient mu_s >= 0", MixRule::arithmetic_mean},
      // stick-slip's drop to (2 mu_k - mu_s) Fn, thesis eq. 3.8; mu_k <= mu_s is checked apart
      {"mu_k", ContactLaw::tangential, [](P& p) -> double& { return p.tangential.mu_k; }, "-", 0.0, false,
       "a kinetic friction coefficient mu_k >= 0", MixRule::arithmetic_mean},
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

const ContactParamRow* find_contact_param(const std::string& key) {
  for (const auto& r : contact_param_table())
    if (key == r.key) return &r;
  return nullptr;
}

const std::vector<std::string>& contact_param_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& r : contact_param_table()) k.push_back(r.key);
    return k;
  }();
  return keys;
}

double mix_value(MixRule rule, double a, double b) {
  switch (rule) {
    case MixRule::arithmetic_mean: return 0.5 * (a + b);
  }
  return 0.5 * (a + b);
}

ContactParams mix_contact(const ContactParams& a, const ContactParams& b) {
  ContactParams m;
  for (const auto& r : contact_param_table()) r.ref(m) = mix_value(r.mix, r.get(a), r.get(b));
  return m;
}

}  // namespace dem2d
