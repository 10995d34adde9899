// Scene files: TOML text -> dem2d::Scene, with command-line overrides and validation.
// docs/scenes.md documents every key (unit, default, meaning). Errors are InputError with
// messages for people: the file, the key path, the value read and what was expected, plus
// the line of the file (or the --set override) the value came from.
#pragma once
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace dem2d {

// Reads the TOML file, applies overrides "dotted.key=value" (the value is parsed as a TOML
// value: 0.5, "text", [1, 2], true; a bare word that is not TOML is taken as a string),
// validates, and returns the scene. Throws InputError.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text already in memory; `source_name` is used in messages.
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

// The paths a stage's `set` table may change in `scene` (names filled in), e.g.
// "materials.sand.mu_s", "walls.top.servo.target_stress", "gravity". Exposed so that the
// command line can list them.
std::vector<std::string> settable_keys(const Scene& scene);

// Parses the names used in the file for the enumerations (the same words as docs/scenes.md).
// Throw InputError on an unknown word, naming the closest valid one. The laws' to_string is
// in contact/law_kinds.hpp.
TangentialLawKind tangential_law_from_name(const std::string& name);
RollingLawKind rolling_law_from_name(const std::string& name);
std::string to_string(NeighbourKind k);
std::string to_string(WallMotionKind k);
std::string to_string(ProbeKind k);

}  // namespace dem2d
