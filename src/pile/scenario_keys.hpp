// The scenario's keys as one table: dotted name, the Scenario member it sets, its type, unit,
// allowed values, default, and meaning. Reading TOML and --set, the per-key checks, the JSON
// echo in result.json and the key tables of docs/scenarios.md all come from it, and a caller
// (a sweep, say) can ask whether a key is numeric and what its range is before a run starts.
// Checks that involve two keys or the sample (a container at least two diameters wide, the
// time step against the Rayleigh time) are in validate_scenario; `rule` says them in words.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dem/value_range.hpp"
#include "pile/scenario.hpp"

namespace repose {

enum class KeyType {
  number,          // a TOML number (integers accepted)
  number_or_auto,  // a number, or "auto" (stored as 0)
  integer,         // a 32-bit integer
  seed,            // a non-negative 64-bit integer
  boolean,
  text,  // a string; `choices` lists the allowed ones when there is a fixed set
};

// Where a key's value lives: a member of the Scenario (through a small accessor), or, for
// the per-material and per-pair keys, a member of the named Material or PairCoefficients.
using KeyField =
    std::variant<double& (*)(Scenario&), int& (*)(Scenario&), std::uint64_t& (*)(Scenario&),
                 bool& (*)(Scenario&), std::string& (*)(Scenario&), double Material::*,
                 double PairCoefficients::*>;

struct ScenarioKey {
  std::string_view name;  // "protocol.lift_speed"; "materials.NAME.density", "pairs.A-B.mu_s"
  KeyType type;
  std::string_view unit;             // "" when dimensionless or not a number
  ValueRange range;                  // numbers and integers ("auto" aside)
  std::vector<std::string> choices;  // allowed strings of a text key; empty: any (see rule)
  std::string_view rule;     // what else is required, or what 0 / auto means; "" when nothing
  std::string_view meaning;  // one line
  bool (*applies)(const Scenario&) = nullptr;  // when the key is used; nullptr: always
  KeyField field;

  bool numeric() const {
    return type == KeyType::number || type == KeyType::number_or_auto || type == KeyType::integer ||
           type == KeyType::seed;
  }
  bool per_material() const { return std::holds_alternative<double Material::*>(field); }
  bool per_pair() const { return std::holds_alternative<double PairCoefficients::*>(field); }
  bool used_by(const Scenario& s) const { return !applies || applies(s); }
  // "(0, 10] m/s", "(0, 10] m or \"auto\"", "epsd, epsd2, cdt, none", "true or false".
  std::string allowed() const;
};

// The value a scenario holds for a key that is not per material or per pair ("auto" is 0).
using KeyValue = std::variant<double, int, std::uint64_t, bool, std::string>;
KeyValue key_value(const ScenarioKey& k, const Scenario& s);

// Every key, in the order of docs/scenarios.md: top level, [materials.NAME], [pairs.A-B],
// [contact], [sample], [container], [base], [protocol], [measure], [output].
const std::vector<ScenarioKey>& scenario_keys();

// The key a dotted name refers to (pairs.steel-pellet.mu_s is the key "pairs.A-B.mu_s"), or
// nullptr when there is none.
const ScenarioKey* find_scenario_key(std::string_view dotted);

// The number a numeric key holds in s ("auto" is 0). Throws InputError when the name is not
// a numeric key, or names a material or pair that s does not define.
double scenario_number(const Scenario& s, std::string_view dotted);
// Sets it, after checking the value against the key's own range (the checks of two keys
// follow in validate_scenario). Throws InputError naming the key and the range.
void set_scenario_number(Scenario& s, std::string_view dotted, double value);

// Throws InputError "key 'K' = V is out of range; allowed …" when v is outside k's range
// (0 passes for number_or_auto keys: it means "auto").
void check_key_range(const ScenarioKey& k, std::string_view dotted, double v);
// The per-key checks of a whole scenario: every key that the scenario uses, in table order.
void check_scenario_keys(const Scenario& s);

// The tables of docs/scenarios.md, one per TOML table, with each key's default as a default
// scenario holds it.
std::string scenario_keys_markdown();

}  // namespace repose
