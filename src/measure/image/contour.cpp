// Upper outline extraction (see contour.hpp).
#include "measure/image/contour.hpp"

#include <algorithm>

namespace repose {

std::vector<ContourPoint> upper_outline(const cv::Mat& gray, const cv::Mat& blob,
                                        const Binarized& bin, const BaseLine& base,
                                        double mm_per_px) {
  const LevelFrame frame(base);
  // Signed "pile-ness" of a grey value: > 0 on the pile side of the threshold.
  auto pile = [&](int i, int j) {
    const double g = gray.at<uchar>(i, j);
    return bin.pile_dark ? bin.threshold - g : g - bin.threshold;
  };
  std::vector<ContourPoint> out;
  for (int j = 0; j < blob.cols; ++j) {
    int r = 0;
    while (r < blob.rows && blob.at<uchar>(r, j) == 0) ++r;
    if (r == blob.rows) continue;
    // Pixel centres r - 0.5 (background) and r + 0.5 (pile): the edge is where the grey
    // values cross the threshold between them; half-way if they do not straddle it (the
    // clean-up moved the edge, or the picture has no grey transition).
    double y = r;
    if (r > 0) {
      const double p0 = pile(r - 1, j), p1 = pile(r, j);
      if (p0 <= 0 && p1 > 0) y = r - 0.5 + std::clamp(-p0 / (p1 - p0), 0.0, 1.0);
    }
    ContourPoint p;
    p.x_px = j + 0.5;
    p.y_px = y;
    p.x_mm = frame.s(p.x_px, p.y_px) * mm_per_px;
    p.h_mm = frame.h(p.x_px, p.y_px) * mm_per_px;
    out.push_back(p);
  }
  return out;
}

}  // namespace repose
