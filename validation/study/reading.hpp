// A reading: a named set of scene settings that every scene of a study run takes
// (scene/scene_patch.hpp), with where it comes from. The thesis's parameters as written are
// the reading `thesis` (no settings); a calibrated parameter is a reading of its own, with its
// provenance (data/readings/calibrated.toml, written by `dem2d calibrate`), never a default.
//
//   data/readings/NAME.toml:
//     name = "calibrated"
//     description = "one paragraph: what it changes and why"
//     settings = ["materials.sand.psi=0.17"]
//     [provenance]           (optional: any keys, printed in the reports)
//     key = "materials.sand.psi"  value = 0.17  uncertainty = 0.01  target = 29.86 ...
#pragma once
#include <map>
#include <string>
#include <vector>

namespace dem2d::study {

struct Reading {
  std::string name;         // "thesis", "calibrated", ...
  std::string description;
  std::vector<std::string> settings;  // key=value, in order
  std::map<std::string, std::string> provenance;  // as written, values in TOML's spelling
  std::string file;         // where it was read ("" for the built-in thesis reading)
};

// The folder of the readings (data/readings of the source tree).
std::string readings_folder();

// The reading NAME (data/readings/NAME.toml) or the file at a path (ending in .toml). `thesis`
// without a file is the thesis's parameters, no settings. Throws InputError naming the file,
// the key and what was expected; every setting is checked (parse_scene_setting).
Reading load_reading(const std::string& name_or_path);

// The readings' names in data/readings (sorted), for messages and --help.
std::vector<std::string> reading_names();

// The report folder of a study at a reading under the reports folder: reports/<study> for the
// thesis reading, reports/<reading>/<study> for any other.
std::string reading_report_folder(const std::string& reports, const std::string& reading, const std::string& study);

// Writes a reading file (a calibration's result); numbers in full precision.
void write_reading(const Reading& r, const std::string& path);

}  // namespace dem2d::study
