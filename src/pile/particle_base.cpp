// The particle base: insertion, frictionless spreading, settling, gluing.
#include "pile/particle_base.hpp"

#include <algorithm>
#include <vector>

#include "pile/container.hpp"
#include "pile/sample_generation.hpp"

namespace repose {

double build_particle_base(const Scenario& s, World& w, PhaseRunner& run, double radius,
                           std::mt19937_64& rng, PileResult& r) {
  const BaseSpec& b = s.base;
  const int mat = w.materials().id(b.material);
  const double density = w.materials().material(mat).density;
  // The scenario checks estimate the automatic radius; the drawn sample may need a little
  // more, so the count is checked again here.
  const int count = base_particle_count(b, radius);
  std::vector<double> radii(count, 0.5 * b.diameter);
  const auto centres = insert_without_overlap(radii, radius, 0.0, 0.25, rng);
  const int first = w.particles().size();
  for (int k = 0; k < count; ++k) w.particles().add(centres[k], radii[k], density, mat);
  const int ring = w.add_wall(
      make_shell_wall("base ring", w.materials().id(s.container.material),
                      ShellGeometry::cylinder(0, 0, 2 * radius, 0.0,
                                              2 * b.diameter * base_layers(b) + 0.05, 0.002)));
  // Without friction the particles spread into full layers instead of heaping; but nothing
  // then stops frictionless spheres gliding on the plate, so friction comes back for the rest.
  const ContactOptions with_friction = w.settings().contact;
  ContactOptions frictionless = with_friction;
  frictionless.tangential_model = TangentialModel::none;
  frictionless.rolling = RollingModel::none;
  w.set_contact_options(frictionless);
  const double spread_time = 0.6 * s.protocol.base_settle_time;
  run.phase("base spread", spread_time, false);
  w.set_contact_options(with_friction);
  const PhaseReport rep =
      run.phase("base", s.protocol.base_settle_time - spread_time, s.protocol.rest_detection);
  run.warn_if_not_at_rest(rep, "protocol.base_settle_time");
  double top = 0.0;
  for (int i = 0; i < w.particles().size(); ++i) {
    if (w.particles().id[i] < first) continue;  // rows may be reordered; ids are stable
    top = std::max(top, w.particles().position[i].z + w.particles().radius[i]);
    w.freeze_particle(i);
  }
  w.remove_wall(ring);
  r.base_particles = count;
  return top;
}

}  // namespace repose
