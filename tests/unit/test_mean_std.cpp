// The mean and sample standard deviation: n - 1, non-finite values left out, too few values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "numerics/mean_std.hpp"

namespace repose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(MeanStd, SampleStandardDeviation) {
  const MeanStd m = mean_std(std::vector<double>{1, 2, 3, 4});
  EXPECT_EQ(m.count, 4);
  EXPECT_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(5.0 / 3.0));  // sum of squares 5 over n - 1 = 3
}

TEST(MeanStd, NonFiniteValuesAreLeftOut) {
  const MeanStd m = mean_std(std::vector<double>{kNaN, 1, kInf, 3, -kInf});
  EXPECT_EQ(m.count, 2);
  EXPECT_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(2.0));
}

TEST(MeanStd, FewerThanTwoValues) {
  const MeanStd none = mean_std(std::vector<double>{});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.std));
  const MeanStd only_nan = mean_std(std::vector<double>{kNaN, kNaN});
  EXPECT_EQ(only_nan.count, 0);
  EXPECT_TRUE(std::isnan(only_nan.mean) && std::isnan(only_nan.std));
  const MeanStd one = mean_std(std::vector<double>{kNaN, 31.5});
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.mean, 31.5);
  EXPECT_TRUE(std::isnan(one.std));
}

TEST(MeanStd, CentredFarFromZero) {
  // A raw sum of squares (1e18 each) minus n mean^2 would keep nothing of the spread 1.
  const MeanStd m = mean_std(std::vector<double>{1e9 + 1, 1e9 + 2, 1e9 + 3});
  EXPECT_EQ(m.mean, 1e9 + 2);
  EXPECT_EQ(m.std, 1.0);
}

}  // namespace
}  // namespace repose
