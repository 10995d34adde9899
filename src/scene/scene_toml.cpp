// Scene file reader: TOML (toml++) -> dem2d::Scene: the overrides, the parts of the file in
// their order and the flat parameters (parse_scene), and the file itself (load_scene).
//
// docs/scenes.md is the reference for every key; the reader (scene_toml*.cpp, with
// toml_table.hpp, scene_override.cpp and flat_parameters.cpp) must stay in step with it. The
// reading is strict on purpose: an unknown key is an error (with the closest valid key), since
// a silently ignored typo in a verification scene would give a wrong result that looks right.
#include "scene/scene_toml.hpp"

#include "scene/flat_parameters.hpp"
#include "scene/scene_override.hpp"
#include "scene/scene_reader.hpp"

#include <toml++/toml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dem2d {

using namespace scene_detail;

Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  Ctx c;
  c.source = source_name;
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view{source_name});
  } catch (const toml::parse_error& e) {
    throw InputError(source_name + ": TOML syntax error at line " + std::to_string(e.source().begin.line) +
                     ", column " + std::to_string(e.source().begin.column) + ": " +
                     std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(root, o, c);
  reject_non_finite(root, "", c);

  Scene s;
  s.source_file = source_name;
  Reader r{c, s, root};
  r.read_top();
  r.read_model();
  r.read_materials();
  r.read_interactions();
  r.read_groups();
  r.read_grains();
  r.read_bonds();
  r.read_walls();
  r.read_neighbour();
  r.read_time_step();
  r.read_output();
  r.read_stages();
  r.read_probes();
  // Stages may set gravity; the scene's starting gravity stays the top-level key (or zero).
  flatten(root, "", s.flat_parameters, true);
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("cannot open scene file '" + path + "': no such file");
  if (fs::is_directory(path, ec)) throw InputError("cannot open scene file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open scene file '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path, overrides);
}

}  // namespace dem2d
