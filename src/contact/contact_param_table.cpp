#include "contact/contact_param_table.hpp"

#include "contact/contact_param_groups.hpp"
#include "core/types.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace dem2d {

namespace {

// The order of docs/scenes.md's contact keys, which the checkpoint columns, the recipe keys
// and every message that lists the keys have always had. It interleaves the groups (the
// stiffnesses kn, ks before the dampings nu_n, nu_s), so the table merges the groups' rows
// into it rather than laying them end to end.
constexpr const char* documented_order[] = {"kn",   "ks",   "nu_n",           "nu_s", "mu_s",
                                            "mu_k", "rolling_damping", "psi",  "rolling_stiffness"};

}  // namespace

const std::vector<ContactParamRow>& contact_param_table() {
  static const std::vector<ContactParamRow> table = [] {
    std::vector<ContactParamRow> all;
    for (const auto* g : {&normal_param_rows(), &tangential_param_rows(), &rolling_param_rows()})
      all.insert(all.end(), g->begin(), g->end());
    std::vector<ContactParamRow> t;
    for (const char* k : documented_order) {
      const auto it = std::find_if(all.begin(), all.end(), [&](const ContactParamRow& r) { return !std::strcmp(r.key, k); });
      if (it == all.end()) throw std::logic_error(fmt::format("contact parameter '{}' has no group row", k));
      t.push_back(*it);
    }
    if (t.size() != all.size())
      throw std::logic_error("a group's contact parameter row is missing from the documented order");
    return t;
  }();
  return table;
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

void validate_contact(const ContactParams& p, const std::string& what) {
  for (const auto& r : contact_param_table())
    if (!r.in_range(r.get(p))) throw InputError(fmt::format("{}: {} = {}: expected {}", what, r.key, r.get(p), r.expected));
  for (const std::string& problem : {validate(p.normal), validate(p.tangential), validate(p.rolling)})
    if (!problem.empty()) throw InputError(what + ": " + problem);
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
