// All parameters of one kind of contact (a material, a material pair, or a wall). Each field
// has a row in its law's group (contact/contact_param_groups.hpp: key, unit, range, mixing
// rule), gathered in contact/contact_param_table.hpp.
#pragma once
#include "contact/normal_linear.hpp"
#include "contact/rolling_params.hpp"
#include "contact/tangential_params.hpp"

namespace dem2d {

struct ContactParams {
  NormalParams normal;
  TangentialParams tangential;
  RollingParams rolling;
};

}  // namespace dem2d
