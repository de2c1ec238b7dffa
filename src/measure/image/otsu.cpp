// Otsu's method: the split of the histogram that maximises the between-class variance.
#include "measure/image/otsu.hpp"

namespace repose {

OtsuSplit split_at(const std::array<double, 256>& hist, double threshold) {
  double w0 = 0, s0 = 0, w1 = 0, s1 = 0;
  for (int g = 0; g < 256; ++g) {
    if (g < threshold) {
      w0 += hist[g];
      s0 += g * hist[g];
    } else {
      w1 += hist[g];
      s1 += g * hist[g];
    }
  }
  OtsuSplit r;
  r.threshold = threshold;
  r.mean_low = w0 > 0 ? s0 / w0 : threshold;
  r.mean_high = w1 > 0 ? s1 / w1 : threshold;
  return r;
}

OtsuSplit otsu_split(const std::array<double, 256>& hist) {
  double total = 0, sum = 0;
  for (int g = 0; g < 256; ++g) {
    total += hist[g];
    sum += g * hist[g];
  }
  if (total <= 0) return {};
  double w0 = 0, s0 = 0, best_var = -1;
  int lo = 127, hi = 127;
  for (int g = 0; g < 255; ++g) {
    w0 += hist[g];
    s0 += g * hist[g];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double m0 = s0 / w0, m1 = (sum - s0) / w1;
    const double var = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (var > best_var * (1 + 1e-12)) {
      best_var = var;
      lo = hi = g;
    } else if (var >= best_var * (1 - 1e-12) && g == hi + 1) {
      hi = g;
    }
  }
  return split_at(hist, 0.5 * (lo + hi) + 0.5);  // "after g": between g and g + 1
}

}  // namespace repose
