// A wall: a geometry (plane, axisymmetric shell, triangle mesh), its material, and a
// prescribed linear velocity. Walls translate rigidly; the geometry is stored at zero
// displacement and queried at (point - displacement).
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "dem/vec3.hpp"
#include "dem/walls/axisymmetric_shell.hpp"
#include "dem/walls/plane.hpp"
#include "dem/walls/triangle_mesh.hpp"

namespace repose {

using WallGeometry =
    std::variant<PlaneGeometry, ShellGeometry, std::shared_ptr<const TriangleMesh>>;

struct Wall {
  std::string name;
  int material = -1;
  WallGeometry geometry;
  Vec3 velocity;       // prescribed (m/s); change it between steps to start or stop a motion
  Vec3 displacement;   // translation since the wall was created (m)
  Vec3 contact_force;  // total force the particles exert on the wall, last step (N)
};

inline Wall make_plane_wall(std::string name, int material, Vec3 point, Vec3 normal) {
  const double l = norm(normal);
  return {std::move(name), material, PlaneGeometry{point, normal * (1.0 / l)}, {}, {}, {}};
}
inline Wall make_shell_wall(std::string name, int material, const ShellGeometry& g) {
  return {std::move(name), material, g, {}, {}, {}};
}
inline Wall make_mesh_wall(std::string name, int material, TriangleMesh mesh) {
  return {
      std::move(name), material, std::make_shared<const TriangleMesh>(std::move(mesh)), {}, {}, {}};
}

}  // namespace repose
