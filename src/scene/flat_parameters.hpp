// Scene::flat_parameters: every leaf of the scene's TOML tree (overrides applied) as text, by its
// dotted path. Private to the scene reader.
#pragma once
#include "scene/toml_table.hpp"

#include <map>
#include <string>

namespace dem2d::scene_detail {

// Adds the leaves under n to out; elements of the named arrays (at the root) by name, other
// arrays of tables by index.
void flatten(const toml::node& n, const std::string& path, std::map<std::string, std::string>& out,
             bool root_level);

}  // namespace dem2d::scene_detail
