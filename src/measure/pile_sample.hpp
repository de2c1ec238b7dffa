// The particles of a settled pile as the measurement sees them: centres and radii only.
// The caller leaves out the base layer (and anything else that is not pile).
#pragma once

#include <vector>

#include "dem/vec3.hpp"

namespace repose {

struct PileSample {
  std::vector<Vec3> centre;    // m
  std::vector<double> radius;  // m, same length as centre
};

// The mean particle diameter d, the unit of the measurement's lengths, in m times `unit`
// (1e3: mm); 0 when empty. The sum is scaled before the division, so that mm and m values
// round alike wherever they are taken.
inline double mean_diameter(const PileSample& s, double unit = 1.0) {
  double sum = 0;
  for (double r : s.radius) sum += 2 * r;
  return s.radius.empty() ? 0.0 : unit * sum / static_cast<double>(s.radius.size());
}

}  // namespace repose
