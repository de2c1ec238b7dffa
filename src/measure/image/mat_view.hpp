// Between RasterImage (plain data at the library's edge) and cv::Mat (inside the pipeline).
// Internal to src/measure/image/.
#pragma once

#include <opencv2/core.hpp>

#include "measure/image/raster_image.hpp"

namespace repose {

// A deep copy as an 8-bit Mat of 1 or 3 channels.
cv::Mat to_mat(const RasterImage& image);
// A deep copy of an 8-bit Mat of 1 or 3 channels.
RasterImage from_mat(const cv::Mat& mat);
// 8-bit grey, whatever the input has.
cv::Mat to_gray(const RasterImage& image);

}  // namespace repose
