// One contact parameter as everything that names, checks, stores or mixes it sees it: its key,
// the law that reads it, its field, unit, valid range and mixing rule. Each law's group
// declares its own rows (contact/contact_param_groups.hpp); contact/contact_param_table.hpp
// gathers them into the one table.
#pragma once
#include "contact/contact_params.hpp"

namespace dem2d {

// The law that reads a parameter: the group that owns its row.
enum class ContactLaw { normal, tangential, rolling };

// How two materials' values give the value of their mixed contact (docs/scenes.md,
// [[interactions]]; docs/model.md, "Materials").
enum class MixRule { arithmetic_mean };

struct ContactParamRow {
  const char* key;   // the scene key; also the checkpoint column and the recipe key
  ContactLaw law;
  double& (*field)(ContactParams&);
  const char* unit;  // as docs/scenes.md writes it; "-" when dimensionless
  double lower;      // valid: value > lower (lower_open) or value >= lower
  bool lower_open;
  const char* expected;  // what a range message says was expected
  MixRule mix;

  double& ref(ContactParams& p) const { return field(p); }
  // field() only reads here, so casting away const is safe.
  double get(const ContactParams& p) const { return field(const_cast<ContactParams&>(p)); }
  bool in_range(double v) const { return lower_open ? v > lower : v >= lower; }  // false for nan
};

}  // namespace dem2d
