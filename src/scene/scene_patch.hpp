// Changes applied to scenes built in code (the verification cases, the studies' tests, the
// sample preparation), where no TOML text exists for `--set` to act on: `dem2d audit --set
// model.rolling=none` reruns every case and study with the change. A patch is parsed and
// checked once (a bad key or value is an InputError naming the key, the value and what was
// expected), then installed for a scope: every Simulation built while a ScenePatchScope lives
// applies it to its scene before building the world (run/simulation.cpp). Outside a scope
// nothing is applied, and a scene pays nothing for it.
//
// Keys (the words of docs/scenes.md; NAME may be * for every material or wall):
//   model.tangential, model.rolling, model.rolling_lever, model.clip_normal
//   materials.NAME.density, materials.NAME.<contact key>   (kn, ks, mu_s, mu_k, psi, ...)
//   walls.NAME.<contact key>
//   time_step.eps, time_step.dt
// The patch sets the scene's starting values; a stage that sets the same key later (a
// stage's `set`) still sets its own value when it starts. A key the scene lists in its
// own_keys (a study's deliberate variation) keeps the scene's value: the order is the thesis's
// parameters, then the patch, then the study's own variations (docs/running.md).
#pragma once
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace dem2d {

struct SceneSetting {
  std::string text;          // as given: "materials.sand.mu_k=0.45"
  std::string key, value;    // "materials.sand.mu_k", "0.45"
  std::vector<std::string> path;  // key split at the dots
  double number = 0;         // numeric keys
  int kind = 0;              // enumerations and booleans: the enum's value (or 0 / 1)
};

// Parses and checks "key=value"; throws InputError naming the key, the value and the
// expected form.
SceneSetting parse_scene_setting(const std::string& text);

// How often a setting found its target and how often it changed a value, over the scenes
// built while it was installed (ScenePatchScope::usage).
struct SceneSettingUse {
  std::string text;
  long matched = 0;  // scenes with the material / wall named (always, for model.* and time_step.*)
  long changed = 0;  // scenes in which a value differed before the setting
  long kept = 0;     // scenes that kept their own value of the key (Scene::own_keys)
};

// Applies the settings to one scene, in order; returns, per setting, whether it matched and
// whether it changed a value.
std::vector<SceneSettingUse> apply_scene_settings(Scene& s, const std::vector<SceneSetting>& settings);

// Installs settings for every Simulation built until the scope ends (one scope at a time;
// the counts are shared by every thread).
class ScenePatchScope {
 public:
  explicit ScenePatchScope(std::vector<SceneSetting> settings);
  ~ScenePatchScope();
  ScenePatchScope(const ScenePatchScope&) = delete;
  ScenePatchScope& operator=(const ScenePatchScope&) = delete;
  // The counts since the scope began or since the last reset.
  static std::vector<SceneSettingUse> usage();
  static void reset_usage();
};

// Called by Simulation's constructor: the installed settings applied to s (nothing outside a
// scope).
void apply_installed_scene_patch(Scene& s);

}  // namespace dem2d
