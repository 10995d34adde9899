// Each law's parameter group owns its coefficients: their rows of the contact parameter table
// (key, unit, range, mixing rule) and the rules that tie two of its keys together, so a law's
// parameters are read, checked and mixed where the law's struct is defined. A rule returns ""
// when the values hold, else a message that names the keys, their values and what was
// expected; contact/contact_param_table.hpp's validate_contact runs them all. The range of one
// key is its row's, not a rule.
#pragma once
#include "contact/contact_param_row.hpp"

#include <string>
#include <vector>

namespace dem2d {

// Normal linear spring + dashpot (contact/normal_linear.hpp, thesis eq. 2.5, 3.3): kn, nu_n.
const std::vector<ContactParamRow>& normal_param_rows();
std::string validate(const NormalParams& p);

// The tangential laws (contact/tangential_params.hpp, thesis Tables 3.1-3.3): ks, nu_s, mu_s,
// mu_k.
const std::vector<ContactParamRow>& tangential_param_rows();
std::string validate(const TangentialParams& p);

// Rolling resistance (contact/rolling_params.hpp, thesis eq. 2.17, 4.6): rolling_damping,
// psi, rolling_stiffness.
const std::vector<ContactParamRow>& rolling_param_rows();
std::string validate(const RollingParams& p);

}  // namespace dem2d
