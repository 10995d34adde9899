// The contact parameters, one row per field of ContactParams: its key, unit, valid range and
// mixing rule. Everything that names, checks, stores or mixes a contact parameter reads this
// table: the scene reader and the stage keys (scene/scene_toml.cpp), the stage changes
// (world/build_world.cpp, apply_change), the checkpoint (run/checkpoint_columns.cpp), the
// sample recipe (sample/sample_file.cpp) and mix_contact below. A new parameter is a field
// in its law's struct, a row in contact_param_table.cpp and a line in docs/scenes.md.
#pragma once
#include "contact/contact_params.hpp"
#include <string>
#include <vector>

namespace dem2d {

// The law that reads a parameter.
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

// Every field of ContactParams once, in the order of docs/scenes.md's contact keys.
const std::vector<ContactParamRow>& contact_param_table();
// The row of a key, or nullptr.
const ContactParamRow* find_contact_param(const std::string& key);
// The keys in table order.
const std::vector<std::string>& contact_param_keys();

double mix_value(MixRule rule, double a, double b);
// The parameters of a contact between two materials without an [[interactions]] entry:
// each row's rule applied to the two values.
ContactParams mix_contact(const ContactParams& a, const ContactParams& b);

}  // namespace dem2d
