// What a friction (or any) sweep runs: the scenario keys it varies, each over a range
// A:B:STEP (or one key over listed values), and the cases their product makes, every case a
// full scenario checked before the first run starts. Plain data; the runner and the CLI sit
// on top.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/scenario.hpp"

namespace repose {

// One varied key: the values from, from + step, ..., up to `to` (inclusive within a
// millionth of a step).
struct SweepAxis {
  std::string key;  // a numeric scenario key, e.g. "pairs.pellet-steel.mu_s"
  double from = 0, to = 0, step = 0;
  std::vector<double> values() const;
};

constexpr int kMaxSweepValues = 1000;  // per axis
constexpr int kMaxSweepCases = 100000;

// "KEY=A:B:STEP" (the form of --vary). Throws InputError naming `flag` and the text for a
// missing '=', an unknown or non-numeric key, numbers that do not parse, a reversed range,
// a step <= 0 or more than kMaxSweepValues values.
SweepAxis parse_sweep_axis(const std::string& text, const std::string& flag = "--vary");

// The varied pair of a scenario's group, as the study defines it: the sample material
// against the base (the plate's or the glued layer's material). "pairs.PILE-BASE".
std::string varied_pair_prefix(const Scenario& s);

struct SweepCase {
  std::string id;                                      // "c0007": index in the product
  std::vector<std::pair<std::string, double>> values;  // key and value, in axis order
  Scenario scenario;                                   // base with the values set
};

// The product of the axes (the first axis varies slowest), each case's scenario checked
// (every key's range, then the checks of two keys) so that a bad case is refused, naming
// the key and the case, before anything runs. Throws InputError for a repeated key, no
// axis, or more than kMaxSweepCases cases.
std::vector<SweepCase> sweep_cases(const Scenario& base, const std::vector<SweepAxis>& axes);

// One key over listed values, in the order given (a study's A,B,C, which no range spells):
// case c0000 holds the first value. Each value is checked against the key's range and each
// case's scenario as sweep_cases checks it. Throws InputError naming `flag` for an unknown or
// non-numeric key, no value, a value listed twice, more than kMaxSweepValues values or a
// value out of the key's range.
std::vector<SweepCase> sweep_cases_of_values(const Scenario& base, const std::string& key,
                                             const std::vector<double>& values,
                                             const std::string& flag);

// The sweep's definition as sweep.json holds it: the scenario's name and its overrides as
// given, `base` (that scenario resolved, the overrides applied, before the varied keys) as
// "resolved_scenario" in scenario_to_json's form, the axes, the replicates and the first seed
// (base's). The resolved scenario is what the folder is read back with (load_sweep_folder), so
// that a preset or file changed since, or a relative path read from elsewhere, does not
// change it; and a preset or file changed under the same name makes another definition. Two
// sweeps with equal definitions may share a folder.
nlohmann::json sweep_definition_json(const std::string& scenario_source,
                                     const std::vector<std::string>& overrides,
                                     const Scenario& base, const std::vector<SweepAxis>& axes,
                                     int replicates);

}  // namespace repose
