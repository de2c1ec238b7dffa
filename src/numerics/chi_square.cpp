// The chi-square quantile: a table where the Wilson-Hilferty cube is poor, the cube beyond.
#include "numerics/chi_square.hpp"

#include <cmath>

namespace repose {

double chi_square_95(int dof) {
  // chi^2(0.95, k) for k = 1 ... 30 (standard tables).
  static constexpr double kTable[30] = {
      3.8415,  5.9915,  7.8147,  9.4877,  11.0705, 12.5916, 14.0671, 15.5073, 16.9190, 18.3070,
      19.6751, 21.0261, 22.3620, 23.6848, 24.9958, 26.2962, 27.5871, 28.8693, 30.1435, 31.4104,
      32.6706, 33.9244, 35.1725, 36.4150, 37.6525, 38.8851, 40.1133, 41.3371, 42.5570, 43.7730};
  if (dof < 1) return std::nan("");
  if (dof <= 30) return kTable[dof - 1];
  const double z = 1.6448536269514722, k = dof, a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}

}  // namespace repose
