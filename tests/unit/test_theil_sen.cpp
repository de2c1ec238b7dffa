// The Theil–Sen line: exact on a line, unmoved by a minority of wild points, and its edges.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "numerics/theil_sen.hpp"

namespace repose {
namespace {

TEST(TheilSen, ExactOnALine) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1, 3, 5, 7, 9};
  const RobustLine f = fit_theil_sen(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_DOUBLE_EQ(f.intercept, 1.0);
  EXPECT_EQ(f.count, 5);
}

TEST(TheilSen, AFifthOfWildPointsDoesNotMoveIt) {
  std::vector<double> x, y;
  for (int k = 0; k < 20; ++k) {
    x.push_back(k);
    y.push_back(k % 5 == 0 ? 100.0 + k : 0.5 - 0.25 * k);  // every fifth point far above
  }
  const RobustLine f = fit_theil_sen(x, y);
  EXPECT_NEAR(f.slope, -0.25, 1e-12);
  EXPECT_NEAR(f.intercept, 0.5, 1e-12);
}

TEST(TheilSen, MedianOfOddEvenAndEmpty) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(TheilSen, NoSpreadInXIsInvalidAndLengthsMustMatch) {
  EXPECT_FALSE(fit_theil_sen(std::vector<double>{2, 2, 2}, std::vector<double>{1, 2, 3}).valid);
  EXPECT_FALSE(fit_theil_sen(std::vector<double>{}, std::vector<double>{}).valid);
  EXPECT_THROW(fit_theil_sen(std::vector<double>{1, 2}, std::vector<double>{1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace repose
