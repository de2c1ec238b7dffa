// Particle store as structure of arrays: one flat array per property, indexed by particle.
// Frozen particles (a glued rough base) have zero inverse mass and inertia: they feel
// forces but never move, and pairs of two frozen particles are never evaluated.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace repose {

struct Particles {
  // force and torque: of the last force pass, as step() or run() return (during a run()
  // the passes between two of its steps do not store them).
  std::vector<Vec3> position, velocity, omega, force, torque;
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<double> inv_roll_inertia;  // 1/(I + m R^2) = 1/(1.4 m R^2), 0 when frozen
  std::vector<int> material;
  std::vector<std::uint8_t> frozen;
  // Stable identity: the index at which the particle was added. The engine may reorder the
  // arrays (spatial sorting for cache locality); id says which particle a row holds.
  std::vector<int> id;

  int size() const { return static_cast<int>(radius.size()); }

  // Adds a solid sphere; returns its index.
  int add(const Vec3& x, double r, double density, int material_id, bool is_frozen = false,
          const Vec3& v = {}, const Vec3& w = {}) {
    const double m = (4.0 / 3.0) * 3.14159265358979323846 * r * r * r * density;
    const double I = 0.4 * m * r * r;
    id.push_back(size());
    position.push_back(x);
    velocity.push_back(is_frozen ? Vec3{} : v);
    omega.push_back(is_frozen ? Vec3{} : w);
    force.push_back({});
    torque.push_back({});
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(is_frozen ? 0.0 : 1.0 / m);
    inv_inertia.push_back(is_frozen ? 0.0 : 1.0 / I);
    inv_roll_inertia.push_back(is_frozen ? 0.0 : 1.0 / (I + m * r * r));
    material.push_back(material_id);
    frozen.push_back(is_frozen ? 1 : 0);
    return size() - 1;
  }
};

}  // namespace repose
