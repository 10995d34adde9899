// Changes applied to scenes built in code (the verification cases, the studies' tests, the
// sample preparation), where no TOML text exists for `--set` to act on: `dem2d audit --set
// model.rolling=none` reruns every case and study with the change. A patch is parsed and
// checked once (a bad key or value is an InputError naming the key, the value and what was
// expected), and travels with the options of what runs (a ScenePatch below): a Simulation
// given one applies it to its scene before building the world (run/simulation.cpp). There is
// no process-wide patch.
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
#include "scene/setting_target.hpp"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace dem2d {

struct SceneSetting {
  std::string text;          // as given: "materials.sand.mu_k=0.45"
  std::string key, value;    // "materials.sand.mu_k", "0.45"
  SettingTarget target;      // what the key names (scene/setting_target.hpp)
  double number = 0;         // numeric keys
  int kind = 0;              // enumerations and booleans: the enum's value (or 0 / 1)
};

// Parses and checks "key=value"; throws InputError naming the key, the value and the
// expected form.
SceneSetting parse_scene_setting(const std::string& text);

// How often a setting found its target and how often it changed a value, over the scenes
// it was applied to (ScenePatch::usage).
struct SceneSettingUse {
  std::string text;
  long matched = 0;  // scenes with the material / wall named (always, for model.* and time_step.*)
  long changed = 0;  // scenes in which a value differed before the setting
  long kept = 0;     // scenes that kept their own value of the key (Scene::own_keys)
};

// Applies the settings to one scene, in order; returns, per setting, whether it matched and
// whether it changed a value.
std::vector<SceneSettingUse> apply_scene_settings(Scene& s, const std::vector<SceneSetting>& settings);

// The settings a run applies to every scene it builds, parsed once and shared (by pointer) by
// everything the run builds: RunOptions::patch for a Simulation, the study's and the
// verification's options above it. It counts, over the scenes it was applied to, how often
// each setting found its target (the audit reports it); the counts are safe to update from
// several threads at once. No patch (a null pointer) costs nothing.
class ScenePatch {
 public:
  explicit ScenePatch(std::vector<SceneSetting> settings);
  // Parses each "key=value" (parse_scene_setting).
  static std::shared_ptr<const ScenePatch> from_texts(const std::vector<std::string>& texts);
  const std::vector<SceneSetting>& settings() const { return settings_; }
  // Applies the settings to s in order and adds to the counts.
  void apply(Scene& s) const;
  std::vector<SceneSettingUse> usage() const;
  void reset_usage() const;

 private:
  std::vector<SceneSetting> settings_;
  mutable std::mutex m_;
  mutable std::vector<SceneSettingUse> use_;
};

using ScenePatchPtr = std::shared_ptr<const ScenePatch>;

}  // namespace dem2d
