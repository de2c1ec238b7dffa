// Small test rigs: worlds with one or two spheres and a chosen pair, no gravity unless
// asked, for the verification tests' analytic comparisons.
#pragma once

#include <string>

#include "dem/material.hpp"
#include "dem/world.hpp"

namespace repose::testing {

// A table with the given particle and wall materials and one pair of each kind.
inline MaterialTable table_with(const Material& particle, const Material& wall,
                                const PairCoefficients& particle_particle,
                                const PairCoefficients& particle_wall) {
  MaterialTable t;
  t.add(particle);
  t.add(wall);
  t.set_pair(particle.name, particle.name, particle_particle);
  t.set_pair(particle.name, wall.name, particle_wall);
  t.set_pair(wall.name, wall.name, particle_wall);
  return t;
}

// A rigid-looking wall for a particle material: same Poisson ratio, 1000x stiffer.
inline Material rigid_wall_for(const Material& m) {
  return {m.name + "-rigid-wall", m.density, 1000.0 * m.youngs_modulus, m.poisson_ratio};
}

inline WorldSettings quiet_settings(double dt, RollingModel rolling = RollingModel::none) {
  WorldSettings s;
  s.time_step = dt;
  s.gravity = {0, 0, 0};
  s.contact.rolling = rolling;
  return s;
}

// The study's materials are in study/study_data.hpp; these are Chung & Ooi's (physics.md sec. 6).
inline Material glass() {
  return {"glass", 2800.0, 4.8e10, 0.20};
}
inline Material limestone() {
  return {"limestone", 2500.0, 2.0e10, 0.25};
}
inline Material al_alloy() {
  return {"al-alloy", 2699.0, 7.0e10, 0.30};
}
inline Material mg_alloy() {
  return {"mg-alloy", 1800.0, 4.0e10, 0.35};
}
inline Material alumina() {
  return {"alumina", 4000.0, 3.8e11, 0.23};
}
inline Material cast_iron() {
  return {"cast-iron", 7000.0, 1.0e11, 0.25};
}

}  // namespace repose::testing
