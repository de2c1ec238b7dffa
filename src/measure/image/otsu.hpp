// Otsu's threshold on a 256-bin grey histogram, with the two class means (used both to
// binarize the pile and to tell whether a strip of the picture shows two grey levels).
#pragma once

#include <array>

namespace repose {

struct OtsuSplit {
  double threshold = 127.5;  // grey values above it are the high class
  double mean_low = 0.0, mean_high = 0.0;
};

// The split maximising the between-class variance; where a range of splits ties (an empty
// gap in the histogram) its middle is taken.
OtsuSplit otsu_split(const std::array<double, 256>& histogram);

// The class means below and above a given threshold.
OtsuSplit split_at(const std::array<double, 256>& histogram, double threshold);

}  // namespace repose
