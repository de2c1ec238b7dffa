// The glued rough base of the particle-base groups: a layer of particles dropped into a
// temporary ring over the plate, spread without friction, settled with friction, then frozen.
#pragma once

#include <random>

#include "dem/world.hpp"
#include "pile/phase_runner.hpp"
#include "pile/scenario.hpp"

namespace repose {

// Builds the layer of s.base over `radius` (m) and returns its top height (m); the phases are
// reported through `run`, the layer's particle count into r.base_particles.
double build_particle_base(const Scenario& s, World& w, PhaseRunner& run, double radius,
                           std::mt19937_64& rng, PileResult& r);

}  // namespace repose
