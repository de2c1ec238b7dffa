// The Python module's Scenario: a scenario as the command line takes it (a preset, a .toml
// file or TOML text, plus `--set` overrides in order), parsed again on every set() so that a
// bad key or value is refused with the command line's message at once; the rules between keys
// are checked whole, with the same messages, when a job takes it (or by check()).
#pragma once

#include <string>
#include <vector>

#include "io/scenario_toml.hpp"
#include "pile/scenario.hpp"

namespace repose::python {

struct PyScenario {
  std::string given;   // as named: a preset, a .toml path, or "<text>"/"<dict>"
  bool named = false;  // `given` is a preset or a file that the jobs can read by name
  ScenarioSource source;
  std::vector<std::string> overrides;
  Scenario parsed;  // each key checked; the rules between keys by checked()

  void parse() {
    parsed = parse_scenario(source.text, source.source, overrides, ScenarioChecks::each_key);
  }
  // The scenario checked whole, as the command line checks it: what the jobs run.
  Scenario checked() const { return parse_scenario(source.text, source.source, overrides); }
};

}  // namespace repose::python
