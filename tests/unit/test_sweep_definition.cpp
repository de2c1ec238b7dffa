// Sweep axes from --vary text, the cases they make, and every way to get them wrong.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/scenario_toml.hpp"
#include "pile/scenario_keys.hpp"
#include "study/sweep_definition.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

TEST(SweepDefinition, AxisValuesIncludeBothEndsAsTyped) {
  const SweepAxis a = parse_sweep_axis("pairs.pellet-steel.mu_s=0.1:0.6:0.1");
  EXPECT_EQ(a.key, "pairs.pellet-steel.mu_s");
  EXPECT_EQ(a.values(), (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  EXPECT_EQ(parse_sweep_axis("protocol.lift_speed=0.4:0.4:0.1").values(), std::vector<double>{0.4});
  EXPECT_EQ(parse_sweep_axis("pairs.pellet-steel.mu_r=0.05:0.55:0.1").values().back(), 0.55);
}

TEST(SweepDefinition, BadAxesAreRefusedNamingTheOptionAndTheRule) {
  expect_input_error([] { parse_sweep_axis("mu_s:0.1:0.6"); }, {"--vary", "KEY=FROM:TO:STEP"});
  expect_input_error([] { parse_sweep_axis("pairs.pellet-steel.mu_z=0.1:0.6:0.1"); },
                     {"unknown scenario key", "mu_z"});
  expect_input_error([] { parse_sweep_axis("contact.rolling=1:2:1"); },
                     {"contact.rolling", "not a number"});
  expect_input_error([] { parse_sweep_axis("protocol.lift_speed=0.7:0.2:0.1"); },
                     {"reversed", "TO 0.2 < FROM 0.7"});
  expect_input_error([] { parse_sweep_axis("protocol.lift_speed=0.2:0.7:0"); },
                     {"STEP 0 must be > 0"});
  expect_input_error([] { parse_sweep_axis("protocol.lift_speed=0.2:0.7"); }, {"FROM:TO:STEP"});
  expect_input_error([] { parse_sweep_axis("protocol.lift_speed=a:0.7:0.1"); },
                     {"FROM 'a' is not a number"});
  expect_input_error([] { parse_sweep_axis("protocol.lift_speed=0.1:1000:0.0001"); },
                     {"more than 1000 values"});
  // A value outside the key's own range is refused before anything runs.
  expect_input_error([] { parse_sweep_axis("pairs.pellet-steel.mu_s=-0.1:0.6:0.1"); },
                     {"pairs.pellet-steel.mu_s", "out of range"});
}

TEST(SweepDefinition, CasesAreTheProductFirstAxisSlowest) {
  const Scenario base = load_scenario("P-Steel");
  const std::vector<SweepAxis> axes{parse_sweep_axis("pairs.pellet-steel.mu_s=0.1:0.3:0.1"),
                                    parse_sweep_axis("pairs.pellet-steel.mu_r=0.05:0.15:0.1")};
  const std::vector<SweepCase> cases = sweep_cases(base, axes);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].id, "c0000");
  EXPECT_EQ(cases[5].id, "c0005");
  EXPECT_EQ(cases[1].values[0].second, 0.1);
  EXPECT_EQ(cases[1].values[1].second, 0.15);
  EXPECT_EQ(cases[2].values[0].second, 0.2);
  EXPECT_DOUBLE_EQ(scenario_number(cases[3].scenario, "pairs.pellet-steel.mu_r"), 0.15);
  EXPECT_DOUBLE_EQ(scenario_number(cases[3].scenario, "pairs.steel-pellet.mu_s"), 0.2);
  EXPECT_EQ(varied_pair_prefix(base), "pairs.pellet-steel");
  EXPECT_EQ(varied_pair_prefix(load_scenario("P-C")), "pairs.pellet-coke");
}

TEST(SweepDefinition, ACaseTheScenarioChecksRefuseStopsTheWholeSweep) {
  const Scenario base = load_scenario("P-Steel");
  expect_input_error(
      [&] { sweep_cases(base, {parse_sweep_axis("protocol.lift_speed=0:0.4:0.2")}); },
      {"protocol.lift_speed", "out of range"});
  expect_input_error([&] { sweep_cases(base, {}); }, {"at least one varied key"});
  const SweepAxis a = parse_sweep_axis("pairs.pellet-steel.mu_s=0.1:0.2:0.1");
  expect_input_error([&] { sweep_cases(base, {a, a}); }, {"varied twice"});
}

TEST(SweepDefinition, ListedValuesAreCasesInTheOrderGiven) {
  const Scenario base = load_scenario("P-Steel");
  const std::vector<SweepCase> cases =
      sweep_cases_of_values(base, "protocol.lift_speed", {0.5, 0.2, 0.35}, "--speeds");
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0].id, "c0000");
  EXPECT_EQ(cases[2].id, "c0002");
  ASSERT_EQ(cases[1].values.size(), 1u);
  EXPECT_EQ(cases[1].values[0].first, "protocol.lift_speed");
  EXPECT_EQ(cases[1].values[0].second, 0.2);
  EXPECT_EQ(cases[0].scenario.protocol.lift_speed, 0.5);
  EXPECT_EQ(cases[2].scenario.protocol.lift_speed, 0.35);
  EXPECT_EQ(cases[2].scenario.seed, base.seed);  // only the key changes
  // The same values as a range make the same cases, ids and all.
  const std::vector<SweepCase> range =
      sweep_cases(base, {parse_sweep_axis("protocol.lift_speed=0.2:0.4:0.1")});
  const std::vector<SweepCase> listed =
      sweep_cases_of_values(base, "protocol.lift_speed", {0.2, 0.3, 0.4}, "--speeds");
  ASSERT_EQ(range.size(), listed.size());
  for (std::size_t k = 0; k < range.size(); ++k) {
    EXPECT_EQ(range[k].id, listed[k].id);
    EXPECT_EQ(range[k].values, listed[k].values);
  }
}

TEST(SweepDefinition, BadListedValuesAreRefusedNamingTheFlag) {
  const Scenario base = load_scenario("P-Steel");
  const std::string speed = "protocol.lift_speed";
  expect_input_error([&] { sweep_cases_of_values(base, speed, {}, "--speeds"); },
                     {"--speeds", "no value"});
  expect_input_error(
      [&] {
        sweep_cases_of_values(base, speed, {0.3, 0.4, 0.3}, "--speeds");
      },
      {"--speeds", "0.3 is listed twice"});
  expect_input_error(
      [&] {
        sweep_cases_of_values(base, speed, {0.3, 12}, "--speeds");
      },
      {"--speeds", "protocol.lift_speed", "out of range"});
  expect_input_error([&] { sweep_cases_of_values(base, "protocol.lift_sped", {0.3}, "--x"); },
                     {"--x", "unknown scenario key 'protocol.lift_sped'"});
  expect_input_error([&] { sweep_cases_of_values(base, "contact.rolling", {1}, "--x"); },
                     {"--x", "contact.rolling", "not a number"});
  std::vector<double> many;
  for (int k = 1; k <= kMaxSweepValues + 1; ++k) many.push_back(0.001 * k);
  expect_input_error([&] { sweep_cases_of_values(base, speed, many, "--speeds"); },
                     {"--speeds", "more than 1000 values"});
}

TEST(SweepDefinition, DefinitionJsonHoldsWhatMakesTwoSweepsTheSame) {
  const std::vector<SweepAxis> axes{parse_sweep_axis("pairs.pellet-steel.mu_s=0.1:0.3:0.1")};
  const std::vector<std::string> set{"output.vtk=false"};
  const Scenario base = load_scenario("P-Steel", set);
  const auto a = sweep_definition_json("P-Steel", set, base, axes, 3);
  EXPECT_EQ(a, sweep_definition_json("P-Steel", set, base, axes, 3));
  EXPECT_NE(a, sweep_definition_json("P-Steel", set, base, axes, 4));
  EXPECT_EQ(a["vary"][0]["key"], "pairs.pellet-steel.mu_s");
  EXPECT_EQ(a["vary"][0]["step"], 0.1);
  EXPECT_EQ(a["first_seed"], base.seed);
  // The scenario as it resolved, so that the same name resolving otherwise is another sweep.
  EXPECT_EQ(a["resolved_scenario"], scenario_to_json(base));
  EXPECT_EQ(a["resolved_scenario"]["output"]["vtk"], false);
  Scenario changed = base;
  changed.contact.rolling = "cdt";
  EXPECT_NE(a, sweep_definition_json("P-Steel", set, changed, axes, 3));
}

}  // namespace
}  // namespace repose
