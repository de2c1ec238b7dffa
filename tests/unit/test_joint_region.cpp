// The joint region of several conditions on synthetic surfaces: crossing planes meet in a
// patch much smaller than either band, parallel ones add nothing and say so, one condition is
// the single region.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "numerics/chi_square.hpp"
#include "study/joint_region.hpp"

namespace repose {
namespace {

// A surface on a 41 x 41 grid over [0, 1]^2 known to sd everywhere.
SurfaceGrid plane(const std::function<double(double, double)>& angle, double sd) {
  SurfaceGrid g;
  for (int i = 0; i < 41; ++i) g.mu_s.push_back(i / 40.0);
  for (int j = 0; j < 41; ++j) g.mu_r.push_back(j / 40.0);
  for (double s : g.mu_s)
    for (double r : g.mu_r) g.at.push_back({angle(s, r), sd});
  return g;
}

bool holds(const JointRegion& r, double mu_s, double mu_r) {
  for (const FrictionPoint& p : r.points)
    if (std::abs(p.mu_s - mu_s) < 1e-9 && std::abs(p.mu_r - mu_r) < 1e-9) return true;
  return false;
}

TEST(ChiSquare, QuantilesMatchTheTablesAndTheCubeJoinsThem) {
  EXPECT_NEAR(chi_square_95(1), 1.959964 * 1.959964, 1e-3);
  EXPECT_NEAR(chi_square_95(2), -2 * std::log(0.05), 1e-4);  // exponential with mean 2
  EXPECT_NEAR(chi_square_95(31), 44.9853, 44.9853 * 2e-4);
  EXPECT_NEAR(chi_square_95(100), 124.3421, 124.3421 * 2e-4);
  EXPECT_TRUE(std::isnan(chi_square_95(0)));
}

TEST(JointRegion, CrossingPlanesMeetWhereBothBandsDo) {
  // Condition A fixes mu_s near 0.5, condition B mu_r near 0.5; each band is a strip.
  auto angle_a = [](double s, double) { return 10 + 20 * s; };
  auto angle_b = [](double, double r) { return 12 + 16 * r; };
  const SurfaceGrid a = plane(angle_a, 0.3), b = plane(angle_b, 0.3);
  const CalibrationTarget t{20.0, 0.0, 10, 1.0};
  const JointRegion joint = joint_region({{"", &a, t}, {"B", &b, t}});
  ASSERT_EQ(joint.single.size(), 2u);
  EXPECT_GT(joint.single[0], 200);  // strips across the box
  EXPECT_GT(joint.single[1], 200);
  EXPECT_LT(joint.shrink(), 1.0 / 3.0);
  EXPECT_TRUE(holds(joint, 0.5, 0.5));
  // Every joint point lies where both predicted angles are within tau + sqrt(chi2(2)) sd.
  const double reach = 1.0 + std::sqrt(chi_square_95(2)) * 0.3;
  for (const FrictionPoint& p : joint.points) {
    EXPECT_LE(std::abs(angle_a(p.mu_s, p.mu_r) - 20), reach + 1e-9);
    EXPECT_LE(std::abs(angle_b(p.mu_s, p.mu_r) - 20), reach + 1e-9);
  }
  // A joint test, not a chain of single ones: at (0.5, 0.6) B's angle lies 2.0 sd beyond its
  // band, which B alone rules out (1.96), but A has the point at its centre and the joint
  // test allows 2.45; at mu_r 0.625 it is 3.3 sd beyond.
  EXPECT_NEAR(beyond_tolerance(b(20, 24), t), 2.0, 1e-9);
  EXPECT_FALSE(consistent_with_target(b(20, 24), t));
  EXPECT_TRUE(holds(joint, 0.5, 0.6));
  EXPECT_FALSE(holds(joint, 0.5, 0.625));
  EXPECT_NE(joint_region_summary(joint).find("narrow the region"), std::string::npos);
}

TEST(JointRegion, ParallelPlanesAddNothingAndSaySo) {
  // Both conditions fix the same combination of the two coefficients: one band twice.
  const SurfaceGrid a = plane([](double s, double r) { return 10 + 12 * s + 8 * r; }, 0.3);
  const SurfaceGrid b = plane([](double s, double r) { return 6 + 12 * s + 8 * r; }, 0.3);
  const JointRegion joint =
      joint_region({{"", &a, {20.0, 0.0, 10, 1.0}}, {"B", &b, {16.0, 0.0, 10, 1.0}}});
  EXPECT_GT(joint.shrink(), 2.0 / 3.0);
  EXPECT_LE(joint.shrink(), 1.0);
  EXPECT_NE(joint_region_summary(joint).find("add little"), std::string::npos);
}

TEST(JointRegion, OneConditionIsTheSingleRegion) {
  const SurfaceGrid a = plane([](double s, double r) { return 10 + 12 * s + 8 * r; }, 0.4);
  const JointRegion joint = joint_region({{"", &a, {20.0, 0.5, 10, 1.0}}});
  EXPECT_EQ(static_cast<int>(joint.points.size()), joint.single[0]);
  for (const FrictionPoint& p : joint.points)
    EXPECT_TRUE(consistent_with_target({10 + 12 * p.mu_s + 8 * p.mu_r, 0.4}, {20.0, 0.5, 10, 1.0}));
}

TEST(JointRegion, GridsMustAgree) {
  const SurfaceGrid a = plane([](double s, double) { return s; }, 0.1);
  SurfaceGrid b = a;
  b.mu_s.back() = 2.0;
  EXPECT_THROW(joint_region({{"", &a, {}}, {"B", &b, {}}}), std::invalid_argument);
  EXPECT_THROW(joint_region({}), std::invalid_argument);
}

}  // namespace
}  // namespace repose
