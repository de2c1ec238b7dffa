// Generated triangle meshes: an open cylinder tube and a flat rectangle, with vertices
// computed so shared ones are bit-identical. The contract is in mesh_shapes.hpp.
#include "dem/walls/mesh_shapes.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "dem/errors.hpp"

namespace repose {
namespace {

using TriangleList = std::vector<std::array<Vec3, 3>>;

}  // namespace

TriangleMesh make_tube_mesh(double r, double z0, double z1, int segments) {
  if (!(r > 0) || !std::isfinite(r)) {
    throw InputError("tube mesh: radius must be positive and finite, got " + std::to_string(r));
  }
  if (!(z1 > z0) || !std::isfinite(z0) || !std::isfinite(z1)) {
    throw InputError("tube mesh: need finite z0 < z1, got z0 = " + std::to_string(z0) +
                     ", z1 = " + std::to_string(z1));
  }
  if (segments < 3) {
    throw InputError("tube mesh: need at least 3 segments, got " + std::to_string(segments));
  }
  // Vertices lie on radius r, so the flat facets come in to r*cos(pi/segments) at their
  // middles: a particle can touch the wall slightly inside radius r. Each angle is computed
  // once per index so the two triangles sharing a vertex get bit-identical coordinates.
  std::vector<Vec3> ring(segments);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    ring[k] = {r * std::cos(angle), r * std::sin(angle), 0.0};
  }
  TriangleList triangles;
  triangles.reserve(2 * segments);
  for (int k = 0; k < segments; ++k) {
    const Vec3& p = ring[k];
    const Vec3& q = ring[(k + 1) % segments];
    const Vec3 bottom_k{p.x, p.y, z0}, bottom_next{q.x, q.y, z0};
    const Vec3 top_k{p.x, p.y, z1}, top_next{q.x, q.y, z1};
    // Counter-clockwise seen from the axis: normals point inwards, towards the particles.
    triangles.push_back({bottom_k, top_next, bottom_next});
    triangles.push_back({bottom_k, top_k, top_next});
  }
  return TriangleMesh::from_triangles(triangles, 0.0);
}

TriangleMesh make_rectangle_mesh(double x0, double x1, double y0, double y1, double z, int nx,
                                 int ny) {
  if (!(x1 > x0) || !(y1 > y0) || !std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) ||
      !std::isfinite(y1) || !std::isfinite(z)) {
    throw InputError("rectangle mesh: need finite x0 < x1 and y0 < y1");
  }
  if (nx < 1 || ny < 1) {
    throw InputError("rectangle mesh: need nx, ny >= 1, got " + std::to_string(nx) + ", " +
                     std::to_string(ny));
  }
  // Grid coordinates are computed from the index alone, so shared vertices are bit-identical
  // and weld exactly.
  const auto grid = [&](int i, int j) {
    // The far ends are taken as given so the mesh spans exactly [x0,x1] x [y0,y1].
    const double x = i == nx ? x1 : x0 + (x1 - x0) * i / nx;
    const double y = j == ny ? y1 : y0 + (y1 - y0) * j / ny;
    return Vec3{x, y, z};
  };
  TriangleList triangles;
  triangles.reserve(2 * std::size_t(nx) * std::size_t(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // Counter-clockwise seen from above: normals point to +z.
      triangles.push_back({grid(i, j), grid(i + 1, j), grid(i + 1, j + 1)});
      triangles.push_back({grid(i, j), grid(i + 1, j + 1), grid(i, j + 1)});
    }
  }
  return TriangleMesh::from_triangles(triangles, 0.0);
}

}  // namespace repose
