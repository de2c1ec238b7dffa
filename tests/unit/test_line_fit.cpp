// The least-squares line: exact lines, known residuals, centred sums far from 0, and the
// cases with too few points or no spread in x.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "numerics/line_fit.hpp"

namespace repose {
namespace {

TEST(LineFit, ExactLineHasNoResiduals) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{3, 1, -1, -3, -5};  // y = 3 - 2 x
  const LineFit f = fit_line(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.count, 5);
  EXPECT_EQ(f.slope, -2.0);
  EXPECT_EQ(f.intercept, 3.0);
  EXPECT_EQ(f.mean_x, 2.0);
  EXPECT_EQ(f.mean_y, -1.0);
  EXPECT_EQ(f.residual_rms, 0.0);
  EXPECT_EQ(f.residual_sd, 0.0);
  EXPECT_EQ(f.slope_se, 0.0);
}

TEST(LineFit, ResidualsAndStandardError) {
  // Mean (1.5, 1), sum (x - mx)^2 = 5, sum (x - mx)(y - my) = 3: slope 0.6, intercept 0.1,
  // residuals -0.1, 0.3, -0.3, 0.1 (sum of squares 0.2, 2 degrees of freedom).
  const std::vector<double> x{0, 1, 2, 3}, y{0, 1, 1, 2};
  const LineFit f = fit_line(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_DOUBLE_EQ(f.slope, 0.6);
  EXPECT_NEAR(f.intercept, 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(f.residual_rms, std::sqrt(0.2 / 4));
  EXPECT_DOUBLE_EQ(f.residual_sd, std::sqrt(0.2 / 2));
  EXPECT_DOUBLE_EQ(f.slope_se, std::sqrt(0.2 / 2 / 5));
}

TEST(LineFit, CentredSumsKeepTheDigitsFarFromZero) {
  // x = 1e9 + k: raw sums (n sum x^2 - (sum x)^2 ~ 1e19 - 1e19) would keep no digit of the
  // spread; with the means subtracted first every step here is exact.
  std::vector<double> x, y;
  for (int k = 0; k < 5; ++k) x.push_back(1e9 + k), y.push_back(7 + 0.5 * k);
  const LineFit f = fit_line(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.slope, 0.5);
  EXPECT_EQ(f.intercept, 7 - 0.5e9);
  EXPECT_EQ(f.residual_sd, 0.0);
}

TEST(LineFit, TwoPointsHaveALineButNoStandardError) {
  const std::vector<double> x{1, 3}, y{2, 6};
  const LineFit f = fit_line(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.slope, 2.0);
  EXPECT_EQ(f.intercept, 0.0);
  EXPECT_EQ(f.residual_rms, 0.0);
  EXPECT_TRUE(std::isnan(f.residual_sd));
  EXPECT_TRUE(std::isnan(f.slope_se));
}

TEST(LineFit, TooFewPointsOrNoSpreadIsInvalid) {
  const LineFit none = fit_line(std::vector<double>{}, std::vector<double>{});
  EXPECT_FALSE(none.valid);
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean_x) && std::isnan(none.mean_y));
  EXPECT_TRUE(std::isnan(none.slope) && std::isnan(none.intercept));

  const LineFit one = fit_line(std::vector<double>{2}, std::vector<double>{5});
  EXPECT_FALSE(one.valid);
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.mean_y, 5.0);  // the means are there even without a line
  EXPECT_TRUE(std::isnan(one.slope));

  const LineFit upright = fit_line(std::vector<double>{4, 4, 4}, std::vector<double>{1, 2, 6});
  EXPECT_FALSE(upright.valid);
  EXPECT_EQ(upright.count, 3);
  EXPECT_EQ(upright.mean_y, 3.0);
  EXPECT_TRUE(std::isnan(upright.slope) && std::isnan(upright.slope_se));
}

TEST(LineFit, LengthsMustMatch) {
  EXPECT_THROW(fit_line(std::vector<double>{1, 2}, std::vector<double>{1}), std::invalid_argument);
}

}  // namespace
}  // namespace repose
