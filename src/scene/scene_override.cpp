// The --set overrides of a scene file (scene_override.hpp): "dotted.key=value" applied to the
// TOML tree before it is read, and the refusal of nan and inf.
#include "scene/scene_override.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace dem2d::scene_detail {

// ---------------------------------------------------------------------------------------
// Overrides: "dotted.key=value" applied to the TOML tree before it is read.

void register_origin(Ctx& c, const toml::node& n, const std::string& text) {
  c.origin[&n] = text;
  if (auto t = n.as_table())
    for (auto&& [k, v] : *t) register_origin(c, v, text);
  if (auto a = n.as_array())
    for (auto& e : *a) register_origin(c, e, text);
}

void reject_non_finite(const toml::node& n, const std::string& path, const Ctx& c) {
  if (auto f = n.as_floating_point()) {
    if (!std::isfinite(f->get()))
      fail(c, &n, "key '" + path + "' = " + show(n) + ": expected a finite number (nan and inf are not allowed)");
    return;
  }
  if (auto t = n.as_table())
    for (auto&& [k, v] : *t) reject_non_finite(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), c);
  if (auto a = n.as_array())
    for (std::size_t i = 0; i < a->size(); ++i) reject_non_finite((*a)[i], path + "[" + std::to_string(i) + "]", c);
}

void apply_override(toml::table& root, const std::string& text, Ctx& c) {
  auto oops = [&](const std::string& why) -> void {
    throw InputError(c.source + ": override '" + text + "': " + why);
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) oops("expected key=value, e.g. materials.sand.mu_s=0.4");
  const std::string key = trim(text.substr(0, eq)), val = trim(text.substr(eq + 1));
  if (key.empty()) oops("expected key=value, the key is empty");
  if (val.empty()) oops("expected key=value, the value is empty");

  // The value as TOML (0.5, "text", [1, 2], true); a bare word that is not TOML is a string.
  toml::table vt;
  try {
    vt = toml::parse("v = " + val + "\n", std::string_view{"--set"});
  } catch (const toml::parse_error&) {
    vt = toml::table{};
    vt.insert("v", val);
  }
  toml::node& value = *vt.get("v");

  // the key's parts, split by the one interpreter of setting keys (scene/setting_target.hpp)
  const std::vector<std::string> seg = parse_setting_target(key, c.source + ": override '" + text + "'").path;

  toml::table* cur = &root;
  std::string walked;
  auto step_name = [&](const std::string& part) { walked += (walked.empty() ? "" : ".") + part; };
  for (std::size_t i = 0; i < seg.size(); ++i) {
    std::string part = seg[i];
    // "list[3]" -> "list" and element 3.
    std::optional<std::size_t> idx;
    if (const auto lb = part.find('['); lb != std::string::npos) {
      if (part.back() != ']' || lb == 0) oops("bad index in '" + part + "', expected name[index]");
      const std::string num = part.substr(lb + 1, part.size() - lb - 2);
      char* end = nullptr;
      const long long v = std::strtoll(num.c_str(), &end, 10);
      if (num.empty() || *end != '\0' || v < 0) oops("bad index in '" + part + "', expected name[index]");
      idx = static_cast<std::size_t>(v);
      part = part.substr(0, lb);
    }
    const bool last = i + 1 == seg.size();
    // A stage's set table: the rest of the path is one (dotted) key.
    const bool in_set = i >= 2 && seg[i - 1] == "set" &&
                        ((i == 3 && seg[0] == "stages") || (i == 2 && seg[0].compare(0, 7, "stages[") == 0));
    if (in_set) {
      std::string rest = seg[i];
      for (std::size_t k = i + 1; k < seg.size(); ++k) rest += "." + seg[k];
      auto [it, ins] = cur->insert_or_assign(rest, std::move(value));
      (void)ins;
      register_origin(c, it->second, text);
      return;
    }
    if (last && !idx) {
      if (cur == &root && std::find(named_arrays.begin(), named_arrays.end(), part) != named_arrays.end())
        oops("cannot replace all '" + part + "' at once; set one field, e.g. " + part + ".<name>.<key>=...");
      auto [it, ins] = cur->insert_or_assign(part, std::move(value));
      (void)ins;
      register_origin(c, it->second, text);
      // dt and eps exclude each other: the one given on the command line wins.
      if (walked == "time_step" && (part == "dt" || part == "eps")) cur->erase(part == "dt" ? "eps" : "dt");
      return;
    }
    toml::node* n = cur->get(part);
    step_name(seg[i]);
    if (idx) {
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) oops("'" + part + "' is not an array in the scene");
      if (*idx >= arr->size())
        oops("index " + std::to_string(*idx) + " is past the end of '" + part + "' (" +
             std::to_string(arr->size()) + " elements)");
      if (last) {
        auto it = arr->replace(arr->cbegin() + static_cast<std::ptrdiff_t>(*idx), std::move(value));
        register_origin(c, *it, text);
        return;
      }
      cur = (*arr)[*idx].as_table();
      if (!cur) oops("'" + walked + "' is not a table");
      continue;
    }
    if (cur == &root && std::find(named_arrays.begin(), named_arrays.end(), part) != named_arrays.end()) {
      // materials.<name>...: find the element by name.
      toml::array* arr = n ? n->as_array() : nullptr;
      if (!arr) oops("the scene has no [[" + part + "]]");
      const std::string& name = seg[i + 1];
      std::vector<std::string> names;
      toml::table* found = nullptr;
      for (auto& e : *arr) {
        if (auto et = e.as_table())
          if (auto nn = et->get("name"))
            if (auto sv = nn->value<std::string>()) {
              names.push_back(*sv);
              if (*sv == name) found = et;
            }
      }
      if (!found)
        oops("no " + part + " entry named '" + name + "'" +
             (names.empty() ? std::string() : " (names: " + join(names) + ")") + hint(name, names));
      ++i;
      step_name(name);
      if (i + 1 == seg.size()) oops("cannot replace a whole entry; set one field, e.g. " + key + ".<key>=...");
      cur = found;
      continue;
    }
    if (!n) {
      cur->insert(part, toml::table{});
      n = cur->get(part);
      c.origin[n] = text;  // so that a misspelt table name points at the override
    }
    cur = n->as_table();
    if (!cur) oops("'" + walked + "' is " + type_name(*n) + ", not a table");
  }
}

}  // namespace dem2d::scene_detail
