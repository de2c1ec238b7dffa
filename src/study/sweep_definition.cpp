// The axes and cases of a sweep (see sweep_definition.hpp).
#include "study/sweep_definition.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "dem/errors.hpp"
#include "io/number_text.hpp"
#include "io/option_text.hpp"
#include "io/scenario_toml.hpp"
#include "pile/scenario_keys.hpp"

namespace repose {
namespace {

double parse_number(const std::string& text, const std::string& what, const std::string& flag,
                    const std::string& whole) {
  const std::optional<double> v = read_number(text);
  if (!v) throw InputError(flag + " '" + whole + "': " + what + " '" + text + "' is not a number");
  return *v;
}

std::string number_text(double v) {
  std::string out;
  append_number(out, v);
  return out;
}

// from + k step without the last bits of rounding noise (0.1 + 2 * 0.1 is 0.3, not
// 0.30000000000000004), so that values read, print and compare as typed.
double clean(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return std::stod(text);
}

std::string case_id(std::size_t index) {
  char id[32];
  std::snprintf(id, sizeof id, "c%04zu", index);
  return id;
}

// Every combination of the keys' values (the first key varies slowest), each case's
// scenario checked (every key's range, then the checks of two keys) so that a bad case is
// refused, naming the key and the case, before anything runs.
std::vector<SweepCase> product_cases(const Scenario& base, const std::vector<std::string>& keys,
                                     const std::vector<std::vector<double>>& values) {
  std::size_t count = 1;
  for (const auto& v : values) count *= v.size();
  std::vector<SweepCase> cases;
  std::vector<std::size_t> at(keys.size(), 0);
  for (std::size_t index = 0; index < count; ++index) {
    SweepCase c;
    c.id = case_id(index);
    c.scenario = base;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      c.values.emplace_back(keys[k], values[k][at[k]]);
      set_scenario_number(c.scenario, keys[k], values[k][at[k]]);
    }
    try {
      check_scenario_keys(c.scenario);
      validate_scenario(c.scenario);
    } catch (const InputError& e) {
      std::string where;
      for (const auto& [key, v] : c.values)
        where += (where.empty() ? "" : ", ") + key + " = " + number_text(v);
      throw InputError("sweep case " + c.id + " (" + where + "): " + e.what());
    }
    cases.push_back(std::move(c));
    for (std::size_t k = keys.size(); k-- > 0;) {  // the last key varies fastest
      if (++at[k] < values[k].size()) break;
      at[k] = 0;
    }
  }
  return cases;
}

}  // namespace

std::vector<double> SweepAxis::values() const {
  std::vector<double> out;
  const double span = (to - from) / step;
  const long n = static_cast<long>(std::floor(span + 1e-6)) + 1;
  for (long k = 0; k < n; ++k) out.push_back(clean(from + static_cast<double>(k) * step));
  return out;
}

SweepAxis parse_sweep_axis(const std::string& text, const std::string& flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(flag + " '" + text + "': expected KEY=FROM:TO:STEP, e.g. " +
                     "pairs.pellet-steel.mu_s=0.1:0.6:0.1");
  SweepAxis a;
  a.key = text.substr(0, eq);
  const ScenarioKey* k = find_scenario_key(a.key);
  if (k == nullptr)
    throw InputError(flag + " '" + text + "': unknown scenario key '" + a.key +
                     "' (repose keys lists them)");
  if (!k->numeric())
    throw InputError(flag + " '" + text + "': key '" + a.key +
                     "' is not a number and cannot be swept");
  const std::string range = text.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos)
    throw InputError(flag + " '" + text + "': expected FROM:TO:STEP after '='");
  a.from = parse_number(range.substr(0, c1), "FROM", flag, text);
  a.to = parse_number(range.substr(c1 + 1, c2 - c1 - 1), "TO", flag, text);
  a.step = parse_number(range.substr(c2 + 1), "STEP", flag, text);
  if (!(a.step > 0))
    throw InputError(flag + " '" + text + "': STEP " + number_text(a.step) + " must be > 0");
  if (a.to < a.from)
    throw InputError(flag + " '" + text + "': the range is reversed (TO " + number_text(a.to) +
                     " < FROM " + number_text(a.from) + ")");
  if ((a.to - a.from) / a.step + 1 > kMaxSweepValues)
    throw InputError(flag + " '" + text + "': more than " + std::to_string(kMaxSweepValues) +
                     " values; use a larger STEP");
  for (double v : a.values()) check_key_range(*k, a.key, v);
  return a;
}

std::string varied_pair_prefix(const Scenario& s) {
  return "pairs." + s.sample.material + "-" + s.base.material;
}

std::vector<SweepCase> sweep_cases(const Scenario& base, const std::vector<SweepAxis>& axes) {
  if (axes.empty()) throw InputError("a sweep needs at least one varied key (--vary)");
  std::set<std::string> seen;
  double count = 1;
  for (const SweepAxis& a : axes) {
    if (!seen.insert(a.key).second) throw InputError("--vary: key '" + a.key + "' is varied twice");
    count *= static_cast<double>(a.values().size());
  }
  if (count > kMaxSweepCases)
    throw InputError("the sweep has " + number_text(count) + " cases, more than " +
                     std::to_string(kMaxSweepCases));
  std::vector<std::string> keys;
  std::vector<std::vector<double>> values;
  for (const SweepAxis& a : axes) {
    keys.push_back(a.key);
    values.push_back(a.values());
  }
  return product_cases(base, keys, values);
}

std::vector<SweepCase> sweep_cases_of_values(const Scenario& base, const std::string& key,
                                             const std::vector<double>& values,
                                             const std::string& flag) {
  const ScenarioKey* k = find_scenario_key(key);
  if (k == nullptr)
    throw InputError(flag + ": unknown scenario key '" + key + "' (repose keys lists them)");
  if (!k->numeric())
    throw InputError(flag + ": key '" + key + "' is not a number and cannot be swept");
  if (values.empty()) throw InputError(flag + ": no value given for '" + key + "'");
  if (values.size() > static_cast<std::size_t>(kMaxSweepValues))
    throw InputError(flag + ": more than " + std::to_string(kMaxSweepValues) + " values");
  // A value twice would run the same scenario and seeds twice and count them twice.
  std::set<double> seen;
  for (double v : values) {
    if (!seen.insert(v).second) throw InputError(flag + ": " + number_text(v) + " is listed twice");
    try {
      check_key_range(*k, key, v);
    } catch (const InputError& e) {
      throw InputError(flag + ": " + e.what());
    }
  }
  return product_cases(base, {key}, {values});
}

nlohmann::json sweep_definition_json(const std::string& scenario_source,
                                     const std::vector<std::string>& overrides,
                                     const Scenario& base, const std::vector<SweepAxis>& axes,
                                     int replicates) {
  nlohmann::json j;
  j["scenario"] = scenario_source;
  j["set"] = overrides;
  j["resolved_scenario"] = scenario_to_json(base);
  j["vary"] = nlohmann::json::array();
  for (const SweepAxis& a : axes)
    j["vary"].push_back({{"key", a.key}, {"from", a.from}, {"to", a.to}, {"step", a.step}});
  j["replicates"] = replicates;
  j["first_seed"] = base.seed;
  return j;
}

}  // namespace repose
