// Thin shell of revolution about a vertical axis: the finite hollow cylinder (lifting
// cylinder) and the cone frustum (funnel). In the meridian half-plane (r, z) the shell is
// a straight segment swept by a disc of radius half_thickness, so it has an inner face, an
// outer face and rounded rims: a particle cannot slip under the lower edge.
#pragma once

#include <algorithm>
#include <cmath>

#include "dem/vec3.hpp"

namespace repose {

struct ShellGeometry {
  double axis_x = 0, axis_y = 0;  // the vertical axis through (axis_x, axis_y)
  double r0 = 0, z0 = 0;          // lower end of the mid-surface segment
  double r1 = 0, z1 = 0;          // upper end
  double half_thickness = 0;

  // Hollow cylinder of the given inner diameter, from z_bottom to z_top, wall thickness t.
  static ShellGeometry cylinder(double axis_x, double axis_y, double inner_diameter,
                                double z_bottom, double z_top, double thickness) {
    const double r = 0.5 * inner_diameter + 0.5 * thickness;
    return {axis_x,         axis_y, r, z_bottom + 0.5 * thickness, r, z_top - 0.5 * thickness,
            0.5 * thickness};
  }
  // Cone frustum (funnel) whose inner face has diameter d_bottom at z_bottom and d_top at
  // z_top: the faces are offset normal to the slanted mid-surface, so the mid-surface lies
  // h / cos(alpha) further out horizontally (alpha: the half-angle of the cone).
  static ShellGeometry frustum(double axis_x, double axis_y, double d_bottom, double d_top,
                               double z_bottom, double z_top, double thickness) {
    const double h = 0.5 * thickness;
    const double slope = 0.5 * (d_top - d_bottom) / (z_top - z_bottom);
    const double offset = h * std::sqrt(1.0 + slope * slope);
    return {axis_x, axis_y, 0.5 * d_bottom + offset, z_bottom, 0.5 * d_top + offset, z_top, h};
  }

  struct Closest {
    Vec3 point;       // closest point of the shell's surface
    double distance;  // from the particle centre to that point (negative if inside the shell)
    Vec3 normal;      // unit vector from the particle centre towards the shell
  };

  Closest closest(const Vec3& p) const {
    const double dx = p.x - axis_x, dy = p.y - axis_y;
    const double rp = std::sqrt(dx * dx + dy * dy);
    // Radial unit vector of the particle's meridian plane (any one on the axis).
    const double ex = rp > 0 ? dx / rp : 1.0, ey = rp > 0 ? dy / rp : 0.0;
    // Closest point on the segment in the (r, z) plane.
    const double sr = r1 - r0, sz = z1 - z0;
    const double len2 = sr * sr + sz * sz;
    double t = len2 > 0 ? ((rp - r0) * sr + (p.z - z0) * sz) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double cr = r0 + t * sr, cz = z0 + t * sz;
    double ur = rp - cr, uz = p.z - cz;  // from the segment to the centre
    double d = std::sqrt(ur * ur + uz * uz);
    if (d > 0) {
      ur /= d;
      uz /= d;
    } else {  // centre on the mid-surface: push along the segment's normal
      const double l = std::sqrt(len2);
      ur = l > 0 ? sz / l : 1.0;
      uz = l > 0 ? -sr / l : 0.0;
    }
    Closest c;
    const double sr_c = cr + half_thickness * ur, sz_c = cz + half_thickness * uz;
    c.point = {axis_x + sr_c * ex, axis_y + sr_c * ey, sz_c};
    c.distance = d - half_thickness;
    c.normal = {-ur * ex, -ur * ey, -uz};
    return c;
  }
};

}  // namespace repose
