// The docs example (docs/image.md): a "real-looking" colour photo of a lab pile (grains of
// varied grey, bumpy outline, steel base plate, grain noise, a 0.6 degree tilt, JPEG) is
// measured, and its known bell comes back. With REPOSE_WRITE_DOCS_IMAGE=DIR set, the photo is
// also written there as lab-pile.jpg, with its overlay at half size (lab-pile-overlay.png,
// small enough for the docs; `repose photo` writes it at full size). examples/image-example.sh
// uses this.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "measure/image/mat_view.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/pile_image.hpp"
#include "support/synthetic_photo.hpp"

namespace repose {
namespace {

constexpr double kMmPerPx = 0.7;  // 10 mm pellets are 14 px grains

testing::SyntheticPile lab_pile() {
  testing::SyntheticPile s;
  s.shape = testing::PileShape::bell;
  s.angle_deg = 26;
  s.height_px = 100;  // 70 mm, a lab pile of about 2000 pellets
  s.width = static_cast<int>(2 * s.half_width_px() + 160);
  s.height = 360;
  s.base_row = 290;
  s.pile_grey = 70;
  s.background_grey = 205;
  s.plate_grey = 150;
  s.tilt_deg = 0.6;
  s.blur_sigma = 1.0;
  s.noise_sigma = 7;
  s.jpeg_quality = 0;  // compressed once, below, in colour
  s.grains = true;
  s.grain_px = 10.0 / kMmPerPx;
  s.seed = 2024;
  return s;
}

// A warm tint (pellets are brown-grey) and a brighter wall towards the top, then JPEG.
cv::Mat colour_photo(const RasterImage& grey) {
  cv::Mat g = to_gray(grey), bgr;
  std::vector<cv::Mat> ch(3);
  g.convertTo(ch[0], CV_8U, 0.82);
  g.convertTo(ch[1], CV_8U, 0.93);
  g.convertTo(ch[2], CV_8U, 1.0, 8);
  cv::merge(ch, bgr);
  for (int i = 0; i < bgr.rows / 3; ++i)
    bgr.row(i) += cv::Scalar::all(12.0 * (1.0 - 3.0 * i / bgr.rows));
  std::vector<uchar> buf;
  cv::imencode(".jpg", bgr, buf, {cv::IMWRITE_JPEG_QUALITY, 85});
  return cv::imdecode(buf, cv::IMREAD_COLOR);
}

TEST(ImageDocsExample, TexturedLabPhotoGivesItsBell) {
  const testing::SyntheticPile s = lab_pile();
  const cv::Mat photo = colour_photo(testing::synthetic_photo(s));
  PileImageOptions o;
  o.mm_per_px = kMmPerPx;
  const PileImageMeasurement m = measure_pile_image(from_mat(photo), o, "docs example");
  if (const char* dir = std::getenv("REPOSE_WRITE_DOCS_IMAGE")) {
    ASSERT_TRUE(
        cv::imwrite(std::string(dir) + "/lab-pile.jpg", photo, {cv::IMWRITE_JPEG_QUALITY, 85}));
    cv::Mat overlay = to_mat(draw_overlay(from_mat(photo), m)), half;
    cv::resize(overlay, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    ASSERT_TRUE(cv::imwrite(std::string(dir) + "/lab-pile-overlay.png", half));
  }
  EXPECT_EQ(m.base_origin, "plate edge");
  EXPECT_NEAR(m.tilt_deg, -s.tilt_deg, 0.1);
  // The grains straddling the outline stick out of the drawn bell by 0.3 to 1.2 grain radii
  // (their centres lie 0.2 r above to 0.5 r below it, their radii are 0.8 to 1 r), so the
  // outline, and the bell fitted to it, is that much higher and wider than the drawn one.
  const double a = s.height_px * kMmPerPx, c = s.bell_c_px() * kMmPerPx;
  const double r = 0.5 * s.grain_px * kMmPerPx;
  EXPECT_NEAR(m.gaussian.mean, s.angle_deg, 1.0);
  EXPECT_GT(m.bell.a, a + 0.3 * r * 0.5);  // between grains the envelope dips
  EXPECT_LT(m.bell.a, a + 1.2 * r);
  EXPECT_GT(m.bell.c, c);
  EXPECT_LT(m.bell.c, c + 1.2 * r / std::tan(s.angle_deg * M_PI / 180));
  std::printf(
      "docs example: bell %.2f deg (truth %.2f), a %.2f mm (truth %.2f), c %.2f mm "
      "(truth %.2f), line %.2f / %.2f deg\n",
      m.gaussian.mean, s.angle_deg, m.bell.a, a, m.bell.c, c, m.line.angles.left,
      m.line.angles.right);
}

}  // namespace
}  // namespace repose
