// The lifting-speed study's pieces: speed lists, the scenarios it makes, and its summary
// (per-speed means over seeds and the spread over the 0.2-0.7 m/s band).
#include <gtest/gtest.h>

#include <cmath>

#include "io/scenario_toml.hpp"
#include "study/speed_study.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

TEST(SpeedStudy, SpeedListsFromRangesAndCommas) {
  const auto r = parse_speed_list("0.1:0.7:0.1", "--speeds");
  ASSERT_EQ(r.size(), 7u);
  for (int k = 0; k < 7; ++k) EXPECT_DOUBLE_EQ(r[k], 0.1 * (k + 1));
  EXPECT_EQ(r[2], 0.3);  // exactly, not 0.30000000000000004
  EXPECT_EQ(parse_speed_list("0.4", "--speeds"), std::vector<double>{0.4});
  EXPECT_EQ(parse_speed_list("0.2,0.5", "--speeds"), (std::vector<double>{0.2, 0.5}));
  for (const char* bad : {"", "0.1:0.7", "0.7:0.1:0.1", "0.1:0.7:0", "a,b", "0.2,", "-0.1,0.2",
                          "0.1:1000:0.0001", "0.1:0.7:0.1:0.2"})
    expect_input_error([&] { parse_speed_list(bad, "--speeds"); }, {"--speeds"});
}

TEST(SpeedStudy, ScenariosCoverSpeedsAndSeeds) {
  const Scenario base = load_scenario("P-Steel", {"seed=10"});
  SpeedStudyOptions o;
  o.speeds = {0.1, 0.4};
  o.seeds = 3;
  const auto s = speed_study_scenarios(base, o);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].protocol.lift_speed, 0.1);
  EXPECT_EQ(s[0].seed, 10u);
  EXPECT_EQ(s[2].seed, 12u);
  EXPECT_EQ(s[3].protocol.lift_speed, 0.4);
  EXPECT_EQ(s[3].seed, 10u);
  o.seeds = 0;
  expect_input_error([&] { speed_study_scenarios(base, o); }, {"--seeds", "[1, 1000]"});
}

TEST(SpeedStudy, SummaryMeansOverSeedsAndSpreadInTheBand) {
  SpeedStudyOptions o;
  o.speeds = {0.1, 0.2, 0.5, 0.7};
  std::vector<SpeedRun> runs;
  auto add = [&](double v, std::uint64_t seed, double angle, bool ok = true) {
    SpeedRun r;
    r.speed = v;
    r.seed = seed;
    r.angle_mean = angle;
    r.image_angle_mean = angle + (seed == 1 ? 1.0 : 0.0);  // silhouettes: seed 1 one degree up
    r.ok = ok;
    runs.push_back(r);
  };
  add(0.1, 1, 40.0);  // outside the band: does not count in the spread
  add(0.1, 2, 42.0);
  add(0.2, 1, 30.0);
  add(0.2, 2, 32.0);
  add(0.5, 1, 30.5);
  add(0.5, 2, NAN, false);  // a failed run is left out of the mean
  add(0.7, 1, 30.0);
  add(0.7, 2, 31.0);
  const SpeedStudyResult r = summarise_speed_runs(runs, o);
  ASSERT_EQ(r.speeds.size(), 4u);
  EXPECT_DOUBLE_EQ(r.speeds[0].angle_mean, 41.0);
  EXPECT_DOUBLE_EQ(r.speeds[0].angle_std, std::sqrt(2.0));
  EXPECT_EQ(r.speeds[2].runs, 1);
  EXPECT_DOUBLE_EQ(r.speeds[2].angle_mean, 30.5);
  EXPECT_TRUE(std::isnan(r.speeds[2].angle_std));
  EXPECT_EQ(r.speeds_in_band, 3);
  EXPECT_DOUBLE_EQ(r.spread, 31.0 - 30.5);  // means 31, 30.5, 30.5
  EXPECT_DOUBLE_EQ(r.speeds[1].image_angle_mean, 31.5);
  EXPECT_DOUBLE_EQ(r.image_spread, 31.5 - 31.0);  // image means 31.5, 31.5 (seed 1 only), 31
}

TEST(SpeedStudy, TrendIsTheLeastSquaresChangeAcrossTheBand) {
  SpeedStudyOptions o;
  o.speeds = {0.2, 0.45, 0.7};
  std::vector<SpeedRun> runs;
  // angle = 30 - 4 v, plus +-0.5 that cancels within each speed: slope exactly -4, so the
  // change over 0.2-0.7 is -2 with a standard error from the residuals.
  for (double v : o.speeds)
    for (double e : {-0.5, 0.5}) {
      SpeedRun r;
      r.speed = v;
      r.ok = true;
      r.angle_mean = 30 - 4 * v + e;
      runs.push_back(r);
    }
  const SpeedStudyResult r = summarise_speed_runs(runs, o);
  EXPECT_NEAR(r.trend, -2.0, 1e-12);
  // Residuals +-0.5 (6 runs, 4 degrees of freedom), sxx = 2 (0.25^2 * 4) = 0.25.
  EXPECT_NEAR(r.trend_se, std::sqrt(6 * 0.25 / 4 / 0.25) * 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(r.image_trend));  // no silhouette angles given
}

}  // namespace
}  // namespace repose
