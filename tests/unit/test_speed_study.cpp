// The lifting-speed study's pieces: speed lists, the sweep jobs it makes, its definition,
// runs read back from their folders, and its summary (per-speed means over seeds and the
// spread over the 0.2-0.7 m/s band).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/scenario_toml.hpp"
#include "study/speed_study.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

namespace fs = std::filesystem;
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

TEST(SpeedStudy, PlanHasACasePerSpeedAndAJobPerSeed) {
  const Scenario base = load_scenario("P-Steel", {"seed=10"});
  SpeedStudyOptions o;
  o.speeds = {0.4, 0.1};  // listed, not a range: the order given is kept
  o.seeds = 3;
  const SpeedStudyPlan p = plan_speed_study(base, o, "out/study");
  ASSERT_EQ(p.cases.size(), 2u);
  EXPECT_EQ(p.cases[0].scenario.protocol.lift_speed, 0.4);
  EXPECT_EQ(p.cases[1].scenario.protocol.lift_speed, 0.1);
  ASSERT_EQ(p.jobs.size(), 6u);
  EXPECT_EQ(p.jobs[0].seed, 10u);
  EXPECT_EQ(p.jobs[2].seed, 12u);
  EXPECT_EQ(p.jobs[3].case_index, 1u);
  EXPECT_EQ(p.jobs[3].seed, 10u);
  EXPECT_EQ(p.jobs[4].folder, "out/study/cases/c0001/11");
  o.seeds = 0;
  expect_input_error([&] { plan_speed_study(base, o, "out"); }, {"--seeds", "[1, 1000]"});
  o.seeds = 1;
  o.speeds = {0.3, 0.3};
  expect_input_error([&] { plan_speed_study(base, o, "out"); }, {"--speeds", "listed twice"});
  o.speeds = {0.3, 11};  // parse_speed_list takes any positive speed; the scenario does not
  expect_input_error([&] { plan_speed_study(base, o, "out"); },
                     {"--speeds", "protocol.lift_speed", "out of range"});
}

TEST(SpeedStudy, DefinitionChangesWithWhatTheRunsAre) {
  const Scenario base = load_scenario("P-Steel");
  SpeedStudyOptions o;
  o.speeds = {0.3, 0.6};
  const nlohmann::json d = speed_study_definition_json("P-Steel", {}, base, o);
  EXPECT_EQ(d["command"], "speed-study");
  EXPECT_EQ(d["speeds"], nlohmann::json({0.3, 0.6}));
  EXPECT_EQ(d, speed_study_definition_json("P-Steel", {}, base, o));
  SpeedStudyOptions other = o;
  other.jobs = 7;  // how many at a time changes no run
  other.band_low = 0.1;
  EXPECT_EQ(d, speed_study_definition_json("P-Steel", {}, base, other));
  other.speeds = {0.6, 0.3};  // the same speeds in another order are other cases
  EXPECT_NE(d, speed_study_definition_json("P-Steel", {}, base, other));
  other = o;
  other.seeds = 3;
  EXPECT_NE(d, speed_study_definition_json("P-Steel", {}, base, other));
  const Scenario changed = load_scenario("P-Steel", {"seed=5"});
  EXPECT_NE(d, speed_study_definition_json("P-Steel", {}, changed, o));
}

// A run read back from the folder run_sweep wrote: the fields of result.json the study uses.
TEST(SpeedStudy, RunsAreReadFromTheirFolders) {
  const fs::path dir =
      fs::temp_directory_path() / ("repose_speed_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "done");
  std::ofstream(dir / "done" / "result.json")
      << R"({"angle": {"mean": 31.25, "std": 0.5}, "image": {"angle": {"mean": 30.5}},)"
      << R"( "wall_seconds": 12.5, "warnings": ["slow", "tilted"]})";
  const SpeedRun run = speed_run_of_job({0, 7, (dir / "done").string()}, 0.3, "");
  EXPECT_TRUE(run.ok);
  EXPECT_EQ(run.speed, 0.3);
  EXPECT_EQ(run.seed, 7u);
  EXPECT_EQ(run.angle_mean, 31.25);
  EXPECT_EQ(run.angle_std, 0.5);
  EXPECT_EQ(run.image_angle_mean, 30.5);
  EXPECT_EQ(run.wall_seconds, 12.5);
  EXPECT_EQ(run.warnings, (std::vector<std::string>{"slow", "tilted"}));
  EXPECT_EQ(run.folder, (dir / "done").string());
  // No silhouettes (the image holds an error) and an undefined angle: NaN, still a run.
  fs::create_directories(dir / "no-image");
  std::ofstream(dir / "no-image" / "result.json")
      << R"({"angle": {"mean": null, "std": null}, "image": {"error": "no silhouettes"},)"
      << R"( "wall_seconds": 1})";
  const SpeedRun bare = speed_run_of_job({0, 8, (dir / "no-image").string()}, 0.3, "");
  EXPECT_TRUE(bare.ok);
  EXPECT_TRUE(std::isnan(bare.angle_mean));
  EXPECT_TRUE(std::isnan(bare.image_angle_mean));
  // No folder: a failed run with the error it had.
  const SpeedRun failed =
      speed_run_of_job({1, 9, (dir / "missing").string()}, 0.6, "the pile left the domain");
  EXPECT_FALSE(failed.ok);
  EXPECT_EQ(failed.error, "the pile left the domain");
  EXPECT_TRUE(std::isnan(failed.angle_mean));
  fs::remove_all(dir);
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
