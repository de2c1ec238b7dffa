// A lab angle under a condition: the text --target takes, and the scenario under it, refused
// where the key does not exist, its value is out of range, or nothing changes.
#include <gtest/gtest.h>

#include <functional>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "pile/scenario_keys.hpp"
#include "study/lab_condition.hpp"

namespace repose {
namespace {

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LabCondition, AnAngleAloneIsTheScenarioAsGiven) {
  const LabCondition c = parse_lab_condition("17.68");
  EXPECT_DOUBLE_EQ(c.angle, 17.68);
  EXPECT_TRUE(c.overrides.empty());
  EXPECT_EQ(c.name(), "");
}

TEST(LabCondition, AnAngleAtKeysSetsThem) {
  const LabCondition c = parse_lab_condition("19.6@protocol.lift_speed=0.1,sample.count=3000");
  EXPECT_DOUBLE_EQ(c.angle, 19.6);
  EXPECT_EQ(c.overrides,
            (std::vector<std::string>{"protocol.lift_speed=0.1", "sample.count=3000"}));
  EXPECT_EQ(c.name(), "protocol.lift_speed=0.1,sample.count=3000");
  const Scenario base = load_scenario("P-Steel");
  const Scenario s = scenario_under(base, c);
  EXPECT_DOUBLE_EQ(scenario_number(s, "protocol.lift_speed"), 0.1);
  EXPECT_DOUBLE_EQ(scenario_number(s, "sample.count"), 3000);
  EXPECT_DOUBLE_EQ(scenario_number(s, "pairs.pellet-steel.mu_s"),
                   scenario_number(base, "pairs.pellet-steel.mu_s"));
}

TEST(LabCondition, BadTextIsRefusedNamingTheOptionAndTheText) {
  EXPECT_NE(refusal([] {
              parse_lab_condition("x@protocol.lift_speed=0.1");
            }).find("--target 'x@protocol.lift_speed=0.1': the angle 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_lab_condition("95"); }).find("in (0, 90)"), std::string::npos);
  EXPECT_NE(refusal([] { parse_lab_condition("19.6@"); }).find("give the condition after '@'"),
            std::string::npos);
  EXPECT_NE(refusal([] {
              parse_lab_condition("19.6@protocol.lift_speed");
            }).find("'protocol.lift_speed' is not KEY=VALUE"),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_lab_condition("19.6@a=1,"); }).find("'' is not KEY=VALUE"),
            std::string::npos);
}

TEST(LabCondition, AConditionMustExistBeInRangeAndChangeSomething) {
  const Scenario base = load_scenario("P-Steel");
  const std::string unknown =
      refusal([&] { scenario_under(base, parse_lab_condition("19.6@protocol.lift_sped=0.1")); });
  EXPECT_EQ(unknown.rfind("--target '19.6@protocol.lift_sped=0.1': ", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("protocol.lift_sped"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("lift_speed"), std::string::npos) << unknown;  // the nearest name
  const std::string range =
      refusal([&] { scenario_under(base, parse_lab_condition("19.6@protocol.lift_speed=-1")); });
  EXPECT_NE(range.find("protocol.lift_speed"), std::string::npos) << range;
  EXPECT_NE(range.find("allowed"), std::string::npos) << range;
  const std::string same =
      refusal([&] { scenario_under(base, parse_lab_condition("17.7@protocol.lift_speed=0.4")); });
  EXPECT_NE(same.find("--target '17.7@protocol.lift_speed=0.4': the condition leaves the "
                      "scenario as it is"),
            std::string::npos)
      << same;
}

}  // namespace
}  // namespace repose
