// Triangulation of each wall geometry for display.
#include "io/wall_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace repose {

std::array<Vec3, 2> plane_tangents(const Vec3& n) {
  // Cross with the coordinate axis least aligned with n: never close to parallel.
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const Vec3 a =
      (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  Vec3 t1 = cross(n, a);
  t1 *= 1.0 / norm(t1);
  return {t1, cross(n, t1)};
}

namespace {

void add_triangle(SurfaceTriangles& out, int a, int b, int c, int wall_index) {
  out.triangles.push_back({a, b, c});
  out.wall.push_back(wall_index);
}

void append_plane(const PlaneGeometry& g, const Vec3& shift, int wall_index, double half,
                  SurfaceTriangles& out) {
  const Vec3 centre = dot(g.point, g.normal) * g.normal + shift;
  const auto [t1, t2] = plane_tangents(g.normal);
  const int base = static_cast<int>(out.points.size());
  out.points.push_back(centre - half * t1 - half * t2);
  out.points.push_back(centre + half * t1 - half * t2);
  out.points.push_back(centre + half * t1 + half * t2);
  out.points.push_back(centre - half * t1 + half * t2);
  // Counter-clockwise seen from the particle side, since t1 x t2 = normal.
  add_triangle(out, base, base + 1, base + 2, wall_index);
  add_triangle(out, base, base + 2, base + 3, wall_index);
}

// The shell's cross-section in the meridian plane is the mid-surface segment swept by a
// disc of radius h. It is drawn as the rectangle around that: offset by -h and +h along the
// segment's normal, and extended by h past each end so the flat rims sit where the rounded
// ones reach (a cylinder then spans exactly z_bottom..z_top). Revolving the four corners
// gives four rings of points; the bands of quads between them are the faces and the rims.
void append_shell(const ShellGeometry& g, const Vec3& shift, int wall_index,
                  SurfaceTriangles& out) {
  const double sr = g.r1 - g.r0, sz = g.z1 - g.z0;
  const double len = std::sqrt(sr * sr + sz * sz);
  // Unit direction of the segment and its normal in the (r, z) plane (for an upward
  // segment the normal points away from the axis); a point segment is a torus, drawn as a
  // short upright band.
  const double dr = len > 0 ? sr / len : 0.0, dz = len > 0 ? sz / len : 1.0;
  const double nr = dz, nz = -dr;
  const double h = g.half_thickness;
  struct RZ {
    double r, z;
  };
  const auto corner = [&](double r, double z, double along, double across) {
    // A face reaching past the axis is clamped onto it rather than folded through it.
    return RZ{std::max(0.0, r + along * dr + across * nr), z + along * dz + across * nz};
  };
  // Outline order in1, in0, out0, out1: each band's normal then points out of the material
  // (inner face towards the axis side, rims beyond the segment's ends, outer face away).
  const RZ outline[4] = {corner(g.r1, g.z1, h, -h), corner(g.r0, g.z0, -h, -h),
                         corner(g.r0, g.z0, -h, h), corner(g.r1, g.z1, h, h)};
  const int n = kShellSegments;
  const int base = static_cast<int>(out.points.size());
  for (const RZ& p : outline) {
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * 3.14159265358979323846 * k / n;
      out.points.push_back(
          Vec3{g.axis_x + p.r * std::cos(phi), g.axis_y + p.r * std::sin(phi), p.z} + shift);
    }
  }
  for (int band = 0; band < 4; ++band) {
    const int p = base + band * n, q = base + ((band + 1) % 4) * n;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      add_triangle(out, p + k, p + k1, q + k1, wall_index);
      add_triangle(out, p + k, q + k1, q + k, wall_index);
    }
  }
}

void append_mesh(const TriangleMesh& m, const Vec3& shift, int wall_index, SurfaceTriangles& out) {
  const int base = static_cast<int>(out.points.size());
  for (int v = 0; v < m.vertex_count(); ++v) out.points.push_back(m.vertex(v) + shift);
  for (int t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangle(t);
    add_triangle(out, base + tri[0], base + tri[1], base + tri[2], wall_index);
  }
}

}  // namespace

void append_wall_surface(const Wall& w, int wall_index, double plane_half_size,
                         SurfaceTriangles& out) {
  std::visit(
      [&](const auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, PlaneGeometry>) {
          append_plane(g, w.displacement, wall_index, plane_half_size, out);
        } else if constexpr (std::is_same_v<G, ShellGeometry>) {
          append_shell(g, w.displacement, wall_index, out);
        } else {
          if (g) append_mesh(*g, w.displacement, wall_index, out);
        }
      },
      w.geometry);
}

}  // namespace repose
