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

}  // namespace repose
