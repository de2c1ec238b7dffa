// The Theil–Sen straight line y = intercept + slope * x: the slope is the median of the
// slopes between all pairs of points, the intercept the median of y - slope * x. Up to
// about 29 % of the points can be anywhere without moving it far, which is what a pile's
// loose grains and missing surface particles need.
#pragma once

#include <limits>
#include <span>
#include <vector>

namespace repose {

struct RobustLine {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int count = 0;  // points given
  double slope = kNaN, intercept = kNaN;
  bool valid = false;  // at least 2 points with different x
};

// The median of v (the mean of the middle two for an even count; NaN when v is empty).
double median(std::vector<double> v);

// x and y of the same length (std::invalid_argument if not). Pairs with equal x are skipped.
RobustLine fit_theil_sen(std::span<const double> x, std::span<const double> y);

}  // namespace repose
