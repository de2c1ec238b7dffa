// The upper outline of the pile blob as height above the base line against position along
// it, in millimetres: one point per image column, read to a fraction of a pixel where the
// grey values cross the threshold.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "measure/image/base_line.hpp"
#include "measure/image/binarize.hpp"

namespace repose {

struct ContourPoint {
  double x_px = 0, y_px = 0;  // continuous image coordinates of the outline
  double x_mm = 0, h_mm = 0;  // along the base line from the image's left edge, and above it
};

std::vector<ContourPoint> upper_outline(const cv::Mat& gray, const cv::Mat& blob,
                                        const Binarized& bin, const BaseLine& base,
                                        double mm_per_px);

}  // namespace repose
