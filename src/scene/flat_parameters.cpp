// Scene::flat_parameters (flat_parameters.hpp): every leaf of the scene's TOML tree as text.
#include "scene/flat_parameters.hpp"

#include <algorithm>
#include <string>

namespace dem2d::scene_detail {

void flatten(const toml::node& n, const std::string& path, std::map<std::string, std::string>& out,
             bool root_level) {
  if (auto t = n.as_table()) {
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      const bool named = root_level && std::find(named_arrays.begin(), named_arrays.end(), key) != named_arrays.end();
      const std::string p = path.empty() ? key : path + "." + key;
      const toml::array* a = v.as_array();
      if (a && !a->empty() && a->is_array_of_tables()) {
        for (std::size_t i = 0; i < a->size(); ++i)
          flatten((*a)[i], element_path(p, *(*a)[i].as_table(), i, named), out, false);
      } else {
        flatten(v, p, out, false);
      }
    }
    return;
  }
  out[path] = show(n, false);
}

}  // namespace dem2d::scene_detail
