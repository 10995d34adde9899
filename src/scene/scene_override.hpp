// The --set overrides of a scene file ("dotted.key=value"), applied to the TOML tree before it
// is read, and the refusal of nan and inf anywhere in it. Private to the scene reader.
#pragma once
#include "scene/toml_table.hpp"

#include <string>

namespace dem2d::scene_detail {

// Marks n and everything under it as put there by the override `text` (where() then names it).
void register_origin(Ctx& c, const toml::node& n, const std::string& text);

// TOML allows nan and inf; no scene key has a use for them, and each would pass a range
// check written as a comparison (nan < 0 is false), so they are refused by key path here.
void reject_non_finite(const toml::node& n, const std::string& path, const Ctx& c);

// Applies one override "key=value" to root (the value read as TOML; a bare word that is not
// TOML is a string); elements of the named arrays are found by name, list[3] by index.
void apply_override(toml::table& root, const std::string& text, Ctx& c);

}  // namespace dem2d::scene_detail
