// The measurement on a surface of known slope made by DEM itself: a small rough cone of the
// study's pellets draped with poured pellets (scenes/draped_cone.hpp). The headline must
// read the cone's slope within a tolerance the height-band rule fails, and it must hardly
// move when the axis shifts by a tenth of a grain or the directions turn. The full figures
// (six angles, five seeds, every estimator) come from bench/draped-cones.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/scenario_toml.hpp"
#include "scenes/draped_cone.hpp"
#include "support/record.hpp"

namespace repose {
namespace {

using testing::expect_at_most_recorded;
using testing::expect_near_recorded;

constexpr double kAngle = 20.0;

// The P-Steel materials over a 20 deg cone 6 d high (2300 grains, 3 s to pour): one pour,
// checked in one test so that ctest, which runs each test in its own process, pours once.
DrapedConeResult draped_cone() {
  DrapedConeOptions o;
  o.angle_deg = kAngle;
  o.cone_height = 6.0;
  o.seed = 3;
  return simulate_draped_cone(load_scenario("P-Steel"), o);
}

ProfileOptions about_the_cone() {
  ProfileOptions o;  // axis (0, 0), base the plate at z = 0: the cone's own frame
  o.base_z = 0.0;
  return o;
}

void pour_comes_to_rest_as_an_even_layer(const DrapedConeResult& c) {
  ASSERT_FALSE(c.pile.phases.empty());
  EXPECT_TRUE(c.pile.phases.back().at_rest);
  EXPECT_GT(c.drape_particles, 200);
  // The layer's own top, in the cone's frame, has the cone's slope: the surface's truth.
  expect_near_recorded("draped cone 20 deg, 6 d high, P-Steel pellets",
                       "slope of the poured layer's top in the cone's frame (deg)", kAngle,
                       c.drape.angle_deg, 0.5);
}

void headline_reads_the_cones_slope(const DrapedConeResult& c) {
  std::printf(
      "draped cone %.1f deg: headline %.2f, four %.2f, surface %.2f, silhouettes %.2f, "
      "bell %.2f deg; layer %.2f deg\n",
      kAngle, c.angles.profile, c.angles.four, c.angles.surface, c.angles.silhouettes,
      c.angles.bell, c.drape.angle_deg);
  expect_near_recorded("draped cone 20 deg, 6 d high, P-Steel pellets",
                       "headline (profile, 64 directions) (deg)", kAngle, c.angles.profile, 1.5);
  // The height band reads the same surface too low: the tolerance above separates them.
  ProfileOptions band = about_the_cone();
  band.method = FlankMethod::band;
  const PileMeasurement m = measure_pile(draped_cone_sample(c.pile.final_state), band);
  std::printf("height band: %.2f deg\n", m.angle_mean);
  EXPECT_GT(std::fabs(m.angle_mean - kAngle), 1.5);
}

void headline_stable_under_axis_shift_and_turn(const DrapedConeResult& c) {
  const PileSample pile = draped_cone_sample(c.pile.final_state);
  const double d = c.pile.measurement.mean_diameter;
  const double base = measure_pile(pile, about_the_cone()).angle_mean;
  double shifted = 0, turned = 0;
  for (int k = 0; k < 8; ++k) {
    ProfileOptions o = about_the_cone();
    o.axis_x = 0.1 * d * std::cos(k * M_PI / 4);
    o.axis_y = 0.1 * d * std::sin(k * M_PI / 4);
    shifted = std::max(shifted, std::fabs(measure_pile(pile, o).angle_mean - base));
  }
  for (double turn : {7.0, 22.5, 30.0}) {
    ProfileOptions o = about_the_cone();
    o.direction_offset_deg = turn;
    turned = std::max(turned, std::fabs(measure_pile(pile, o).angle_mean - base));
  }
  std::printf("headline %.3f deg; largest change: axis shifted 0.1 d %.3f, turned %.3f deg\n", base,
              shifted, turned);
  expect_at_most_recorded("draped cone 20 deg, 6 d high, P-Steel pellets",
                          "headline change, axis shifted 0.1 d in 8 directions (deg)", 0.2,
                          shifted);
  expect_at_most_recorded("draped cone 20 deg, 6 d high, P-Steel pellets",
                          "headline change, directions turned 7, 22.5, 30 deg (deg)", 0.2, turned);
}

TEST(DrapedCone, HeadlineReadsTheSlopeAndHoldsUnderAxisShiftAndTurn) {
  const DrapedConeResult c = draped_cone();
  pour_comes_to_rest_as_an_even_layer(c);
  headline_reads_the_cones_slope(c);
  headline_stable_under_axis_shift_and_turn(c);
}

}  // namespace
}  // namespace repose
