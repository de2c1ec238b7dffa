// Plate edge detection in the margin strips and the levelled frame (see base_line.hpp).
#include "measure/image/base_line.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "measure/image/otsu.hpp"
#include "numerics/line_fit.hpp"

namespace repose {
namespace {

struct EdgePoint {
  double x, y;
};

// Edge points of the bottom band of one strip of columns [j0, j1), or none when the strip
// does not show two clearly different grey levels with the lower one at the bottom. Only the
// pixels inside the picture count: a column runs from its highest to its lowest one.
std::vector<EdgePoint> strip_edges(const cv::Mat& smooth, int j0, int j1,
                                   const FilledCorners& corners) {
  std::array<double, 256> hist{};
  for (int i = 0; i < smooth.rows; ++i)
    for (int j = j0; j < j1; ++j)
      if (!corners.is_outside(i, j)) hist[smooth.at<uchar>(i, j)] += 1;
  const OtsuSplit split = otsu_split(hist);
  // Pure noise split in two has class means about 1.6 sigma apart; a plate is far more.
  if (split.mean_high - split.mean_low < 25.0) return {};
  const double t = split.threshold;
  std::vector<EdgePoint> points;
  for (int j = j0; j < j1; ++j) {
    int top = 0, last = smooth.rows - 1;
    while (top < last && corners.is_outside(top, j)) ++top;
    while (last > top && corners.is_outside(last, j)) --last;
    auto high = [&](int i) { return smooth.at<uchar>(i, j) > t; };
    const bool bottom = high(last);
    if (high(top) == bottom) continue;
    int r = last;
    while (r > top && high(r - 1) == bottom) --r;
    if (last + 1 - r < 2) continue;  // a one-row band is noise, not a plate
    const double g0 = smooth.at<uchar>(r - 1, j), g1 = smooth.at<uchar>(r, j);
    const double frac = g1 != g0 ? std::clamp((t - g0) / (g1 - g0), 0.0, 1.0) : 0.5;
    points.push_back({j + 0.5, r - 0.5 + frac});
  }
  // Most columns of the strip must agree that there is a band at the bottom.
  if (points.size() < 0.6 * (j1 - j0)) return {};
  return points;
}

// The least-squares line through the edge points; none unless they span two columns (points
// from both strips always do).
std::optional<BaseLine> fit_base_line(const std::vector<EdgePoint>& p) {
  std::vector<double> x, y;
  for (const auto& q : p) {
    x.push_back(q.x);
    y.push_back(q.y);
  }
  const LineFit f = fit_line(x, y);
  if (!f.valid) return std::nullopt;
  BaseLine l;
  l.slope = f.slope;
  l.row0 = f.intercept;
  l.residual_px = f.residual_rms;
  return l;
}

}  // namespace

std::optional<BaseLine> find_plate_line(const cv::Mat& gray, const FilledCorners& corners) {
  if (gray.cols < 40 || gray.rows < 10) return std::nullopt;
  cv::Mat smooth;
  cv::medianBlur(gray, smooth, 5);  // grain noise must not cut the plate band short
  const int strip = std::max(4, gray.cols / 25);
  std::vector<EdgePoint> left = strip_edges(smooth, 0, strip, corners);
  const std::vector<EdgePoint> right = strip_edges(smooth, gray.cols - strip, gray.cols, corners);
  if (left.empty() || right.empty()) return std::nullopt;
  left.insert(left.end(), right.begin(), right.end());
  const std::optional<BaseLine> first = fit_base_line(left);
  if (!first) return std::nullopt;
  std::vector<EdgePoint> kept;
  for (const auto& q : left)
    if (std::abs(q.y - first->y_at(q.x)) <= 3.0) kept.push_back(q);
  if (kept.size() < 0.8 * left.size()) return std::nullopt;
  std::optional<BaseLine> line = fit_base_line(kept);
  if (!line || line->residual_px > 1.5) return std::nullopt;
  line->from_plate = true;
  return line;
}

LevelFrame::LevelFrame(const BaseLine& line) : y0_(line.row0) {
  const double norm = std::hypot(1.0, line.slope);
  ux_ = 1.0 / norm;
  uy_ = line.slope / norm;
}

double LevelFrame::s(double x, double y) const {
  return x * ux_ + (y - y0_) * uy_;
}

// The upward normal is (uy, -ux): y grows downwards in an image.
double LevelFrame::h(double x, double y) const {
  return x * uy_ - (y - y0_) * ux_;
}

cv::Point2d LevelFrame::to_image(double s, double h) const {
  return {s * ux_ + h * uy_, y0_ + s * uy_ - h * ux_};
}

double LevelFrame::tilt_deg() const {
  return std::atan2(uy_, ux_) * 180.0 / M_PI;
}

}  // namespace repose
