// The mean and sample standard deviation (see mean_std.hpp).
#include "numerics/mean_std.hpp"

#include <cmath>

namespace repose {

MeanStd mean_std(std::span<const double> values) {
  MeanStd m;
  double sum = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++m.count;
  if (m.count == 0) return m;
  m.mean = sum / m.count;
  if (m.count < 2) return m;
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(ss / (m.count - 1));
  return m;
}

}  // namespace repose
