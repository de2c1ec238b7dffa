// Synthetic side-view photos of piles with known shape, for the image-pipeline tests and the
// docs example: a triangle or a Gaussian bell of a given flank angle standing on a base plate
// of a third grey level, drawn 4x oversampled (exact area anti-aliasing), optionally textured
// with grains, then tilted, blurred, given grain noise from a seeded RNG, optionally rotated
// in an "editor" that fills the uncovered corners with a flat grey, and JPEG-compressed.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "measure/image/raster_image.hpp"

namespace repose::testing {

enum class PileShape { triangle, bell };

struct SyntheticPile {
  PileShape shape = PileShape::triangle;
  double angle_deg = 30;   // flank angle (triangle) or inflection-slope angle (bell)
  double height_px = 150;  // apex height above the base (the bell's a)
  int width = 900, height = 420;
  double base_row = 340;  // continuous row of the plate's top edge before the tilt
  double pile_grey = 50, background_grey = 215, plate_grey = 135;
  double tilt_deg = 0;      // rotation of the whole picture (a camera not level)
  double blur_sigma = 1.2;  // px
  double noise_sigma = 6;   // grey levels
  int jpeg_quality = 80;    // 0: no compression
  // A rotation after the shot, as an editor levels a photo: the corners it uncovers are
  // filled with fill_grey (no blur, no noise there; JPEG still applies).
  double edit_rotation_deg = 0;
  double fill_grey = 255;
  bool grains = false;  // texture the pile with grey discs of grain_px diameter
  double grain_px = 20;
  std::uint64_t seed = 1;

  double tan_angle() const { return std::tan(angle_deg * M_PI / 180.0); }
  // The bell's c for its inflection-slope angle: tan(angle) = a / (c sqrt(e)).
  double bell_c_px() const { return height_px / (tan_angle() * std::sqrt(std::exp(1.0))); }
  double profile(double dx) const {  // height above the base at dx from the centre
    if (shape == PileShape::triangle) return std::max(0.0, height_px - tan_angle() * std::abs(dx));
    const double c = bell_c_px();
    return height_px * std::exp(-dx * dx / (2 * c * c));
  }
  double half_width_px() const {
    return shape == PileShape::triangle ? height_px / tan_angle() : 3.5 * bell_c_px();
  }
};

inline RasterImage synthetic_photo(const SyntheticPile& s) {
  constexpr int k = 4;  // oversampling
  cv::RNG rng(s.seed);
  cv::Mat big(s.height * k, s.width * k, CV_8UC1, cv::Scalar(s.background_grey));
  const double y_base = s.base_row * k;
  cv::rectangle(big, cv::Point(0, static_cast<int>(std::lround(y_base))),
                cv::Point(big.cols, big.rows), cv::Scalar(s.plate_grey), cv::FILLED);
  const double cx = 0.5 * s.width * k, hw = s.half_width_px() * k;
  std::vector<cv::Point> poly;
  for (double x = cx - hw; x <= cx + hw; x += 1.0)
    poly.emplace_back(static_cast<int>(std::lround(x)),
                      static_cast<int>(std::lround(y_base - s.profile((x - cx) / k) * k)));
  poly.emplace_back(static_cast<int>(std::lround(cx + hw)), static_cast<int>(std::lround(y_base)));
  poly.emplace_back(static_cast<int>(std::lround(cx - hw)), static_cast<int>(std::lround(y_base)));
  cv::Mat pile_mask(big.size(), CV_8UC1, cv::Scalar(0));
  cv::fillPoly(pile_mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  big.setTo(cv::Scalar(s.pile_grey), pile_mask);
  if (s.grains) {
    // Grains of varied grey inside the pile, and grains straddling its outline so the
    // silhouette is bumpy like a real heap of pellets.
    cv::Mat texture = big.clone();
    const double r = 0.5 * s.grain_px * k;
    for (int n = 0; n < 6000; ++n) {
      const double x = rng.uniform(cx - hw, cx + hw);
      const double top = y_base - s.profile((x - cx) / k) * k;
      const double y = rng.uniform(top, y_base);
      const double g = s.pile_grey + rng.uniform(-25.0, 35.0);
      cv::circle(texture, cv::Point(static_cast<int>(x), static_cast<int>(y)),
                 static_cast<int>(r * rng.uniform(0.7, 1.1)), cv::Scalar(g), cv::FILLED);
    }
    texture.copyTo(big, pile_mask);
    for (double x = cx - hw + r; x < cx + hw - r; x += 1.6 * r) {
      const double y = y_base - s.profile((x - cx) / k) * k + rng.uniform(-0.2, 0.5) * r;
      if (y > y_base - r) continue;
      cv::circle(big, cv::Point(static_cast<int>(x), static_cast<int>(y)),
                 static_cast<int>(r * rng.uniform(0.8, 1.0)),
                 cv::Scalar(s.pile_grey + rng.uniform(-15.0, 25.0)), cv::FILLED);
    }
  }
  cv::Mat img;
  cv::resize(big, img, cv::Size(s.width, s.height), 0, 0, cv::INTER_AREA);
  if (s.tilt_deg != 0) {
    const cv::Mat rot =
        cv::getRotationMatrix2D(cv::Point2f(0.5f * s.width, 0.5f * s.height), s.tilt_deg, 1.0);
    cv::warpAffine(img, img, rot, img.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  }
  if (s.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), s.blur_sigma);
  if (s.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_32FC1), f;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, s.noise_sigma);
    img.convertTo(f, CV_32FC1);
    f += noise;
    f.convertTo(img, CV_8UC1);  // saturates to [0, 255]
  }
  if (s.edit_rotation_deg != 0) {
    const cv::Mat rot = cv::getRotationMatrix2D(cv::Point2f(0.5f * s.width, 0.5f * s.height),
                                                s.edit_rotation_deg, 1.0);
    cv::warpAffine(img, img, rot, img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                   cv::Scalar(s.fill_grey));
  }
  if (s.jpeg_quality > 0) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, s.jpeg_quality});
    img = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
  }
  RasterImage out;
  out.width = img.cols;
  out.height = img.rows;
  out.channels = 1;
  out.pixels.assign(img.data, img.data + img.total());
  return out;
}

}  // namespace repose::testing
