// The scenario's key table: each key sets its own member, numeric keys can be read, set and
// range-checked by dotted name (as a sweep does), and the JSON echo reads back as the same
// scenario.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "pile/presets.hpp"
#include "pile/scenario_keys.hpp"
#include "study/study_data.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

// The address of the member a key sets, in s.
const void* address_of(const ScenarioKey& k, Scenario& s) {
  return std::visit(
      [&](auto field) -> const void* {
        if constexpr (std::is_member_object_pointer_v<decltype(field)>)
          return nullptr;
        else
          return &field(s);
      },
      k.field);
}

TEST(ScenarioKeys, EveryKeySetsAMemberOfItsOwn) {
  Scenario s;
  std::set<const void*> seen;
  std::set<std::string> names;
  for (const auto& k : scenario_keys()) {
    EXPECT_TRUE(names.insert(std::string(k.name)).second) << k.name;
    if (k.per_material() || k.per_pair()) continue;
    const void* a = address_of(k, s);
    ASSERT_NE(a, nullptr) << k.name;
    EXPECT_TRUE(seen.insert(a).second) << k.name << " shares its member with another key";
    EXPECT_FALSE(k.meaning.empty()) << k.name;
  }
}

TEST(ScenarioKeys, NumericKeysByDottedName) {
  const ScenarioKey* mu = find_scenario_key("pairs.steel-pellet.mu_s");
  ASSERT_NE(mu, nullptr);
  EXPECT_TRUE(mu->numeric());
  EXPECT_EQ(mu->name, "pairs.A-B.mu_s");
  EXPECT_TRUE(mu->range.contains(0.0));
  EXPECT_FALSE(mu->range.contains(-0.1));
  EXPECT_FALSE(find_scenario_key("sample.distribution")->numeric());
  EXPECT_EQ(find_scenario_key("protocol.lift_sped"), nullptr);
  EXPECT_EQ(find_scenario_key("materials.pellet.colour"), nullptr);

  Scenario s = load_scenario("P-Steel");
  EXPECT_EQ(scenario_number(s, "pairs.steel-pellet.mu_s"),
            study::find_pair("pellet", "steel")->coefficients.mu_s);
  set_scenario_number(s, "pairs.pellet-steel.mu_s", 0.45);
  EXPECT_EQ(s.find_pair("pellet", "steel")->coefficients.mu_s, 0.45);
  set_scenario_number(s, "protocol.lift_speed", 0.25);
  EXPECT_EQ(s.protocol.lift_speed, 0.25);
  set_scenario_number(s, "sample.count", 500);
  EXPECT_EQ(s.sample.count, 500);
  set_scenario_number(s, "materials.coke.density", 1100);
  EXPECT_EQ(s.find_material("coke")->density, 1100);

  expect_input_error([&] { set_scenario_number(s, "protocol.lift_speed", 11); },
                     {"'protocol.lift_speed' = 11", "(0, 10] m/s"});
  expect_input_error([&] { set_scenario_number(s, "pairs.pellet-steel.mu_r", -0.1); },
                     {"'pairs.pellet-steel.mu_r' = -0.1", "[0, inf)"});
  expect_input_error([&] { set_scenario_number(s, "sample.count", 2.5); }, {"integer"});
  expect_input_error([&] { set_scenario_number(s, "contact.rolling", 1); }, {"not a numeric"});
  expect_input_error([&] { scenario_number(s, "pairs.pellet-gravel.mu_s"); }, {"undefined pair"});
  EXPECT_EQ(s.protocol.lift_speed, 0.25);  // a refused value changes nothing
}

// nlohmann::json (as result.json holds the scenario) to TOML text.
void to_toml(const nlohmann::json& j, toml::table& t) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& v = it.value();
    if (v.is_object()) {
      toml::table sub;
      to_toml(v, sub);
      t.insert(it.key(), std::move(sub));
    } else if (v.is_boolean()) {
      t.insert(it.key(), v.get<bool>());
    } else if (v.is_number_integer()) {
      t.insert(it.key(), v.get<std::int64_t>());
    } else if (v.is_number()) {
      t.insert(it.key(), v.get<double>());
    } else {
      t.insert(it.key(), v.get<std::string>());
    }
  }
}

TEST(ScenarioKeys, TheJsonEchoReadsBackAsTheSameScenario) {
  std::vector<Scenario> cases;
  for (const auto& p : presets()) cases.push_back(load_scenario(p.name));
  cases.push_back(parse_scenario(
      "[container]\nkind = \"funnel\"\ntop_diameter = 0.25\noutlet_diameter = 0.06\n"
      "cone_height = 0.15\n[sample]\ndistribution = \"normal\"\ncount = 0\nmass = 1.5\n"
      "[materials.gravel]\ndensity = 2600\nyoungs_modulus = 1e8\npoisson_ratio = 0.3\n",
      "t.toml"));
  for (const Scenario& s : cases) {
    SCOPED_TRACE(s.name);
    const nlohmann::json echo = scenario_to_json(s);
    toml::table t;
    to_toml(echo, t);
    std::ostringstream text;
    text << t;
    const Scenario back = parse_scenario(text.str(), "echo of " + s.name);
    EXPECT_EQ(scenario_to_json(back), echo) << text.str();
  }
}

TEST(ScenarioKeys, EveryTableKeyIsReadFromToml) {
  for (const auto& k : scenario_keys()) {
    if (k.per_material() || k.per_pair() || !k.numeric()) continue;
    const std::string name(k.name);
    // A value inside the key's range that the checks of two keys accept with the defaults.
    const double v = k.type == KeyType::integer ? 100
                     : k.type == KeyType::seed  ? 7
                     : k.range.contains(0.5)    ? 0.5
                                                : k.range.hi;
    Scenario expected = parse_scenario("", "t.toml");
    if (!k.used_by(expected)) continue;
    std::ostringstream assignment;
    assignment << name << "=" << v;
    try {
      const Scenario s = parse_scenario("", "t.toml", {assignment.str()});
      EXPECT_EQ(scenario_number(s, name), v) << name;
    } catch (const InputError& e) {
      // Only a check of two keys may refuse it, never the reading.
      EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace repose
