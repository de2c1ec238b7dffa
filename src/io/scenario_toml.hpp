// Reading scenarios: a TOML file or a built-in preset, plus command-line overrides with
// dotted keys (--set pairs.pellet-steel.mu_s=0.45), into a validated Scenario. Unknown
// keys, wrong types and out-of-range values are refused naming the source, the key and
// the allowed range. Also writes a Scenario out as JSON (for result.json, sweep.json) and
// reads that JSON back.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/scenario.hpp"

namespace repose {

// A scenario's TOML text and its name in messages ("preset P-Steel" or the file's path).
struct ScenarioSource {
  std::string text, source;
};
// The text of a preset or a .toml file, as load_scenario reads it. Throws InputError.
ScenarioSource read_scenario_source(const std::string& what);

// `what` is a preset name (see presets()) or a path to a .toml file; overrides are
// "dotted.key=value" strings, applied in order. The value is read as TOML (numbers,
// true/false, "quoted" or bare strings). Throws InputError.
Scenario load_scenario(const std::string& what, const std::vector<std::string>& overrides = {});

// What parse_scenario checks: everything, or each key alone (known, of its type, in its
// range), leaving the rules between keys (a key needed when another is set, a sample that fits
// its container) to a later parse with all; a scenario built key by key passes through states
// that only the whole satisfies.
enum class ScenarioChecks { all, each_key };

// Parses TOML text (named `source` in messages) with overrides; load_scenario's core.
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides = {},
                        ScenarioChecks checks = ScenarioChecks::all);

// The scenario as JSON: every key it uses (a cylinder's without a funnel's), tables as
// objects, numbers to the last bit, 0 of an "auto" key as "auto". What result.json and
// sweep.json hold.
nlohmann::json scenario_to_json(const Scenario& s);

// The scenario that scenario_to_json wrote, read by the same rules as a TOML file (the JSON's
// objects as its tables; unknown keys, wrong types and bad values refused naming `source`):
// scenario_to_json(scenario_from_json(scenario_to_json(s))) == scenario_to_json(s). A key the
// JSON leaves out takes its default. Throws InputError.
Scenario scenario_from_json(const nlohmann::json& j, const std::string& source);

// A scenario given as nested tables (a Python dict, say) as TOML text that parse_scenario
// reads: objects become tables, numbers keep their last bit, strings are quoted. Throws
// InputError naming `source` for a top level that is not a table, or a null or array value.
std::string toml_text_of_tables(const nlohmann::json& tables, const std::string& source);

}  // namespace repose
