// Contact selection on a triangle mesh: which of a sphere's hits with a mesh count, so that a
// sphere on the shared edge of two triangles, or on a flat patch of many, is not pushed twice.
#pragma once

#include <vector>

#include "dem/vec3.hpp"
#include "dem/walls/triangle_mesh.hpp"

namespace repose {

// One candidate contact of a particle with triangle `triangle`: filled in by the caller with
// the closest point and the distance, then marked by resolve_mesh_contacts.
struct MeshHit {
  int triangle = -1;
  TriangleClosest closest;
  double distance = 0;  // centre to closest point
  bool active = false;  // in contact and kept by resolve_mesh_contacts
};

// Given all hits of one sphere (centre `centre`, radius `radius`, in mesh coordinates) with
// one mesh, closest point and distance filled in, sets `active` on those that count:
//  - only hits with distance < radius are considered, nearest first (ties: face before edge
//    before vertex, then lower triangle index, then earlier in `hits`);
//  - a hit is dropped if it names the same feature as a hit already kept (an edge or vertex
//    seen by each triangle sharing it);
//  - otherwise it is kept only if its closest point lies in front of the tangent plane of
//    every hit already kept, by more than 1e-5 * radius. The tangent plane of a kept hit
//    passes through its closest point with normal (centre - closest point) / distance (the
//    facet normal if the centre is on the surface); "in front" is the sphere-centre side.
// The nearest point of a flat patch, a convex ridge or a convex corner puts every other
// closest point of the patch on or behind its tangent plane, so they give one contact, while
// each face of a concave corner lies in front of the other's plane and gives its own. The
// tolerance treats creases flatter than about 0.26 degrees as flat, and absorbs the float32
// rounding of an STL surface's vertices as long as the radius exceeds about 0.6 % of their
// distance from the origin. `hits` is not reordered (the caller pairs each hit with its
// contact history) and nothing is allocated.
void resolve_mesh_contacts(const TriangleMesh& mesh, std::vector<MeshHit>& hits, const Vec3& centre,
                           double radius);

}  // namespace repose
