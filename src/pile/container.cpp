// The container's insertion region (see container.hpp); its walls are container_walls.cpp, so
// that the scenario checks, which need the region, do not pull the engine in.
#include "pile/container.hpp"

#include <cmath>

namespace repose {

InsertionReach container_insertion_reach(const ContainerSpec& c, double clearance) {
  if (!c.is_funnel()) {
    const double R = 0.5 * c.inner_diameter - clearance;
    return [R](double, double r) { return R - r; };
  }
  // On the cone a sphere's clearance is measured normal to the slanted face: a horizontal
  // gap of r / cos(alpha), alpha the half-angle of the cone.
  const double tan_a = 0.5 * (c.top_diameter - c.outlet_diameter) / c.cone_height;
  const double sec_a = std::sqrt(1.0 + tan_a * tan_a);
  return [c, clearance, sec_a](double z, double r) {
    if (z <= c.neck_height) return 0.5 * c.outlet_diameter - clearance - r;
    return c.inner_radius_at(z) - (clearance + r) * sec_a;
  };
}

}  // namespace repose
