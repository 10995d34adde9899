#include "scene/scene_patch.hpp"

#include "contact/contact_param_table.hpp"
#include "core/types.hpp"
#include "scene/closest_key.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <mutex>

namespace dem2d {

namespace {

std::string join_words(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : ", ") + x;
  return s;
}

template <class E, std::size_t N>
std::vector<std::string> words_of(const KindName<E> (&names)[N]) {
  std::vector<std::string> w;
  for (const auto& n : names) w.push_back(n.name);
  return w;
}

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw InputError(fmt::format("--set '{}': {}", text, why));
}

std::string hint_for(const std::string& word, const std::vector<std::string>& valid) {
  const std::string c = closest_key(word, valid);
  return c.empty() ? "" : fmt::format(" (did you mean '{}'?)", c);
}

double parse_number(const SceneSetting& s, const std::string& expected) {
  const char* b = s.value.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (s.value.empty() || *e != '\0' || errno == ERANGE || !std::isfinite(v))
    bad(s.text, fmt::format("key '{}' = '{}': expected {}", s.key, s.value, expected));
  return v;
}

template <class E, std::size_t N>
int parse_kind(const SceneSetting& s, const KindName<E> (&names)[N]) {
  if (auto k = kind_of_name(names, s.value)) return static_cast<int>(*k);
  bad(s.text, fmt::format("key '{}' = '{}': expected one of {}{}", s.key, s.value, join_words(words_of(names)),
                          hint_for(s.value, words_of(names))));
}

const std::vector<std::string> top_forms = {"model", "materials", "walls", "time_step"};

// What a contact key expects, from its row of the table.
double parse_contact_value(const SceneSetting& s, const ContactParamRow& row) {
  const double v = parse_number(s, row.expected);
  if (!row.in_range(v)) bad(s.text, fmt::format("key '{}' = {}: expected {}", s.key, s.value, row.expected));
  return v;
}

template <class T>
bool assign(T& dst, T v) {
  const bool changed = !(dst == v);
  dst = v;
  return changed;
}

}  // namespace

SceneSetting parse_scene_setting(const std::string& text) {
  SceneSetting s;
  s.text = text;
  const auto eq = text.find('=');
  if (eq == std::string::npos) bad(text, "expected key=value, e.g. model.rolling=none or materials.sand.mu_k=0.45");
  auto trim = [](std::string x) {
    while (!x.empty() && (x.back() == ' ' || x.back() == '\t')) x.pop_back();
    while (!x.empty() && (x.front() == ' ' || x.front() == '\t')) x.erase(x.begin());
    return x;
  };
  s.key = trim(text.substr(0, eq));
  s.value = trim(text.substr(eq + 1));
  if (s.value.size() >= 2 && s.value.front() == '"' && s.value.back() == '"') s.value = s.value.substr(1, s.value.size() - 2);
  if (s.key.empty() || s.value.empty()) bad(text, "expected key=value with both sides given");
  s.target = parse_setting_target(s.key, fmt::format("--set '{}'", text));
  const auto& t = s.target;
  const auto& p = t.path;
  const std::string forms =
      "model.tangential, model.rolling, model.rolling_lever, model.clip_normal, materials.NAME.density, "
      "materials.NAME.<contact key>, walls.NAME.<contact key>, time_step.eps, time_step.dt (NAME may be *)";
  if (p[0] == "model") {  // model.<key>, exactly two parts
    const std::vector<std::string> keys = {"tangential", "rolling", "rolling_lever", "clip_normal"};
    if (p.size() != 2 || std::find(keys.begin(), keys.end(), p[1]) == keys.end())
      bad(text, fmt::format("key '{}': expected model.{}{}", s.key, join_words(keys),
                            p.size() == 2 ? hint_for(p[1], keys) : ""));
    if (p[1] == "tangential") s.kind = parse_kind(s, tangential_law_names);
    if (p[1] == "rolling") s.kind = parse_kind(s, rolling_law_names);
    if (p[1] == "rolling_lever") s.kind = parse_kind(s, rolling_lever_names);
    if (p[1] == "clip_normal") {
      if (s.value != "true" && s.value != "false")
        bad(text, fmt::format("key '{}' = '{}': expected true or false", s.key, s.value));
      s.kind = s.value == "true";
    }
    return s;
  }
  if (p[0] == "materials" || p[0] == "walls") {
    std::vector<std::string> keys = contact_param_keys();
    if (p[0] == "materials") keys.insert(keys.begin(), "density");
    if (p.size() != 3)
      bad(text, fmt::format("key '{}': expected {}.NAME.KEY (NAME a {} name or *), KEY one of {}", s.key, p[0],
                            p[0] == "materials" ? "material" : "wall", join_words(keys)));
    if (p[2] == "density") {
      if (p[0] != "materials") bad(text, fmt::format("key '{}': a wall has no density", s.key));
      s.number = parse_number(s, "a positive density in kg/m^3");
      if (!(s.number > 0)) bad(text, fmt::format("key '{}' = {}: expected a positive density in kg/m^3", s.key, s.value));
      return s;
    }
    const ContactParamRow* row = t.row;
    if (!row) bad(text, fmt::format("key '{}': no contact key '{}'; expected one of {}{}", s.key, p[2], join_words(keys),
                                    hint_for(p[2], keys)));
    s.number = parse_contact_value(s, *row);
    return s;
  }
  if (p[0] == "time_step") {
    if (p.size() != 2 || (p[1] != "eps" && p[1] != "dt"))
      bad(text, fmt::format("key '{}': expected time_step.eps or time_step.dt", s.key));
    s.number = parse_number(s, p[1] == "eps" ? "a number > 0 (dt = eps sqrt(m_min / kn))" : "a time step > 0 in s");
    if (!(s.number > 0)) bad(text, fmt::format("key '{}' = {}: expected a number > 0", s.key, s.value));
    return s;
  }
  bad(text, fmt::format("key '{}': not a key a scene built in code can take; expected one of {}{}", s.key, forms,
                        hint_for(p[0], top_forms)));
}

std::vector<SceneSettingUse> apply_scene_settings(Scene& sc, const std::vector<SceneSetting>& settings) {
  std::vector<SceneSettingUse> use;
  for (const auto& s : settings) {
    SceneSettingUse u;
    u.text = s.text;
    const SettingTarget& t = s.target;
    bool matched = false, changed = false, kept = false;
    auto own = [&](const std::string& key) {
      const bool o = std::find(sc.own_keys.begin(), sc.own_keys.end(), key) != sc.own_keys.end();
      kept = kept || o;
      return o;
    };
    switch (t.scope) {
      case SettingScope::model:
        matched = true;
        if (own("model." + t.field)) break;
        if (t.field == "tangential") changed = assign(sc.tangential, static_cast<TangentialLawKind>(s.kind));
        if (t.field == "rolling") changed = assign(sc.rolling, static_cast<RollingLawKind>(s.kind));
        if (t.field == "rolling_lever") changed = assign(sc.rolling_lever, static_cast<RollingLeverKind>(s.kind));
        if (t.field == "clip_normal") changed = assign(sc.clip_normal, s.kind != 0);
        break;
      case SettingScope::material:
        for (auto& m : sc.materials) {
          if (!t.names(m.name)) continue;
          matched = true;
          if (own("materials." + m.name + "." + t.field)) continue;
          if (t.field == "density") changed |= assign(m.density, s.number);
          else changed |= assign(t.row->ref(m.contact), s.number);
        }
        break;
      case SettingScope::wall:
        for (auto& w : sc.walls) {
          if (!t.names(w.name)) continue;
          matched = true;
          if (own("walls." + w.name + "." + t.field)) continue;
          changed |= assign(t.row->ref(w.contact), s.number);
        }
        break;
      case SettingScope::time_step:
        matched = true;
        if (own("time_step.eps") || own("time_step.dt")) break;
        // dt and eps exclude each other, as in a scene file: the one set wins.
        if (t.field == "eps") {
          changed = sc.time_step.dt != 0.0 || sc.time_step.eps != s.number;
          sc.time_step.dt = 0.0;
          sc.time_step.eps = s.number;
        } else {
          changed = assign(sc.time_step.dt, s.number);
        }
        break;
      default:
        break;  // parse_scene_setting lets no other scope through
    }
    u.matched = matched;
    u.changed = changed;
    u.kept = kept;
    use.push_back(u);
  }
  return use;
}

ScenePatch::ScenePatch(std::vector<SceneSetting> settings) : settings_(std::move(settings)) {
  for (const auto& s : settings_) use_.push_back({s.text, 0, 0, 0});
}

std::shared_ptr<const ScenePatch> ScenePatch::from_texts(const std::vector<std::string>& texts) {
  std::vector<SceneSetting> parsed;
  for (const auto& t : texts) parsed.push_back(parse_scene_setting(t));
  return std::make_shared<const ScenePatch>(std::move(parsed));
}

void ScenePatch::apply(Scene& s) const {
  if (settings_.empty()) return;
  const auto use = apply_scene_settings(s, settings_);
  std::lock_guard<std::mutex> lock(m_);
  for (std::size_t k = 0; k < use.size(); ++k) {
    use_[k].matched += use[k].matched;
    use_[k].changed += use[k].changed;
    use_[k].kept += use[k].kept;
  }
}

std::vector<SceneSettingUse> ScenePatch::usage() const {
  std::lock_guard<std::mutex> lock(m_);
  return use_;
}

void ScenePatch::reset_usage() const {
  std::lock_guard<std::mutex> lock(m_);
  for (auto& u : use_) u.matched = u.changed = u.kept = 0;
}

}  // namespace dem2d
