// What a dotted setting key names, read once: `materials.sand.mu_s` is {material, "sand",
// "mu_s", its contact row}. The one interpreter of a key's shape for every way a value is set
// from outside a scene's own table: `dem2d run --set` (the TOML override), a stage's `set`
// (checked by the scene reader, applied by world/build_world.cpp at the stage's start), and
// the settings a reading or `audit --set` applies to scenes built in code
// (scene/scene_patch.hpp). It knows the shape only: whether the material or wall exists, and
// whether the value is in range, is for the caller, which has the scene and says which use
// it is in its message.
#pragma once
#include "contact/contact_param_table.hpp"

#include <string>
#include <vector>

namespace dem2d {

enum class SettingScope {
  model,      // model.<key>: the laws
  material,   // materials.<name>.<key>
  wall,       // walls.<name>.<key>, <key> possibly dotted (servo.alpha)
  group,      // groups.<name>.<key>
  time_step,  // time_step.<key>
  gravity,    // gravity
  other       // any other path of the scene file (output.file, stages[0].duration, ...)
};

struct SettingTarget {
  std::string key;                       // as given, trimmed
  std::vector<std::string> path;         // the key split at the dots ("list[3]" stays one part)
  SettingScope scope = SettingScope::other;
  std::string name;                      // materials / walls / groups: the entry's name, or *
  std::string field;                     // what follows the name (or the scope word): "mu_s", "servo.alpha"
  const ContactParamRow* row = nullptr;  // field is a contact parameter: its row
  bool is_every() const { return name == "*"; }
  bool names(const std::string& entry) const { return name == "*" || name == entry; }
};

// Splits and classifies. Throws InputError only for a key with an empty part ("a..b", "");
// `what` names the use in that message ("--set 'x=1'", "stage 'shear' set").
SettingTarget parse_setting_target(const std::string& key, const std::string& what);

}  // namespace dem2d
