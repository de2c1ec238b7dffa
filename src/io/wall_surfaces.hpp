// Walls as triangles for display (ParaView): a plane as a finite square patch, a shell of
// revolution as its inner and outer faces and flat end rims, a mesh as its own triangles.
// Each surface is translated by its wall's displacement. For viewing only: the contact code
// uses the exact geometry (a shell is drawn as the square-cornered box around its rounded
// rims, 64 facets around).
#pragma once

#include <array>
#include <vector>

#include "dem/vec3.hpp"
#include "dem/walls/wall.hpp"

namespace repose {

// Triangles sharing a point list, each tagged with the index of the wall it came from.
struct SurfaceTriangles {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> wall;  // one per triangle
};

// Facets around the axis of a shell: 64 keeps the chord error below 0.12 % of the radius.
inline constexpr int kShellSegments = 64;

// Appends the surface of `w`, tagging its triangles with `wall_index`. A plane becomes a
// square of half-size plane_half_size centred on the plane's point nearest the origin.
// Triangles are wound so their normals point away from the wall's material (for a plane:
// along its normal, into the particle side).
void append_wall_surface(const Wall& w, int wall_index, double plane_half_size,
                         SurfaceTriangles& out);

// Unit tangents (t1, t2) with t1 x t2 = n, for a unit n; any orientation about n.
std::array<Vec3, 2> plane_tangents(const Vec3& n);

}  // namespace repose
