// The mean and sample standard deviation of the finite values of a list.
#pragma once

#include <limits>
#include <span>

namespace repose {

struct MeanStd {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int count = 0;       // finite values
  double mean = kNaN;  // NaN when count == 0
  double std = kNaN;   // sample standard deviation (n - 1), NaN when count < 2
};

// NaN and infinite values are left out (a run or a view without an angle does not count);
// the rest are summed in order, the mean is taken first and the deviations from it squared.
MeanStd mean_std(std::span<const double> values);

}  // namespace repose
