// Triangle-mesh wall geometry: STL reading (ASCII and binary), vertex welding, closest
// point on a triangle with the feature it lies on (face, edge, vertex), and the rule that
// decides which of a sphere's hits count, so that a sphere on the shared edge of two
// triangles, or on a flat patch of many, is not pushed twice.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dem/vec3.hpp"

namespace repose {

enum class MeshFeature { face, edge, vertex };

// Closest point of one triangle to a point, and the feature it lies on. Feature ids use the
// mesh's welded vertex ids: a face is its triangle index (a = t, b = -1), an edge is its two
// vertex ids with a < b, a vertex is (a = id, b = -1).
struct TriangleClosest {
  Vec3 point;
  MeshFeature feature = MeshFeature::face;
  int a = -1, b = -1;
};

// One candidate contact of a particle with triangle `triangle`: filled in by the caller with
// the closest point and the distance, then marked by resolve_mesh_contacts.
struct MeshHit {
  int triangle = -1;
  TriangleClosest closest;
  double distance = 0;  // centre to closest point
  bool active = false;  // in contact and kept by resolve_mesh_contacts
};

class TriangleMesh {
 public:
  // Reads ASCII or binary STL (detected from the content, not the extension). Coordinates
  // are multiplied by `scale` (e.g. 0.001 for a file in millimetres). Throws InputError
  // naming the file for an unreadable, empty, truncated or malformed file.
  static TriangleMesh from_stl(const std::string& path, double scale = 1.0);
  // Builds a mesh from triangles; vertices closer than weld_tolerance are merged.
  // Degenerate (zero-area) triangles are dropped.
  static TriangleMesh from_triangles(const std::vector<std::array<Vec3, 3>>& triangles,
                                     double weld_tolerance = 1e-9);

  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }
  const std::array<int, 3>& triangle(int t) const { return triangles_[t]; }
  const Vec3& vertex(int v) const { return vertices_[v]; }
  const Vec3& bbox_min() const { return bbox_min_; }
  const Vec3& bbox_max() const { return bbox_max_; }

  // Closest point of triangle t to p (in mesh coordinates).
  TriangleClosest closest_point(int t, const Vec3& p) const;

  // Squared distance from p to the axis-aligned box of triangle t (0 inside): a cheap
  // lower bound used to build candidate lists.
  double box_distance2(int t, const Vec3& p) const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Vec3> tri_min_, tri_max_;
  Vec3 bbox_min_, bbox_max_;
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

// Meshed shapes for tests and examples: an open cylinder tube (inner radius r) from z0 to z1
// with `segments` facets around, and a flat rectangle [x0,x1]x[y0,y1] at height z split in
// nx*ny*2 triangles.
TriangleMesh make_tube_mesh(double r, double z0, double z1, int segments);
TriangleMesh make_rectangle_mesh(double x0, double x1, double y0, double y1, double z, int nx,
                                 int ny);

}  // namespace repose
