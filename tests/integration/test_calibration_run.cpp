// A calibration end to end through the library on a small pile: a 2 x 2 sweep of the varied
// pair with replicates, the surface through it, a choice that obeys rule a and lies in the
// region, its verification with fresh seeds; then the verification again finds its runs and
// repeats none, and gives the same numbers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/scenario_toml.hpp"
#include "study/calibration_runs.hpp"
#include "study/sweep_definition.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

TEST(CalibrationRun, SweepFitChoiceAndVerificationOfASmallPile) {
  const fs::path dir =
      fs::temp_directory_path() / ("repose-calibration-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scenario base =
      load_scenario("P-Steel", {"sample.count=150", "container.inner_diameter=0.08",
                                "protocol.final_time=0.3", "output.vtk=false"});
  const std::string pair = varied_pair_prefix(base);
  const std::vector<SweepCase> cases = sweep_cases(
      base,
      {parse_sweep_axis(pair + ".mu_s=0.2:0.5:0.3"), parse_sweep_axis(pair + ".mu_r=0.1:0.4:0.3")});
  ASSERT_EQ(cases.size(), 4u);
  const std::vector<SweepJob> jobs = sweep_jobs((dir / "sweep").string(), cases, 2, 1);
  ASSERT_EQ(jobs.size(), 8u);
  const SweepRunSummary ran = run_sweep(cases, jobs, 2, {});
  ASSERT_EQ(ran.failed, 0);

  CalibrationSettings settings;
  settings.pair = pair;
  settings.box = {0.2, 0.5, 0.1, 0.4};
  settings.verification_replicates = 2;
  settings.jobs = 2;
  // The target: the sweep's own mean over its four points, so the band crosses the box.
  const CalibrationData data = calibration_data(cases, jobs, pair);
  ASSERT_EQ(data.angle.size(), 8u);
  double mean = 0;
  for (const Observation& o : data.angle) mean += o.value / data.angle.size();
  settings.target = {mean, 0.5, 10, 1.0};

  const CalibrationOutcome o = analyse_sweep_runs(cases, jobs, settings);
  EXPECT_EQ(o.simulations, 8);
  EXPECT_EQ(o.analysis.fit.points, 4);
  EXPECT_EQ(o.analysis.fit.noise_dof, 4);  // four points of two replicates each
  ASSERT_NE(o.analysis.choice(), nullptr);
  const Candidate& c = *o.analysis.choice();
  EXPECT_EQ(c.rule_a, std::optional<bool>(true));
  EXPECT_GT(c.mu_s, c.mu_r);
  EXPECT_NEAR(c.angle.mean, mean, 1.0 + 1.96 * c.angle.sd);
  EXPECT_FALSE(o.analysis.region.empty());
  EXPECT_FALSE(o.analysis.iso.empty());

  const Verification v =
      run_verification(base, c.mu_s, c.mu_r, settings, (dir / "verification").string(), {});
  EXPECT_EQ(v.angle.n, 2);
  EXPECT_EQ(v.seeds, (std::vector<std::uint64_t>{1001, 1002}));
  EXPECT_EQ(v.failed, 0);
  EXPECT_LE(v.angle.ci95_low, v.angle.mean);
  EXPECT_GE(v.angle.ci95_high, v.angle.mean);
  // Once more: its runs are found on disk, none runs again, the numbers are the same.
  int runs = 0;
  const Verification again = run_verification(
      base, c.mu_s, c.mu_r, settings, (dir / "verification").string(),
      [&](const std::string& line) { runs += line.find(": ok") != std::string::npos; });
  EXPECT_EQ(runs, 0);
  EXPECT_EQ(again.angle.values, v.angle.values);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace repose
