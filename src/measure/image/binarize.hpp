// From grey to pile / not pile: a global threshold (Otsu refined to the midpoint of the two
// class means, or given), the pile's polarity (darker or lighter than the background, told or
// judged from the top rows, which show background in a side view), a morphological
// clean-up, and the largest connected blob that stands on the base line.
#pragma once

#include <opencv2/core.hpp>

#include "measure/image/base_line.hpp"
#include "measure/image/filled_corners.hpp"

namespace repose {

enum class PilePolarity { automatic, dark, light };

struct BinarizeOptions {
  double threshold = -1.0;  // grey level in [0, 255]; < 0: automatic (Otsu)
  PilePolarity polarity = PilePolarity::automatic;
};

struct Binarized {
  cv::Mat mask;            // CV_8U, 255 where pile-coloured
  double threshold = 0.0;  // the grey level used
  bool pile_dark = true;
  double background_grey = 0.0, pile_grey = 0.0;  // class means
};

// When `base` is given only the part of the picture above it (the plate left out) sets the
// automatic threshold. Filled corners take no part in the threshold or the polarity and are
// never pile.
Binarized binarize(const cv::Mat& gray, const BaseLine* base, const BinarizeOptions& options,
                   const FilledCorners& corners = {});

// The largest 8-connected blob of `mask` whose lowest pixel is within 4 px of the base line
// (pixels below the line are not pile); with no base line, the largest blob of all. Returns
// an empty Mat when there is none.
cv::Mat pile_blob(const cv::Mat& mask, const BaseLine* base);

// The bottom of a blob: a level line under its lowest pixel row.
BaseLine blob_bottom(const cv::Mat& blob);

}  // namespace repose
