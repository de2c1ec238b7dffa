// Replicates: their seeds, the statistics of an angle over them, and Student's t quantile
// behind the 95 % interval.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/errors.hpp"
#include "io/scenario_toml.hpp"
#include "numerics/student_t.hpp"
#include "study/replicates.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

TEST(StudentT, QuantilesOfTheTables) {
  // Two-sided 95 % points: t(0.975, nu).
  EXPECT_NEAR(student_t_95(1), 12.706205, 1e-4);
  EXPECT_NEAR(student_t_95(2), 4.302653, 1e-5);
  EXPECT_NEAR(student_t_95(9), 2.262157, 1e-5);
  EXPECT_NEAR(student_t_95(30), 2.042272, 1e-5);
  EXPECT_NEAR(student_t_95(31), 2.039513, 1e-5);  // the expansion takes over here
  EXPECT_NEAR(student_t_95(40), 2.021075, 1e-5);
  EXPECT_NEAR(student_t_95(60), 2.000298, 1e-5);
  EXPECT_NEAR(student_t_95(120), 1.979930, 1e-5);
  EXPECT_NEAR(student_t_95(100000), 1.959985, 1e-5);
  EXPECT_TRUE(std::isnan(student_t_95(0)));
  for (int nu = 1; nu < 200; ++nu) EXPECT_GT(student_t_95(nu), student_t_95(nu + 1)) << nu;
}

TEST(AngleStatistic, MeanSemSeedStdAndInterval) {
  const AngleStatistic a = angle_statistic({18.0, 20.0, 19.0, 21.0, NAN});
  EXPECT_EQ(a.n, 4);
  EXPECT_EQ(a.values.size(), 5u);  // the unmeasured one is kept, not counted
  EXPECT_DOUBLE_EQ(a.mean, 19.5);
  EXPECT_NEAR(a.seed_std, std::sqrt(5.0 / 3.0), 1e-14);
  EXPECT_NEAR(a.sem, std::sqrt(5.0 / 3.0) / 2.0, 1e-14);
  EXPECT_NEAR(a.ci95_high - a.mean, 3.182446 * a.sem, 1e-5);
  EXPECT_NEAR(a.mean - a.ci95_low, 3.182446 * a.sem, 1e-5);

  const AngleStatistic one = angle_statistic({17.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 17.0);
  EXPECT_TRUE(std::isnan(one.sem) && std::isnan(one.seed_std) && std::isnan(one.ci95_low));
  EXPECT_TRUE(std::isnan(angle_statistic({}).mean));
}

TEST(Replicates, SeedsFollowTheScenarioSeed) {
  Scenario s = load_scenario("P-Steel", {"seed=41"});
  const auto r = replicate_scenarios(s, 3);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].seed, 41u);
  EXPECT_EQ(r[2].seed, 43u);
  EXPECT_EQ(r[2].protocol.lift_speed, s.protocol.lift_speed);  // nothing else changes
  testing::expect_input_error([&] { replicate_scenarios(s, 0); },
                              {"--replicates = 0", "[1, 1000]"});
  testing::expect_input_error([&] { replicate_scenarios(s, 1001); }, {"--replicates = 1001"});
  s.seed = static_cast<std::uint64_t>(INT64_MAX) - 1;
  testing::expect_input_error([&] { replicate_scenarios(s, 5); }, {"key 'seed'", "5 replicates"});
}

}  // namespace
}  // namespace repose
