// The glued rough base of the particle-base groups: a layer of particles dropped into a
// temporary ring over the plate, spread without friction, settled with friction, then frozen.
// The protocol runs the two phases between these steps (protocol.cpp), so that a checkpoint
// taken in either can resume it.
#pragma once

#include <random>

#include "dem/world.hpp"
#include "pile/scenario.hpp"

namespace repose {

// Adds the layer's particles at random over `radius` (m); returns how many.
int insert_base_particles(const Scenario& s, World& w, double radius, std::mt19937_64& rng);

// The ring that holds the layer while it settles; returns its wall index.
int add_base_ring(const Scenario& s, World& w, double radius);

// The contact model while the layer spreads: without friction the particles spread into full
// layers instead of heaping (nothing would then stop them gliding on the plate, so friction
// comes back for the settling).
ContactOptions spreading_contact(const ContactOptions& with_friction);

// Freezes the particles of id >= first_id (the layer) where they lie, removes the ring, and
// returns the layer's top height (m).
double glue_base(World& w, int first_id, int ring);

}  // namespace repose
