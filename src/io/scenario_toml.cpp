// TOML -> Scenario with strict keys, typed values and overrides; the JSON form both ways.
#include "io/scenario_toml.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "dem/errors.hpp"
#include "dem/near_miss.hpp"
#include "io/key_origins.hpp"
#include "io/number_text.hpp"
#include "pile/presets.hpp"
#include "pile/scenario_keys.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

[[noreturn]] void wrong_type(const std::string& key, const char* want) {
  throw InputError("key '" + key + "' must be " + want);
}

// Reads one TOML value into the field a key of the table names (`dotted`: the key as the
// user wrote it, for messages).
void read_value(const ScenarioKey& k, const std::string& dotted, const toml::node& n, Scenario& s,
                double* family_value) {
  const bool is_number = n.is_integer() || n.is_floating_point();
  switch (k.type) {
    case KeyType::number:
      if (!is_number) wrong_type(dotted, "a number");
      if (family_value)
        *family_value = n.value<double>().value();
      else
        std::get<double& (*)(Scenario&)>(k.field)(s) = n.value<double>().value();
      return;
    case KeyType::number_or_auto:
      if (n.is_string() && n.value<std::string>().value() == "auto")
        std::get<double& (*)(Scenario&)>(k.field)(s) = 0.0;
      else if (is_number)
        std::get<double& (*)(Scenario&)>(k.field)(s) = n.value<double>().value();
      else
        wrong_type(dotted, "a number or \"auto\"");
      return;
    case KeyType::integer: {
      if (!n.is_integer()) wrong_type(dotted, "an integer");
      const auto v = n.value<std::int64_t>().value();
      if (v < INT32_MIN || v > INT32_MAX) wrong_type(dotted, "an integer in 32-bit range");
      std::get<int& (*)(Scenario&)>(k.field)(s) = static_cast<int>(v);
      return;
    }
    case KeyType::seed:
      if (!n.is_integer() || n.value<std::int64_t>().value() < 0)
        wrong_type(dotted, "a non-negative integer");
      std::get<std::uint64_t& (*)(Scenario&)>(k.field)(s) =
          static_cast<std::uint64_t>(n.value<std::int64_t>().value());
      return;
    case KeyType::boolean:
      if (!n.is_boolean()) wrong_type(dotted, "true or false");
      std::get<bool& (*)(Scenario&)>(k.field)(s) = n.value<bool>().value();
      return;
    case KeyType::text:
      if (!n.is_string()) wrong_type(dotted, "a string");
      std::get<std::string& (*)(Scenario&)>(k.field)(s) = n.value<std::string>().value();
      return;
  }
}

// The leaf names the key table allows under `table` ("" for the top level; "materials.NAME"
// and "pairs.A-B" for the families), in table order.
std::vector<std::string> leaves_of(const std::string& table) {
  std::vector<std::string> leaves;
  for (const auto& k : scenario_keys()) {
    const std::string name(k.name);
    const auto dot = name.rfind('.');
    const std::string t = dot == std::string::npos ? "" : name.substr(0, dot);
    if (t == table) leaves.push_back(name.substr(dot == std::string::npos ? 0 : dot + 1));
  }
  return leaves;
}

// The tables the key table has below the top level ("contact", "sample", ...).
bool is_key_table(const std::string& name) {
  return name != "materials" && name != "pairs" && !leaves_of(name).empty();
}

[[noreturn]] void unknown_key(const std::string& dotted, const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const auto dot = dotted.rfind('.');
  const std::string table = dot == std::string::npos ? "" : dotted.substr(0, dot + 1);
  const std::string leaf = dotted.substr(table.size());
  const std::string near = nearest_name(leaf, allowed);
  throw InputError("unknown key '" + dotted + "'" +
                   (near.empty() ? "" : " (did you mean '" + table + near + "'?)") +
                   "; allowed here: " + list);
}

// Refuses every key of `t` that the key table does not have under `table` (prefix: how the
// user's keys are spelled in messages).
void refuse_unknown(const toml::table& t, const std::string& table, const std::string& prefix,
                    std::vector<std::string> extra = {}) {
  std::vector<std::string> allowed = leaves_of(table);
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      unknown_key(prefix + key, allowed);
  }
}

// A [materials.NAME] or [pairs.A-B] table: every key it gives, into the material or pair;
// one the study does not define must give all of them.
template <class Value>
void read_family_table(const toml::table& t, const std::string& family, const std::string& dotted,
                       bool is_new, Value& value, Scenario& s) {
  refuse_unknown(t, family, dotted + ".");
  for (const auto& k : scenario_keys()) {
    const std::string name(k.name);
    if (name.rfind(family + ".", 0) != 0) continue;
    const std::string leaf = name.substr(family.size() + 1);
    const toml::node* n = t.get(leaf);
    if (!n) {
      if (is_new)
        throw InputError("key '" + dotted + "." + leaf + "' is required for a " +
                         (family == "materials.NAME" ? "material" : "pair") +
                         " the study does not define");
      continue;
    }
    double* target = nullptr;
    if (const auto* m = std::get_if<double Material::*>(&k.field))
      if constexpr (std::is_same_v<Value, Material>) target = &(value.*(*m));
    if (const auto* m = std::get_if<double PairCoefficients::*>(&k.field))
      if constexpr (std::is_same_v<Value, PairCoefficients>) target = &(value.*(*m));
    read_value(k, dotted + "." + leaf, *n, s, target);
  }
}

void read_materials(const toml::table& mats, Scenario& s) {
  for (const auto& [k, v] : mats) {
    const std::string name(k.str());
    if (!v.is_table()) throw InputError("key 'materials." + name + "' must be a table");
    const bool is_new = s.find_material(name) == nullptr;
    if (is_new) s.materials.push_back({name, 0, 0, 0});
    Material& m = *std::find_if(s.materials.begin(), s.materials.end(),
                                [&](const Material& x) { return x.name == name; });
    read_family_table(*v.as_table(), "materials.NAME", "materials." + name, is_new, m, s);
  }
}

void read_pairs(const toml::table& pairs, Scenario& s) {
  for (const auto& [k, v] : pairs) {
    const std::string key(k.str());
    const auto dash = key.find('-');
    if (dash == std::string::npos || key.find('-', dash + 1) != std::string::npos)
      throw InputError("key 'pairs." + key + "' must name two materials joined by '-'");
    if (!v.is_table()) throw InputError("key 'pairs." + key + "' must be a table");
    const std::string a = key.substr(0, dash), b = key.substr(dash + 1);
    if (pairs.contains(b + "-" + a) && a != b)
      throw InputError("pair '" + key + "' is given twice (in either order)");
    const bool is_new = s.find_pair(a, b) == nullptr;
    if (is_new) s.pairs.push_back({a, b, {}});
    PairSpec& p = *std::find_if(s.pairs.begin(), s.pairs.end(), [&](const PairSpec& x) {
      return (x.a == a && x.b == b) || (x.a == b && x.b == a);
    });
    read_family_table(*v.as_table(), "pairs.A-B", "pairs." + key, is_new, p.coefficients, s);
  }
}

// The study's materials and pairs (docs/study.md): always defined, a scenario may change them.
void add_study_defaults(Scenario& s) {
  for (const auto& m : study::materials()) s.materials.push_back(m.material);
  for (const auto& p : study::pairs()) s.pairs.push_back({p.a, p.b, p.coefficients});
}

Scenario from_table(const toml::table& root) {
  Scenario s;
  add_study_defaults(s);
  if (root.contains("cylinder"))
    throw InputError(
        "table 'cylinder' is now 'container' (kind = \"cylinder\" with inner_diameter, height, "
        "wall_thickness, material; or kind = \"funnel\"): rename [cylinder] to [container]");
  std::vector<std::string> tables = {"materials", "pairs"};
  for (const auto& k : scenario_keys()) {
    const std::string name(k.name);
    const std::string t = name.substr(0, name.find('.'));
    if (name.find('.') != std::string::npos &&
        std::find(tables.begin(), tables.end(), t) == tables.end())
      tables.push_back(t);
  }
  refuse_unknown(root, "", "", tables);
  for (const auto& t : tables) {
    const toml::node* n = root.get(t);
    if (!n) continue;
    if (!n->is_table()) wrong_type(t, "a table");
    if (is_key_table(t)) refuse_unknown(*n->as_table(), t, t + ".");
  }
  if (const toml::node* mats = root.get("materials")) read_materials(*mats->as_table(), s);
  if (const toml::node* pairs = root.get("pairs")) read_pairs(*pairs->as_table(), s);
  for (const auto& k : scenario_keys()) {
    if (k.per_material() || k.per_pair()) continue;
    if (const toml::node* n = root.at_path(k.name).node())
      read_value(k, std::string(k.name), *n, s, nullptr);
  }
  return s;
}

// Applies "a.b.c=value" to the table. A pair named in the other order than in the file
// ("steel-pellet" for "pellet-steel") updates the existing pair.
void apply_override(toml::table& root, const std::string& assignment, KeyOrigins& origins) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "' must have the form key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> path = split_dots(key);
  for (const auto& p : path)
    if (p.empty()) throw InputError("--set '" + assignment + "': empty part in the key");
  if (path.size() >= 2 && path[0] == "pairs") {
    const auto dash = path[1].find('-');
    if (dash != std::string::npos) {
      const std::string swapped = path[1].substr(dash + 1) + "-" + path[1].substr(0, dash);
      const toml::table* pairs = root["pairs"].as_table();
      if (pairs && !pairs->contains(path[1]) && pairs->contains(swapped)) path[1] = swapped;
    }
  }
  // The value as TOML; anything that does not parse is taken as a bare string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", text}};
  }
  toml::table* t = &root;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    toml::node* n = t->get(path[k]);
    if (!n) {
      t->insert(path[k], toml::table{});
      n = t->get(path[k]);
    }
    if (!n->is_table())
      throw InputError("--set '" + assignment + "': '" + path[k] + "' is not a table");
    t = n->as_table();
  }
  t->insert_or_assign(path.back(), *parsed.get("v"));
  origins.record_set(path, assignment);
}

// A scenario file that sets nothing (empty, only a BOM, blanks or comments) is almost surely
// a wrong or truncated file; the defaults are not what its author meant.
void refuse_empty(const std::string& text, const std::string& what) {
  toml::table t;
  try {
    t = toml::parse(text, what);
  } catch (const toml::parse_error&) {
    return;  // parse_scenario reports it with line and column
  }
  if (t.empty())
    throw InputError("'" + what +
                     "' holds no keys (empty, or only comments); a scenario file "
                     "must set at least one key, e.g. name = \"custom\"");
}

// The table's scenario with the overrides applied, validated; an error is blamed on the origin
// of the key it quotes (the source, or the --set that gave it).
Scenario scenario_of_table(toml::table& root, const std::string& source,
                           const std::vector<std::string>& overrides,
                           ScenarioChecks checks = ScenarioChecks::all) {
  KeyOrigins origins(source);
  origins.record_file(root);
  for (const auto& o : overrides) apply_override(root, o, origins);
  try {
    Scenario s = from_table(root);
    if (checks == ScenarioChecks::all)
      validate_scenario(s);
    else
      check_scenario_keys(s);
    return s;
  } catch (const InputError& e) {
    throw InputError(origins.attribute(e.what()));
  }
}

// The JSON form (scenario_to_json) as the TOML table it mirrors, so that the one reader of
// scenarios reads it: objects are tables and each value keeps its type (a seed as an integer,
// a float as a float, "auto" as the string), hence the same numbers to the last bit.
toml::table table_of_json(const nlohmann::json& j, const std::string& prefix,
                          const std::string& source) {
  toml::table t;
  for (const auto& [key, v] : j.items()) {
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    switch (v.type()) {
      case nlohmann::json::value_t::object:
        t.insert(key, table_of_json(v, dotted, source));
        break;
      case nlohmann::json::value_t::string:
        t.insert(key, v.get<std::string>());
        break;
      case nlohmann::json::value_t::boolean:
        t.insert(key, v.get<bool>());
        break;
      case nlohmann::json::value_t::number_integer:
        t.insert(key, v.get<std::int64_t>());
        break;
      case nlohmann::json::value_t::number_unsigned:
        if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
          throw InputError(source + ": key '" + dotted + "' is above the 64-bit integer range");
        t.insert(key, static_cast<std::int64_t>(v.get<std::uint64_t>()));
        break;
      case nlohmann::json::value_t::number_float:
        t.insert(key, v.get<double>());
        break;
      default:  // null (a NaN written out), an array, a binary value: no key holds one
        throw InputError(source + ": key '" + dotted + "' holds " + v.dump() +
                         ", which no scenario key takes");
    }
  }
  return t;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides, ScenarioChecks checks) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": TOML syntax error: " << e.description();
    throw InputError(m.str());
  }
  return scenario_of_table(root, source, overrides, checks);
}

ScenarioSource read_scenario_source(const std::string& what) {
  if (const std::string* text = find_preset(what)) return {*text, "preset " + what};
  if (!std::filesystem::exists(what)) {
    std::string names;
    for (const auto& p : presets()) names += (names.empty() ? "" : ", ") + p.name;
    std::vector<std::string> preset_names;
    for (const auto& p : presets()) preset_names.push_back(p.name);
    throw InputError("'" + what + "' is neither a preset (" + names + ") nor a readable file" +
                     did_you_mean(what, preset_names));
  }
  // A directory reads as empty and would run the defaults; so would a device or a pipe.
  if (!std::filesystem::is_regular_file(what))
    throw InputError("'" + what + "' is not a regular file; give a scenario .toml or a preset");
  std::ifstream in(what, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw InputError("cannot read '" + what + "'");
  refuse_empty(ss.str(), what);
  return {ss.str(), what};
}

Scenario load_scenario(const std::string& what, const std::vector<std::string>& overrides) {
  const ScenarioSource src = read_scenario_source(what);
  return parse_scenario(src.text, src.source, overrides);
}

Scenario scenario_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object())
    throw InputError(source + ": not a scenario (a JSON object of its keys, as result.json holds)");
  toml::table root = table_of_json(j, "", source);
  return scenario_of_table(root, source, {});
}

nlohmann::json scenario_to_json(const Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : scenario_keys()) {
    const std::string name(k.name);
    const std::string leaf = name.substr(name.rfind('.') + 1);
    if (const auto* member = std::get_if<double Material::*>(&k.field)) {
      for (const auto& material : s.materials)
        j["materials"][material.name][leaf] = material.*(*member);
      continue;
    }
    if (const auto* member = std::get_if<double PairCoefficients::*>(&k.field)) {
      for (const auto& p : s.pairs) j["pairs"][p.a + "-" + p.b][leaf] = p.coefficients.*(*member);
      continue;
    }
    if (!k.used_by(s)) continue;       // e.g. a funnel's keys for a cylinder
    std::string pointer = "/" + name;  // "protocol.lift_speed" -> "/protocol/lift_speed"
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    nlohmann::json& slot = j[nlohmann::json::json_pointer(pointer)];
    std::visit(
        [&](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>)
            slot = k.type == KeyType::number_or_auto && v == 0 ? nlohmann::json("auto")
                                                               : nlohmann::json(v);
          else
            slot = v;
        },
        key_value(k, s));
  }
  return j;
}

namespace {

bool bare_key(const std::string& k) {
  return !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

std::string key_text(const std::string& k) {
  return bare_key(k) ? k : quoted(k);
}

void append_table(std::string& out, const nlohmann::json& table, const std::string& path,
                  const std::string& source) {
  std::vector<std::pair<std::string, const nlohmann::json*>> tables;
  for (const auto& [k, v] : table.items()) {
    if (v.is_object()) {
      tables.emplace_back(k, &v);
      continue;
    }
    std::string value;
    if (v.is_boolean())
      value = v.get<bool>() ? "true" : "false";
    else if (v.is_number_integer())
      value = v.dump();
    else if (v.is_number()) {
      append_number(value, v.get<double>());
      if (value.find_first_of(".en") == std::string::npos) value += ".0";  // a TOML float
    } else if (v.is_string())
      value = quoted(v.get<std::string>());
    else
      throw InputError(source + ": key '" + (path.empty() ? k : path + "." + k) +
                       "': expected a number, true/false, a string or a table, got " + v.dump());
    out += key_text(k) + " = " + value + "\n";
  }
  for (const auto& [k, v] : tables) {
    const std::string sub = path.empty() ? key_text(k) : path + "." + key_text(k);
    out += "\n[" + sub + "]\n";
    append_table(out, *v, sub, source);
  }
}

}  // namespace

std::string toml_text_of_tables(const nlohmann::json& tables, const std::string& source) {
  if (!tables.is_object())
    throw InputError(source + ": a scenario is a table of tables, got " + tables.dump());
  std::string out;
  append_table(out, tables, "", source);
  return out;
}

}  // namespace repose
