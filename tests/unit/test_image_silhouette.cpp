// Silhouettes of simulated piles: the render's geometry (scale, base row, discs) and the
// image angle of analytic cones of spheres against the profile method on the same pile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "measure/image/run_silhouettes.hpp"
#include "measure/profile_angle.hpp"
#include "support/analytic_piles.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

constexpr double kD = 0.010;  // sphere diameter (m)

// An analytic cone of spheres (tests/support/analytic_piles.hpp).
PileSample column_cone(double alpha_deg, double base_radius, double cx, double cy, double base_z) {
  return testing::column_cone(alpha_deg, base_radius, kD, cx, cy, base_z);
}

TEST(ImageSilhouette, RenderHasTheScaleAndBaseRowItReports) {
  PileSample one;
  one.centre = {{0.02, -0.01, 0.05 + 0.010}};  // one sphere of 10 mm radius resting on z = 0.05
  one.radius = {0.010};
  SilhouetteOptions o;
  o.view = "-y";  // right-hand side of the image is +x
  o.base_z = 0.05;
  o.mm_per_px = 0.25;
  const Silhouette s = render_silhouette(one, o);
  EXPECT_EQ(s.right_dir, "+x");
  // Count the black pixels of the middle row of the disc and of its middle column.
  const int row = static_cast<int>(s.base_row - 10.0 / 0.25);
  const int col = static_cast<int>(s.origin_px + 20.0 / 0.25);
  int across = 0, down = 0;
  for (int j = 0; j < s.image.width; ++j) across += s.image.pixels[row * s.image.width + j] == 0;
  for (int i = 0; i < s.image.height; ++i) down += s.image.pixels[i * s.image.width + col] == 0;
  EXPECT_NEAR(across, 20.0 / 0.25, 1.0);  // the diameter, in pixels
  EXPECT_NEAR(down, 20.0 / 0.25, 1.0);    // touching the base row
  EXPECT_EQ(s.image.pixels[static_cast<int>(s.base_row) * s.image.width + col], 128);  // plate
  // The default scale is d / 20.
  o.mm_per_px = 0;
  EXPECT_DOUBLE_EQ(render_silhouette(one, o).mm_per_px, 1.0);
  o.view = "up";
  testing::expect_input_error([&] { render_silhouette(one, o); }, {"up", "+x, -x, +y or -y"});
}

TEST(ImageSilhouette, AnalyticConesAgreeWithTheProfileMethod) {
  double worst = 0;
  for (double alpha : {20.0, 25.0, 30.0, 35.0}) {
    const double cx = 0.013, cy = -0.021, base_z = 0.004;  // off-centre axis, raised base
    const PileSample cone = column_cone(alpha, 0.15, cx, cy, base_z);
    ProfileOptions po;
    po.axis_x = cx;
    po.axis_y = cy;
    po.base_z = base_z;
    const PileMeasurement profile = measure_pile(cone, po);
    SilhouetteSetOptions so;
    so.axis_x = cx;
    so.axis_y = cy;
    so.base_z = base_z;
    const std::vector<SilhouetteView> views = measure_silhouettes(cone, so);
    ASSERT_EQ(views.size(), 4u);
    const nlohmann::json j = silhouettes_to_json(views);
    const double image_mean = j["angle"]["mean"].get<double>();
    SCOPED_TRACE("alpha " + std::to_string(alpha));
    EXPECT_NEAR(image_mean, profile.angle_mean, 1.5);
    EXPECT_NEAR(image_mean, alpha, 1.5);
    for (const auto& v : views) {
      EXPECT_NEAR(v.measurement.line.angles.left, alpha, 1.5) << v.silhouette.view;
      EXPECT_NEAR(v.measurement.line.angles.right, alpha, 1.5) << v.silhouette.view;
      // The bell is centred on the axis (b from the axis is 0 within a sphere).
      EXPECT_NEAR(j["gaussian"][v.silhouette.view]["b"].get<double>(), 0.0, 5.0);
      EXPECT_NEAR(v.measurement.pile_height_mm, profile.height * 1e3, 0.6);
    }
    worst = std::max(worst, std::abs(image_mean - profile.angle_mean));
    std::printf("cone %.0f deg: profile %.3f, silhouette line %.3f, bell %.3f deg\n", alpha,
                profile.angle_mean, image_mean, j["angle"]["gaussian"]["mean"].get<double>());
  }
  std::printf("analytic cones: worst |silhouette - profile| %.3f deg\n", worst);
}

}  // namespace
}  // namespace repose
