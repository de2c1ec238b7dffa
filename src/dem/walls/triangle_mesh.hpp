// Triangle-mesh wall geometry: a welded triangle mesh (from triangles or an STL file) and the
// closest point on a triangle with the feature it lies on (face, edge, vertex). Which of a
// sphere's hits count is decided in mesh_contacts.hpp; generated shapes are in mesh_shapes.hpp.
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

}  // namespace repose
