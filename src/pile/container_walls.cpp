// The container as walls of the engine (see container.hpp).
#include "pile/container.hpp"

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

}  // namespace repose
