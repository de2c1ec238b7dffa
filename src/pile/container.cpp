// Container walls and insertion region (see container.hpp).
#include "pile/container.hpp"

#include <cmath>

namespace repose {

std::vector<int> add_container_walls(World& w, const ContainerSpec& c, double base_top) {
  const int mat = w.materials().id(c.material);
  const double z0 = base_top + c.lower_gap(), t = c.wall_thickness;
  if (!c.is_funnel())
    return {w.add_wall(make_shell_wall(
        "cylinder", mat, ShellGeometry::cylinder(0, 0, c.inner_diameter, z0, z0 + c.height, t)))};
  std::vector<int> walls;
  double cone_bottom = z0 + 0.5 * t;  // the rounded rim then ends at z0
  if (c.neck_height > 0) {
    walls.push_back(w.add_wall(make_shell_wall(
        "funnel neck", mat,
        ShellGeometry::cylinder(0, 0, c.outlet_diameter, z0, z0 + c.neck_height, t))));
    cone_bottom = z0 + c.neck_height;  // the cone's rim overlaps the neck's top rim
  }
  walls.push_back(w.add_wall(
      make_shell_wall("funnel cone", mat,
                      ShellGeometry::frustum(0, 0, c.outlet_diameter, c.top_diameter, cone_bottom,
                                             z0 + c.neck_height + c.cone_height, t))));
  return walls;
}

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
