// A tiny speed study end to end: runs in parallel give exactly what each run gives alone
// (a study is as reproducible as its runs), and the summary is built from them.
#include <gtest/gtest.h>

#include "io/scenario_toml.hpp"
#include "pile/protocol.hpp"
#include "study/speed_study.hpp"

namespace repose {
namespace {

TEST(SpeedStudyRun, ParallelRunsEqualSingleRuns) {
  const Scenario base = load_scenario(
      "P-Steel", {"sample.count=150", "container.kind=cylinder", "container.inner_diameter=0.08",
                  "container.height=0.15", "protocol.final_time=1.0"});
  SpeedStudyOptions o;
  o.speeds = {0.2, 0.6};
  o.seeds = 2;
  o.jobs = 2;
  std::vector<RunOutcome> outcomes;
  const SpeedStudyResult r = run_speed_study(base, o, {}, &outcomes);
  ASSERT_EQ(r.runs.size(), 4u);
  for (const auto& run : r.runs) ASSERT_TRUE(run.ok) << run.error;
  // The third run (speed 0.6, first seed) again on its own, one thread.
  Scenario s = base;
  s.protocol.lift_speed = 0.6;
  const PileResult alone = simulate_pile(s);
  EXPECT_EQ(r.runs[2].speed, 0.6);
  EXPECT_EQ(r.runs[2].seed, base.seed);
  EXPECT_EQ(r.runs[2].angle_mean, alone.measurement.angle_mean);
  EXPECT_EQ(outcomes[2].result.steps, alone.steps);
  // Two seeds differ; the summary is over both.
  EXPECT_NE(r.runs[0].angle_mean, r.runs[1].angle_mean);
  EXPECT_DOUBLE_EQ(r.speeds[0].angle_mean, 0.5 * (r.runs[0].angle_mean + r.runs[1].angle_mean));
  EXPECT_EQ(r.speeds_in_band, 2);
}

}  // namespace
}  // namespace repose
