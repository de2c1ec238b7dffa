// The Levenberg-Marquardt bell fit on exact and noisy bells: it returns the parameters it
// was given, its standard errors match the scatter of repeated noisy fits, and the flank
// angles of lines and bells follow their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "measure/image/bell_fit.hpp"
#include "measure/image/flank_angles.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

std::vector<double> grid(double x0, double x1, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = x0 + (x1 - x0) * i / (n - 1);
  return x;
}

TEST(ImageBellFit, RecoversAnExactBellWithAndWithoutOffset) {
  for (bool offset : {false, true}) {
    BellFit truth;
    truth.a = 47.0;
    truth.b = 312.5;
    truth.c = 61.0;
    truth.d = offset ? 3.5 : 0.0;
    const std::vector<double> x = grid(100, 520, 300);
    std::vector<double> h;
    for (double v : x) h.push_back(bell_height(truth, v));
    const BellFit f = fit_bell(x, h, offset);
    EXPECT_TRUE(f.converged);
    EXPECT_NEAR(f.a, truth.a, 1e-6);
    EXPECT_NEAR(f.b, truth.b, 1e-6);
    EXPECT_NEAR(f.c, truth.c, 1e-6);
    EXPECT_NEAR(f.d, truth.d, 1e-6);
    EXPECT_LT(f.rms, 1e-8);
  }
}

TEST(ImageBellFit, StandardErrorsMatchTheScatterOfNoisyFits) {
  BellFit truth;
  truth.a = 40;
  truth.b = 0;
  truth.c = 30;
  const std::vector<double> x = grid(-100, 100, 200);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  double sum = 0, sq = 0, se = 0;
  const int runs = 200;
  for (int k = 0; k < runs; ++k) {
    std::vector<double> h;
    for (double v : x) h.push_back(bell_height(truth, v) + noise(rng));
    const BellFit f = fit_bell(x, h, false);
    sum += f.c;
    sq += f.c * f.c;
    se += f.se_c;
    EXPECT_NEAR(f.rms, 0.5, 0.1);
  }
  const double mean = sum / runs, scatter = std::sqrt(sq / runs - mean * mean);
  EXPECT_NEAR(mean, truth.c, 3 * scatter / std::sqrt(runs));
  EXPECT_NEAR(se / runs, scatter, 0.2 * scatter);  // reported se ~ observed scatter
}

TEST(ImageBellFit, TooFewPointsOrNoHeightIsRefused) {
  testing::expect_input_error([] { fit_bell({1, 2, 3}, {1, 2, 1}, false); }, {"need at least 5"});
  testing::expect_input_error([] { fit_bell(grid(0, 1, 10), std::vector<double>(10, 0.0), false); },
                              {"no positive height"});
}

TEST(ImageBellFit, FlankAnglesFollowTheirDefinitions) {
  BellFit f;
  f.a = 50;
  f.c = 50 / (std::tan(28 * M_PI / 180) * std::sqrt(std::exp(1.0)));
  EXPECT_NEAR(bell_angles(f).mean, 28.0, 1e-9);
  // A tent with flanks of 20 and 35 degrees; only the band 0.2 H..0.8 H is fitted, so a
  // rounded apex and a toe that bends away do not matter.
  std::vector<double> x = grid(-300, 300, 1201), h;
  const double H = 60, tl = std::tan(20 * M_PI / 180), tr = std::tan(35 * M_PI / 180);
  for (double v : x) {
    double y = v < 0 ? H + tl * v : H - tr * v;
    if (y > 0.9 * H) y = 0.9 * H + 0.3 * (y - 0.9 * H);         // rounded apex
    h.push_back(std::max(y, 0.0) + (y < 0.1 * H ? 2.0 : 0.0));  // toe
  }
  const LineAngles l = line_angles(x, h, FlankSettings{FlankMethod::band, {}, 0.2, 0.8});
  EXPECT_NEAR(l.left.angle_deg, 20.0, 1e-6);
  EXPECT_NEAR(l.right.angle_deg, 35.0, 1e-6);
  EXPECT_NEAR(l.angles.mean, 27.5, 1e-6);
  EXPECT_GT(l.left.slope, 0.0);  // rising on the left
  EXPECT_LT(l.right.slope, 0.0);
}

}  // namespace
}  // namespace repose
