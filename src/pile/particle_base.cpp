// The particle base: insertion, the spreading contact model, gluing.
#include "pile/particle_base.hpp"

#include <algorithm>
#include <vector>

#include "pile/container.hpp"
#include "pile/sample_generation.hpp"

namespace repose {

int insert_base_particles(const Scenario& s, World& w, double radius, std::mt19937_64& rng) {
  const BaseSpec& b = s.base;
  const int mat = w.materials().id(b.material);
  const double density = w.materials().material(mat).density;
  // The scenario checks estimate the automatic radius; the drawn sample may need a little
  // more, so the count is checked again here.
  const int count = base_particle_count(b, radius);
  std::vector<double> radii(count, 0.5 * b.diameter);
  const auto centres = insert_without_overlap(radii, radius, 0.0, 0.25, rng);
  for (int k = 0; k < count; ++k) w.particles().add(centres[k], radii[k], density, mat);
  return count;
}

int add_base_ring(const Scenario& s, World& w, double radius) {
  const BaseSpec& b = s.base;
  return w.add_wall(
      make_shell_wall("base ring", w.materials().id(s.container.material),
                      ShellGeometry::cylinder(0, 0, 2 * radius, 0.0,
                                              2 * b.diameter * base_layers(b) + 0.05, 0.002)));
}

ContactOptions spreading_contact(const ContactOptions& with_friction) {
  ContactOptions frictionless = with_friction;
  frictionless.tangential_model = TangentialModel::none;
  frictionless.rolling = RollingModel::none;
  frictionless.rolling_limiter = RollingLimiter::none;  // no rolling torque to limit
  return frictionless;
}

double glue_base(World& w, int first_id, int ring) {
  double top = 0.0;
  for (int i = 0; i < w.particles().size(); ++i) {
    if (w.particles().id[i] < first_id) continue;  // rows may be reordered; ids are stable
    top = std::max(top, w.particles().position[i].z + w.particles().radius[i]);
    w.freeze_particle(i);
  }
  w.remove_wall(ring);
  return top;
}

}  // namespace repose
