// The least-squares straight line y = intercept + slope * x, fitted on centred data.
#pragma once

#include <limits>
#include <span>

namespace repose {

struct LineFit {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int count = 0;  // points given
  // The means of x and y (NaN without points): the line passes through them.
  double mean_x = kNaN, mean_y = kNaN;
  // NaN unless valid.
  double slope = kNaN, intercept = kNaN;
  // From the residuals e = y - intercept - slope * x, NaN unless valid; residual_sd and
  // slope_se have n - 2 degrees of freedom and so also need 3 points.
  double residual_rms = kNaN;  // sqrt(sum e^2 / n)
  double residual_sd = kNaN;   // sqrt(sum e^2 / (n - 2))
  double slope_se = kNaN;      // the slope's standard error, residual_sd / sqrt(sum (x - mean_x)^2)
  bool valid = false;          // at least 2 points and x not all the same
};

// Ordinary least squares of y on x (of the same length; std::invalid_argument if not). The
// means are subtracted before any product is summed, so that x far from 0 with a small spread
// (r ~ 0.1 m, spread a few mm) keeps the digits that raw sums of x^2 and x y would lose.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

}  // namespace repose
