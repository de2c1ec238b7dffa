// Infinite plane wall, one-sided: particles live on the side its normal points to.
#pragma once

#include "dem/vec3.hpp"

namespace repose {

struct PlaneGeometry {
  Vec3 point;   // any point on the plane (at zero displacement)
  Vec3 normal;  // unit normal into the particle side

  // Signed distance of a particle centre from the plane (negative: behind it).
  double signed_distance(const Vec3& p) const { return dot(p - point, normal); }
  // Closest point of the surface.
  Vec3 closest_point(const Vec3& p) const { return p - signed_distance(p) * normal; }
};

}  // namespace repose
