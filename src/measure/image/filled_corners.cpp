// Detection of flat-filled corner triangles (see filled_corners.hpp).
#include "measure/image/filled_corners.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace repose {
namespace {

constexpr int kTolerance = 10;  // grey levels: JPEG blocks around the fill's edge ring a little
constexpr int kGap = 3;         // a run of fill along an edge survives 2 pixels that are not

// One corner: the pixel (r0, c0) and the directions (dr, dc) into the picture.
struct Corner {
  int r0, c0, dr, dc;
};

// The triangle of a corner with legs a (along the row) and b (along the column) as a signed
// distance from its long side: > 0 towards the corner, in pixels.
struct Triangle {
  double a, b;
  double depth(const Corner& k, int i, int j) const {
    const double x = std::abs(j + 0.5 - (k.c0 + (k.dc < 0 ? 1 : 0)));
    const double y = std::abs(i + 0.5 - (k.r0 + (k.dr < 0 ? 1 : 0)));
    // The long side runs from (a, 0) to (0, b): x / a + y / b = 1.
    return (1.0 - x / a - y / b) * a * b / std::hypot(a, b);
  }
};

// The pixel box a triangle widened by `margin` px past its long side reaches into, whose
// legs stretch by the margin over the sine of their angles with that side.
cv::Size reach(const Triangle& t, double margin) {
  const double h = std::hypot(t.a, t.b);
  return {static_cast<int>(std::ceil(t.a + margin * h / t.b)),
          static_cast<int>(std::ceil(t.b + margin * h / t.a))};
}

// The triangle holds the grey away from its long side, and beyond it (2-4 px out) the photo
// mostly does not: a flat or noisy region of the photo's own is no fill.
bool filled_triangle(const cv::Mat& gray, const Corner& k, const Triangle& t, int grey) {
  long inner = 0, inner_flat = 0, beyond = 0, beyond_flat = 0;
  const cv::Size box = reach(t, 4.0);
  for (int y = 0; y < std::min(gray.rows, box.height); ++y)
    for (int x = 0; x < std::min(gray.cols, box.width); ++x) {
      const int i = k.r0 + k.dr * y, j = k.c0 + k.dc * x;
      const double depth = t.depth(k, i, j);
      const bool flat = std::abs(gray.at<uchar>(i, j) - grey) <= kTolerance;
      if (depth >= 1.5) {  // the edge's blend is not flat
        ++inner;
        inner_flat += flat;
      } else if (depth < -2.0 && depth >= -4.0) {
        ++beyond;
        beyond_flat += flat;
      }
    }
  return inner >= 10 && inner_flat >= 0.95 * inner && beyond >= 10 && beyond_flat <= 0.5 * beyond;
}

}  // namespace

FilledCorners find_filled_corners(const cv::Mat& gray) {
  FilledCorners f;
  f.outside = cv::Mat::zeros(gray.size(), CV_8U);
  const int rows = gray.rows, cols = gray.cols;
  if (rows < 4 || cols < 4) return f;
  const Corner corners[] = {
      {0, 0, 1, 1}, {0, cols - 1, 1, -1}, {rows - 1, 0, -1, 1}, {rows - 1, cols - 1, -1, -1}};
  for (const Corner& k : corners) {
    // The fill's grey: the median of the corner's 3 x 3 pixels (JPEG moves single ones).
    uchar block[9];
    for (int q = 0; q < 9; ++q)
      block[q] = gray.at<uchar>(k.r0 + k.dr * (q / 3), k.c0 + k.dc * (q % 3));
    std::nth_element(block, block + 4, block + 9);
    const int grey = block[4];
    auto fill = [&](int i, int j) { return std::abs(gray.at<uchar>(i, j) - grey) <= kTolerance; };
    // A run along an edge ends at its last fill pixel before kGap pixels that are not: JPEG's
    // ringing beside the fill's edge knocks out a pixel here and there.
    auto run = [&](int length, auto is_fill) {
      int end = 0;
      for (int q = 0; q < length && q - end < kGap; ++q)
        if (is_fill(q)) end = q + 1;
      return end;
    };
    const int a = run(cols, [&](int q) { return fill(k.r0, k.c0 + k.dc * q); });
    const int b = run(rows, [&](int q) { return fill(k.r0 + k.dr * q, k.c0); });
    // A run along a whole edge is a flat photo (an overexposed sky), not a corner.
    if (a < 2 || b < 2 || a > cols - kGap || b > rows - kGap) continue;
    // A pixel reads as fill only when the fill covers it whole, so a run ends where the
    // triangle is one pixel thick: a ~ A (1 - 1/B) for legs A and B, and b likewise. Solved
    // for the legs (a few fixed-point steps), which matters for a thin triangle's long leg.
    Triangle t{a + 0.5, b + 0.5};
    for (int step = 0; step < 8; ++step) {
      const double leg_a = (a + 0.5) * t.b / (t.b - 1.0);
      t.b = (b + 0.5) * leg_a / (leg_a - 1.0);
      t.a = leg_a;
    }
    if (!filled_triangle(gray, k, t, grey)) continue;
    ++f.count;
    const cv::Size box = reach(t, kFillMargin);
    for (int y = 0; y < std::min(rows, box.height); ++y)
      for (int x = 0; x < std::min(cols, box.width); ++x) {
        const int i = k.r0 + k.dr * y, j = k.c0 + k.dc * x;
        if (t.depth(k, i, j) > -kFillMargin) f.outside.at<uchar>(i, j) = 255;
      }
  }
  return f;
}

}  // namespace repose
