// A tiny speed study end to end, through its sweep folder: runs in parallel give exactly what
// each run gives alone (a study is as reproducible as its runs), the summary is built from
// them, and a rerun after a lost run folder runs only that one and gives the same study.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/scenario_toml.hpp"
#include "pile/protocol.hpp"
#include "study/speed_study.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

TEST(SpeedStudyRun, ParallelRunsEqualSingleRunsAndAResumeRunsOnlyWhatIsMissing) {
  const fs::path dir =
      fs::temp_directory_path() / ("repose-speed-study-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scenario base = load_scenario(
      "P-Steel", {"sample.count=150", "container.kind=cylinder", "container.inner_diameter=0.08",
                  "container.height=0.15", "protocol.final_time=1.0", "output.vtk=false"});
  SpeedStudyOptions o;
  o.speeds = {0.2, 0.6};
  o.seeds = 2;
  o.jobs = 2;
  const SpeedStudyPlan plan = plan_speed_study(base, o, dir.string());
  SweepRunSummary s;
  int reported = 0;
  const SpeedStudyResult r = run_speed_study(
      plan, o, [&](const SpeedRun&, const SweepProgress&) { ++reported; }, &s);
  EXPECT_EQ(reported, 4);
  EXPECT_EQ(s.ran, 4);
  ASSERT_EQ(r.runs.size(), 4u);
  for (const auto& run : r.runs) ASSERT_TRUE(run.ok) << run.error;
  // The third run (speed 0.6, first seed) again on its own, one thread.
  Scenario alone_scenario = base;
  alone_scenario.protocol.lift_speed = 0.6;
  const PileResult alone = simulate_pile(alone_scenario);
  EXPECT_EQ(r.runs[2].speed, 0.6);
  EXPECT_EQ(r.runs[2].seed, base.seed);
  EXPECT_EQ(r.runs[2].angle_mean, alone.measurement.angle_mean);  // read back from result.json
  EXPECT_EQ(r.runs[2].folder, (dir / "cases" / "c0001" / std::to_string(base.seed)).string());
  EXPECT_TRUE(fs::exists(dir / "cases" / "c0001" / std::to_string(base.seed) / "final.csv"));
  // Two seeds differ; the summary is over both.
  EXPECT_NE(r.runs[0].angle_mean, r.runs[1].angle_mean);
  EXPECT_DOUBLE_EQ(r.speeds[0].angle_mean, 0.5 * (r.runs[0].angle_mean + r.runs[1].angle_mean));
  EXPECT_EQ(r.speeds_in_band, 2);

  // One run's folder lost: the rerun runs it alone and the study comes out the same.
  fs::remove_all(r.runs[1].folder);
  reported = 0;
  const SpeedStudyResult again = run_speed_study(
      plan, o, [&](const SpeedRun&, const SweepProgress&) { ++reported; }, &s);
  EXPECT_EQ(reported, 1);
  EXPECT_EQ(s.skipped, 3);
  EXPECT_EQ(s.ran, 1);
  ASSERT_EQ(again.runs.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(again.runs[k].angle_mean, r.runs[k].angle_mean);
  EXPECT_EQ(again.spread, r.spread);
  EXPECT_EQ(again.trend, r.trend);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace repose
