#include "validation/study/reading.hpp"

#include "core/types.hpp"
#include "scene/scene_patch.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dem2d::study {

namespace fs = std::filesystem;

std::string readings_folder() { return std::string(DEM2D_SOURCE_DIR) + "/data/readings"; }

std::vector<std::string> reading_names() {
  std::vector<std::string> n;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(readings_folder(), ec))
    if (e.path().extension() == ".toml") n.push_back(e.path().stem().string());
  std::sort(n.begin(), n.end());
  return n;
}

Reading load_reading(const std::string& name_or_path) {
  const bool is_path = name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".toml";
  const std::string file = is_path ? name_or_path : readings_folder() + "/" + name_or_path + ".toml";
  Reading r;
  if (!fs::exists(file)) {
    if (name_or_path == "thesis") {
      r.name = "thesis";
      r.description = "the thesis's parameters as written";
      return r;
    }
    std::string names;
    for (const auto& n : reading_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("--reading {}: no reading file '{}'; the readings are: {} (or a path to a .toml "
                                 "file)",
                                 name_or_path, file, names.empty() ? "thesis" : names));
  }
  toml::table t;
  try {
    t = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}: {} (line {})", file, e.description(), e.source().begin.line));
  }
  r.file = file;
  auto str = [&](const char* key, bool required) -> std::string {
    const auto* n = t.get(key);
    if (!n) {
      if (required) throw InputError(fmt::format("{}: key '{}' missing; expected a string", file, key));
      return "";
    }
    if (!n->is_string()) throw InputError(fmt::format("{}: key '{}': expected a string", file, key));
    return n->as_string()->get();
  };
  r.name = str("name", true);
  r.description = str("description", false);
  if (!is_path && r.name != name_or_path)
    throw InputError(fmt::format("{}: key 'name' = '{}': expected '{}', the file's name", file, r.name, name_or_path));
  if (const auto* s = t.get("settings")) {
    const auto* a = s->as_array();
    if (!a) throw InputError(fmt::format("{}: key 'settings': expected an array of \"key=value\" strings", file));
    for (const auto& x : *a) {
      if (!x.is_string())
        throw InputError(fmt::format("{}: key 'settings': every entry must be a \"key=value\" string", file));
      const std::string v = x.as_string()->get();
      try {
        parse_scene_setting(v);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: key 'settings': {}", file, e.what()));
      }
      r.settings.push_back(v);
    }
  }
  if (const auto* p = t.get("provenance")) {
    const auto* pt = p->as_table();
    if (!pt) throw InputError(fmt::format("{}: key 'provenance': expected a table", file));
    for (const auto& [k, v] : *pt) {
      std::ostringstream ss;
      if (v.is_string()) ss << v.as_string()->get();
      else if (v.is_floating_point()) ss << fmt::format("{}", v.as_floating_point()->get());
      else if (v.is_integer()) ss << v.as_integer()->get();
      else if (v.is_boolean()) ss << (v.as_boolean()->get() ? "true" : "false");
      else throw InputError(fmt::format("{}: key 'provenance.{}': expected a string, a number or a boolean", file,
                                        std::string(k.str())));
      r.provenance[std::string(k.str())] = ss.str();
    }
  }
  return r;
}

std::string reading_report_folder(const std::string& reports, const std::string& reading, const std::string& study) {
  return reading == "thesis" ? reports + "/" + study : reports + "/" + reading + "/" + study;
}

void write_reading(const Reading& r, const std::string& path) {
  toml::table t;
  t.insert("name", r.name);
  t.insert("description", r.description);
  toml::array a;
  for (const auto& s : r.settings) a.push_back(s);
  t.insert("settings", a);
  toml::table p;
  for (const auto& [k, v] : r.provenance) {
    char* e = nullptr;
    const double d = std::strtod(v.c_str(), &e);
    // whole numbers as TOML integers; any other value as the string given, so that a
    // decimal reads back with the digits it was written with (a TOML float prints 17 digits)
    const bool integer = v.find_first_of(".eE") == std::string::npos;
    if (!v.empty() && e && *e == '\0' && integer) p.insert(k, static_cast<int64_t>(d));
    else p.insert(k, v);
  }
  t.insert("provenance", p);
  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(fmt::format("cannot write '{}'", tmp));
    f << "# A reading of dem2d (validation/study/reading.hpp): the settings every scene of a study run takes.\n";
    f << t << "\n";
    if (!f) throw InputError(fmt::format("cannot write '{}'", tmp));
  }
  fs::rename(tmp, path);
}

}  // namespace dem2d::study
