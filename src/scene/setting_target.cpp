#include "scene/setting_target.hpp"

#include "core/types.hpp"
#include "scene/scene.hpp"

#include <fmt/format.h>

namespace dem2d {

SettingTarget parse_setting_target(const std::string& key, const std::string& what) {
  SettingTarget t;
  t.key = key;
  if (key.empty()) throw InputError(fmt::format("{}: the key is empty", what));
  for (std::size_t b = 0;;) {
    const auto d = key.find('.', b);
    t.path.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (d == std::string::npos) break;
    b = d + 1;
  }
  for (const auto& part : t.path)
    if (part.empty()) throw InputError(fmt::format("{}: key '{}' has an empty part between dots", what, key));
  const auto& p = t.path;
  auto rest_from = [&](std::size_t k) {
    std::string f;
    for (std::size_t i = k; i < p.size(); ++i) f += (f.empty() ? "" : ".") + p[i];
    return f;
  };
  if (p[0] == "model" && p.size() >= 2) {
    t.scope = SettingScope::model;
    t.field = rest_from(1);
  } else if (p[0] == "time_step" && p.size() >= 2) {
    t.scope = SettingScope::time_step;
    t.field = rest_from(1);
  } else if (p[0] == "gravity" && p.size() == 1) {
    t.scope = SettingScope::gravity;
  } else if ((p[0] == "materials" || p[0] == "walls" || p[0] == "groups") && p.size() >= 3) {
    t.scope = p[0] == "materials" ? SettingScope::material : p[0] == "walls" ? SettingScope::wall : SettingScope::group;
    t.name = p[1];
    t.field = rest_from(2);
    if (t.scope != SettingScope::group) t.row = find_contact_param(t.field);
  }
  return t;
}

SettingChange::SettingChange(const std::string& key, std::vector<double> v, bool r)
    : target(parse_setting_target(key, "stage setting '" + key + "'")), values(std::move(v)), ramp(r) {}

}  // namespace dem2d
