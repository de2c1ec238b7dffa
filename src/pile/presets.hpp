// The built-in scenarios: the seven test groups of the study, compiled into the program
// from presets/*.toml so that `repose run P-Steel` works from any folder.
#pragma once

#include <string>
#include <vector>

namespace repose {

struct Preset {
  std::string name;         // e.g. "P-Steel"
  std::string description;  // first comment line of the file
  std::string text;         // the TOML scenario
};

const std::vector<Preset>& presets();
const std::string* find_preset(const std::string& name);  // nullptr if unknown

}  // namespace repose
