// Fuzz target: a scenario file, TOML text through load_scenario (parse, key table, study
// defaults, overrides, validate_scenario) and back out through scenario_to_json. Lines of the
// form "#set key=value" (TOML comments, so the file stays valid) are also passed as --set
// overrides, in order. InputError is the expected answer to bad input; anything else that
// escapes, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static repose::fuzz::MemoryFile file;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#set ", 0) == 0) overrides.push_back(line.substr(5));
  try {
    const repose::Scenario s = repose::load_scenario(file.hold(data, size), overrides);
    (void)repose::scenario_to_json(s).dump();
  } catch (const repose::InputError&) {
  }
  return 0;
}
