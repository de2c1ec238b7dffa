// Analytic piles for measurement tests: cones of equal spheres whose angle is known exactly.
#pragma once

#include <cmath>

#include "measure/pile_sample.hpp"

namespace repose::testing {

// Columns of spheres of diameter d on a hexagonal grid of spacing d under a cone of the given
// base radius and angle alpha, apex above (cx, cy). The top sphere of each column touches the
// cone with its top (z+R is the cone's height there); the spheres below fill the column down
// to base_z. Columns too short for one whole sphere are left out, as a real toe has none.
inline PileSample column_cone(double alpha_deg, double base_radius, double d, double cx = 0,
                              double cy = 0, double base_z = 0) {
  const double R = d / 2, slope = std::tan(alpha_deg * M_PI / 180), H = base_radius * slope;
  PileSample s;
  const int n = static_cast<int>(base_radius / d) + 2;
  for (int j = -2 * n; j <= 2 * n; ++j)
    for (int i = -n; i <= n; ++i) {
      const double y = j * d * std::sqrt(3.0) / 2, x = (i + (j % 2 != 0 ? 0.5 : 0.0)) * d;
      const double h = H - slope * std::hypot(x, y);
      if (h < d) continue;
      for (double z = h - R; z >= R - 1e-12; z -= d) {
        s.centre.push_back({cx + x, cy + y, base_z + z});
        s.radius.push_back(R);
      }
    }
  return s;
}

}  // namespace repose::testing
