// The least-squares straight line (see line_fit.hpp).
#include "numerics/line_fit.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace repose {

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw std::invalid_argument("fit_line: " + std::to_string(x.size()) + " x values but " +
                                std::to_string(y.size()) + " y values");
  LineFit f;
  f.count = static_cast<int>(x.size());
  if (f.count == 0) return f;
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
  }
  f.mean_x = sx / f.count;
  f.mean_y = sy / f.count;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - f.mean_x) * (x[k] - f.mean_x);
    sxy += (x[k] - f.mean_x) * (y[k] - f.mean_y);
  }
  if (f.count < 2 || !(sxx > 0)) return f;
  f.valid = true;
  f.slope = sxy / sxx;
  f.intercept = f.mean_y - f.slope * f.mean_x;
  double ss = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double e = (y[k] - f.mean_y) - f.slope * (x[k] - f.mean_x);
    ss += e * e;
  }
  f.residual_rms = std::sqrt(ss / f.count);
  if (f.count >= 3) {
    f.residual_sd = std::sqrt(ss / (f.count - 2));
    f.slope_se = std::sqrt(ss / (f.count - 2) / sxx);
  }
  return f;
}

}  // namespace repose
