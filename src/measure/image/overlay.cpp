// Overlay drawing with OpenCV (see overlay.hpp).
#include "measure/image/overlay.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "measure/image/mat_view.hpp"

namespace repose {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for the drawing calls
const cv::Scalar kBase(255, 255, 0), kOutline(0, 0, 255), kBell(0, 200, 0), kLine(0, 230, 255);

cv::Point fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * (1 << kShift))),
          static_cast<int>(std::lround(p.y * (1 << kShift)))};
}

void polyline(cv::Mat& img, const std::vector<cv::Point>& pts, const cv::Scalar& colour,
              int thickness) {
  if (pts.size() >= 2)
    cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, false, colour, thickness,
                  cv::LINE_AA, kShift);
}

}  // namespace

RasterImage draw_overlay(const RasterImage& image, const PileImageMeasurement& m) {
  cv::Mat img = to_mat(image);
  if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
  const LevelFrame frame(m.base);
  const double s = m.mm_per_px;
  const int thick = std::max(1, static_cast<int>(std::lround(img.cols / 600.0)));
  // Image coordinates here are continuous (pixel centres at i + 0.5); OpenCV draws with
  // pixel centres at integers, hence the half-pixel shift.
  auto at = [&](double x_mm, double h_mm) {
    return fixed(frame.to_image(x_mm / s, h_mm / s) - cv::Point2d(0.5, 0.5));
  };
  polyline(
      img,
      {fixed({-0.5, m.base.y_at(0) - 0.5}), fixed({img.cols - 0.5, m.base.y_at(img.cols) - 0.5})},
      kBase, thick);
  std::vector<cv::Point> outline;
  for (const auto& p : m.contour) outline.push_back(at(p.x_mm, p.h_mm));
  polyline(img, outline, kOutline, thick);
  if (!m.contour.empty()) {
    std::vector<cv::Point> bell;
    const double x0 = m.contour.front().x_mm, x1 = m.contour.back().x_mm;
    for (int k = 0; k <= 400; ++k) {
      const double x = x0 + (x1 - x0) * k / 400.0;
      bell.push_back(at(x, bell_height(m.bell, x)));
    }
    polyline(img, bell, kBell, thick);
  }
  for (const FlankLine* f : {&m.line.left, &m.line.right}) {
    if (!f->valid) continue;
    // From the toe (h = 0) to the apex height, so the line reads as the flank it measures.
    const double xa = -f->intercept / f->slope;
    const double xb = (m.pile_height_mm - f->intercept) / f->slope;
    polyline(img, {at(xa, 0), at(xb, m.pile_height_mm)}, kLine, thick);
  }
  char text[160];
  std::snprintf(text, sizeof text, "line %.2f / %.2f deg   bell %.2f deg   a %.1f c %.1f mm",
                m.line.angles.left, m.line.angles.right, m.gaussian.mean, m.bell.a, m.bell.c);
  const double scale = std::max(0.4, img.cols / 1600.0);
  cv::putText(img, text, {8, static_cast<int>(22 * scale + 6)}, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(0, 0, 0), 3 * thick, cv::LINE_AA);
  cv::putText(img, text, {8, static_cast<int>(22 * scale + 6)}, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), thick, cv::LINE_AA);
  return from_mat(img);
}

}  // namespace repose
