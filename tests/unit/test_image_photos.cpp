// The image pipeline on synthetic photos of known piles: triangles and bells, dark on light
// and light on dark, on a plate of a third grey level, with grain noise, blur, a tilted
// horizon of up to 1 degree and JPEG compression. The line fit recovers a triangle's angle,
// the bell fit a bell's angle, height a and width c. A photo levelled in an editor (rotated
// 1-2 degrees, its corners filled white, black or grey) measures as the photo itself, and a
// pile cut by such a picture's edge is still refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem/errors.hpp"
#include "measure/image/pile_image.hpp"
#include "support/expect_error.hpp"
#include "support/synthetic_photo.hpp"

namespace repose {
namespace {

using testing::PileShape;
using testing::SyntheticPile;

constexpr double kMmPerPx = 0.5;

struct Look {
  const char* name;
  double pile, background, plate;
};
// Dark pile on a light background and light on dark; the plate's grey lies between them,
// above both, or below both.
constexpr Look kLooks[] = {{"dark on light", 50, 215, 135},
                           {"light on dark", 210, 30, 120},
                           {"dark on light, darker plate", 110, 220, 40},
                           {"light on dark, lighter plate", 160, 40, 235}};

// The picture's defects vary with the case's seed: noise 5-10 grey levels, blur 0.8-1.6 px,
// JPEG quality 70-85. `margin` px of background on either side of the pile.
PileImageMeasurement measure(SyntheticPile s, double margin = 80) {
  s.width = static_cast<int>(2 * s.half_width_px() + 2 * margin);
  s.noise_sigma = 5.0 + static_cast<double>(s.seed % 6);
  s.blur_sigma = 0.8 + 0.2 * static_cast<double>(s.seed % 5);
  s.jpeg_quality = 70 + 5 * static_cast<int>(s.seed % 4);
  PileImageOptions o;
  o.mm_per_px = kMmPerPx;
  return measure_pile_image(testing::synthetic_photo(s), o, "synthetic");
}

// The worst error over a test's cases, printed so the docs can quote what was measured.
struct Worst {
  double value = 0;
  void operator()(double err) { value = std::max(value, std::abs(err)); }
};

TEST(ImagePhotos, TriangleLineFitGivesItsAngle) {
  std::uint64_t seed = 11;
  Worst angle_err, tilt_err;
  for (const Look& look : kLooks)
    for (double angle : {20.0, 30.0, 38.0})
      for (double tilt : {0.0, 1.0, -0.7}) {
        SyntheticPile s;
        s.angle_deg = angle;
        s.tilt_deg = tilt;
        s.pile_grey = look.pile;
        s.background_grey = look.background;
        s.plate_grey = look.plate;
        s.height_px = 130;
        s.seed = ++seed;
        const PileImageMeasurement m = measure(s);
        SCOPED_TRACE(std::string(look.name) + ", angle " + std::to_string(angle) + ", tilt " +
                     std::to_string(tilt));
        EXPECT_EQ(m.base_origin, "plate edge");
        EXPECT_NEAR(m.tilt_deg, -tilt, 0.1);  // OpenCV turns positive angles anticlockwise
        EXPECT_NEAR(m.line.left.angle_deg, angle, 0.5);
        EXPECT_NEAR(m.line.right.angle_deg, angle, 0.5);
        EXPECT_NEAR(m.pile_height_mm, s.height_px * kMmPerPx, 2.0);
        angle_err(m.line.left.angle_deg - angle);
        angle_err(m.line.right.angle_deg - angle);
        tilt_err(m.tilt_deg + tilt);
      }
  std::printf("triangles: worst line-fit angle error %.3f deg, worst tilt error %.3f deg\n",
              angle_err.value, tilt_err.value);
}

TEST(ImagePhotos, BellFitGivesItsAngleHeightAndWidth) {
  std::uint64_t seed = 101;
  Worst angle_err, a_err, c_err;
  for (const Look& look : kLooks)
    for (double angle : {22.0, 32.0})
      for (double tilt : {0.0, 1.0, -1.0}) {
        SyntheticPile s;
        s.shape = PileShape::bell;
        s.angle_deg = angle;
        s.height_px = 110;
        s.tilt_deg = tilt;
        s.pile_grey = look.pile;
        s.background_grey = look.background;
        s.plate_grey = look.plate;
        s.seed = ++seed;
        const PileImageMeasurement m = measure(s);
        SCOPED_TRACE(std::string(look.name) + ", angle " + std::to_string(angle) + ", tilt " +
                     std::to_string(tilt));
        const double a = s.height_px * kMmPerPx, c = s.bell_c_px() * kMmPerPx;
        EXPECT_NEAR(m.gaussian.mean, angle, 0.5);
        EXPECT_NEAR(m.bell.a, a, 0.02 * a);
        EXPECT_NEAR(m.bell.c, c, 0.02 * c);
        EXPECT_GT(m.bell.se_a, 0.0);
        EXPECT_LT(m.bell.se_a, 0.02 * a);
        EXPECT_TRUE(m.bell.converged);
        angle_err(m.gaussian.mean - angle);
        a_err(m.bell.a / a - 1);
        c_err(m.bell.c / c - 1);
      }
  std::printf("bells: worst inflection-angle error %.3f deg, a %.2f %%, c %.2f %%\n",
              angle_err.value, 100 * a_err.value, 100 * c_err.value);
}

// A camera tilted by t and the photo rotated back by -t in an editor: four corners filled
// flat. Each look, fill and rotation gives the angle the same photo gives untouched (same
// seed, so the same grains of noise), within the 0.5 degrees the measurement is held to.
TEST(ImagePhotos, EditorLevelledPhotoWithFilledCornersMeasuresAsThePhoto) {
  std::uint64_t seed = 301;
  Worst diff;
  for (const Look& look : kLooks)
    for (double fill : {255.0, 0.0, 90.0})
      for (double tilt : {1.0, -1.5, 2.0}) {
        SyntheticPile s;
        s.angle_deg = 32;
        s.height_px = 130;
        s.pile_grey = look.pile;
        s.background_grey = look.background;
        s.plate_grey = look.plate;
        s.seed = ++seed;
        const PileImageMeasurement plain = measure(s);
        s.tilt_deg = tilt;
        s.edit_rotation_deg = -tilt;
        s.fill_grey = fill;
        SCOPED_TRACE(std::string(look.name) + ", fill " + std::to_string(fill) + ", rotated " +
                     std::to_string(tilt));
        const PileImageMeasurement m = measure(s);
        EXPECT_EQ(m.filled_corners, 4);
        EXPECT_EQ(m.base_origin, "plate edge");
        EXPECT_EQ(plain.filled_corners, 0);
        EXPECT_NEAR(m.tilt_deg, 0.0, 0.1);
        EXPECT_NEAR(m.line.left.angle_deg, plain.line.left.angle_deg, 0.5);
        EXPECT_NEAR(m.line.right.angle_deg, plain.line.right.angle_deg, 0.5);
        EXPECT_NEAR(m.line.left.angle_deg, s.angle_deg, 0.5);
        EXPECT_NEAR(m.line.right.angle_deg, s.angle_deg, 0.5);
        EXPECT_NEAR(m.pile_height_mm, plain.pile_height_mm, 1.0);
        diff(m.line.left.angle_deg - plain.line.left.angle_deg);
        diff(m.line.right.angle_deg - plain.line.right.angle_deg);
      }
  std::printf("levelled in an editor: worst line-fit angle change %.3f deg\n", diff.value);
}

// The same levelled photos with the pile's toe cut off by the picture's side: refused, both
// when the pile reaches the edge itself and when it reaches a filled corner.
TEST(ImagePhotos, LevelledPhotoOfAPileCutByTheEdgeIsRefused) {
  std::uint64_t seed = 401;
  for (double fill : {255.0, 0.0})
    for (double margin : {-30.0, 2.0}) {
      SyntheticPile s;
      s.angle_deg = 32;
      s.height_px = 130;
      s.tilt_deg = 1.5;
      s.edit_rotation_deg = -1.5;
      s.fill_grey = fill;
      s.seed = ++seed;
      SCOPED_TRACE("fill " + std::to_string(fill) + ", margin " + std::to_string(margin));
      testing::expect_input_error([&] { measure(s, margin); }, {"touches the picture's"});
    }
}

}  // namespace
}  // namespace repose
