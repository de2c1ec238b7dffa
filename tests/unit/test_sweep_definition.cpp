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

TEST(SweepDefinition, DefinitionJsonHoldsWhatMakesTwoSweepsTheSame) {
  const std::vector<SweepAxis> axes{parse_sweep_axis("pairs.pellet-steel.mu_s=0.1:0.3:0.1")};
  const auto a = sweep_definition_json("P-Steel", {"output.vtk=false"}, axes, 3, 1);
  EXPECT_EQ(a, sweep_definition_json("P-Steel", {"output.vtk=false"}, axes, 3, 1));
  EXPECT_NE(a, sweep_definition_json("P-Steel", {"output.vtk=false"}, axes, 4, 1));
  EXPECT_EQ(a["vary"][0]["key"], "pairs.pellet-steel.mu_s");
  EXPECT_EQ(a["vary"][0]["step"], 0.1);
}

}  // namespace
}  // namespace repose
