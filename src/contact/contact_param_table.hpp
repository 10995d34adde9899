// The contact parameters, one row per field of ContactParams: its key, unit, valid range and
// mixing rule. Everything that names, checks, stores or mixes a contact parameter reads this
// table: the scene reader and the stage keys (scene/scene_toml.cpp), the stage changes
// (world/build_world.cpp, apply_change), the checkpoint (run/checkpoint_columns.cpp), the
// sample recipe (sample/sample_file.cpp) and mix_contact below. The rows are the laws' own
// (contact/contact_param_groups.hpp: normal, tangential, rolling), gathered here in the order
// of docs/scenes.md's contact keys.
//
// Adding a parameter takes: a field in its law's params struct (normal_linear.hpp,
// tangential_params.hpp or rolling_params.hpp); a row in its group's *_param_rows.cpp (key,
// unit, range with its message, mixing rule), and a rule in the group's validate if the value
// is tied to another key of the group; its use in the law; and its row in docs/scenes.md's
// [[materials]] table, with the key at the same place in the documented order of
// contact_param_table.cpp (the table refuses a group row that order does not name). The
// reader, the stage changes, the checkpoint, the recipe and the mixing then follow.
#pragma once
#include "contact/contact_param_row.hpp"
#include "contact/contact_params.hpp"

#include <string>
#include <vector>

namespace dem2d {

// Every field of ContactParams once, in the order of docs/scenes.md's contact keys: the rows
// of normal_param_rows(), tangential_param_rows() and rolling_param_rows(), each group's in
// its own order.
const std::vector<ContactParamRow>& contact_param_table();
// The row of a key, or nullptr.
const ContactParamRow* find_contact_param(const std::string& key);
// The keys in table order.
const std::vector<std::string>& contact_param_keys();

// Throws InputError "<what>: <message>" at the first value outside its row's range (a default
// too: kn has no valid one) or the first broken rule of a group (contact_param_groups.hpp),
// in table order, then group order.
void validate_contact(const ContactParams& p, const std::string& what);

double mix_value(MixRule rule, double a, double b);
// The parameters of a contact between two materials without an [[interactions]] entry:
// each row's rule applied to the two values.
ContactParams mix_contact(const ContactParams& a, const ContactParams& b);

}  // namespace dem2d
