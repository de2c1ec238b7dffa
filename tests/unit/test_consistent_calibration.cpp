// The plumbing of a consistent calibration on the study's presets: which pairs a group's test
// touches, the set applied to a scenario (its own pair left alone), and the order the groups
// are run in after the first pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/scenario_toml.hpp"
#include "pile/scenario_keys.hpp"
#include "study/calibration_runs.hpp"
#include "study/consistent_calibration.hpp"
#include "study/sweep_definition.hpp"

namespace repose {
namespace {

GroupCalibrationRequest request(const std::string& group) {
  GroupCalibrationRequest r;
  r.base = load_scenario(group);
  r.settings.pair = varied_pair_prefix(r.base);
  r.record.group = group;
  return r;
}

TEST(ConsistentCalibration, AGroupsTestTouchesThePairsOfItsSampleBaseAndContainer) {
  // Every preset holds all seven pairs; P-Steel's pile touches only pellet and steel.
  const std::vector<MaterialPair> p_steel = pairs_in_test(load_scenario("P-Steel"));
  EXPECT_EQ(p_steel, (std::vector<MaterialPair>{{"pellet", "pellet"}, {"pellet", "steel"}}));
  std::vector<MaterialPair> p_c = pairs_in_test(load_scenario("P-C"));
  std::sort(p_c.begin(), p_c.end());
  EXPECT_EQ(p_c, (std::vector<MaterialPair>{{"coke", "coke"},
                                            {"coke", "pellet"},
                                            {"coke", "steel"},
                                            {"pellet", "pellet"},
                                            {"pellet", "steel"}}));
}

TEST(ConsistentCalibration, TheSetSetsEveryPairButTheGroupsOwn) {
  const Scenario s = load_scenario("P-P");
  PairSet set;
  set[{"pellet", "pellet"}] = {"P-P", "pairs.pellet-pellet", 0.3, 0.2};
  set[{"pellet", "steel"}] = {"P-Steel", "pairs.pellet-steel", 0.25, 0.125};
  set[{"coke", "pellet"}] = {"P-C", "pairs.pellet-coke", 0.45, 0.35};
  const Scenario with = with_pair_set(s, set, {"pellet", "pellet"});
  EXPECT_EQ(scenario_number(with, "pairs.pellet-pellet.mu_s"),
            scenario_number(s, "pairs.pellet-pellet.mu_s"));  // its own, left alone
  EXPECT_EQ(scenario_number(with, "pairs.pellet-steel.mu_s"), 0.25);
  EXPECT_EQ(scenario_number(with, "pairs.pellet-steel.mu_r"), 0.125);
  // A pair the scenario holds is set whether or not its test touches it (either order).
  EXPECT_EQ(scenario_number(with, "pairs.coke-pellet.mu_r"), 0.35);
  // The whole set, own pair included, with an empty own pair.
  EXPECT_EQ(scenario_number(with_pair_set(s, set, {}), "pairs.pellet-pellet.mu_s"), 0.3);
}

TEST(ConsistentCalibration, PilePairsComeFirstThenTheGroupsTouchingFewestOthers) {
  std::vector<GroupCalibrationRequest> r;
  for (const char* g : {"P-C", "P-Steel", "P-P", "C-Steel", "C-C"}) r.push_back(request(g));
  std::vector<std::string> order;
  for (std::size_t k : dependence_order(r)) order.push_back(r[k].record.group);
  // P-P and C-C calibrate a material's own pair; P-Steel and C-Steel touch one other group's
  // pair, P-C four (pellet-pellet, pellet-steel, coke-coke, coke-steel).
  EXPECT_EQ(order, (std::vector<std::string>{"P-P", "C-C", "P-Steel", "C-Steel", "P-C"}));
  // A later pass re-chooses the groups that depend on the pile pairs first, then checks the
  // pile groups under the pairs those moved.
  order.clear();
  for (std::size_t k : later_pass_order(r)) order.push_back(r[k].record.group);
  EXPECT_EQ(order, (std::vector<std::string>{"P-Steel", "C-Steel", "P-C", "P-P", "C-C"}));
}

TEST(ConsistentCalibration, TheSetAsTomlReadsBackWithTheCalibratedValues) {
  ConsistentCalibration c;
  for (const char* g : {"P-P", "P-Steel"}) {
    GroupCalibration cal;
    cal.request = request(g);
    c.groups.push_back(cal);
  }
  c.set[{"pellet", "pellet"}] = {"P-P", "pairs.pellet-pellet", 0.45, 0.3};
  c.set[{"pellet", "steel"}] = {"P-Steel", "pairs.pellet-steel", 0.275, 0.1};
  const std::string text = pair_set_toml(c);
  // Pasted over a preset's tables, the set's pairs take its values and the rest stay.
  const Scenario pasted = parse_scenario(text, "set.toml", {}, ScenarioChecks::each_key);
  EXPECT_EQ(scenario_number(pasted, "pairs.pellet-pellet.mu_s"), 0.45);
  EXPECT_EQ(scenario_number(pasted, "pairs.pellet-steel.mu_r"), 0.1);
  EXPECT_EQ(scenario_number(pasted, "pairs.sinter-sinter.mu_s"),
            scenario_number(load_scenario("P-Steel"), "pairs.sinter-sinter.mu_s"));
  EXPECT_NE(text.find("pellet-pellet (P-P)"), std::string::npos);
}

}  // namespace
}  // namespace repose
