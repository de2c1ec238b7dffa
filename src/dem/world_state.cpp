// The engine's state as bytes, for checkpoints: everything a step reads that earlier steps
// wrote. What is derived from it (pair parameters, the threads' split, the ghost-history
// copies, scratch) is rebuilt on loading, so a loaded world may run on any thread count.
#include <string>

#include "dem/world.hpp"

namespace repose {
namespace {

// Each record's fields are listed once, for writing (a StateWriter with const records) and
// for reading (a StateReader), so that the two directions cannot get out of step.
template <class Stream, class P>
void particle_fields(Stream& io, P& p) {
  io.tag("particles");
  io.array(p.position);
  io.array(p.velocity);
  io.array(p.omega);
  io.array(p.force);
  io.array(p.torque);
  io.array(p.radius);
  io.array(p.mass);
  io.array(p.inv_mass);
  io.array(p.inv_inertia);
  io.array(p.inv_roll_inertia);
  io.array(p.material);
  io.array(p.frozen);
  io.array(p.id);
}

// A wall's motion and its candidate list with their history (its name is written before).
template <class Stream, class W, class L>
void wall_fields(Stream& io, W& wall, L& wl) {
  io.value(wall.velocity);
  io.value(wall.displacement);
  io.value(wall.contact_force);
  io.array(wl.particle);
  io.array(wl.offset);
  io.array(wl.feature);
  io.array(wl.history);
  io.value(wl.displacement_at_build);
  io.value(wl.built);
}

void check_particles(const Particles& p) {
  const std::size_t n = p.radius.size();
  for (std::size_t size :
       {p.position.size(), p.velocity.size(), p.omega.size(), p.force.size(), p.torque.size(),
        p.mass.size(), p.inv_mass.size(), p.inv_inertia.size(), p.inv_roll_inertia.size(),
        p.material.size(), p.frozen.size(), p.id.size()})
    if (size != n) throw StateError("particle arrays of different lengths");
}

}  // namespace

template <class Stream, class Self>
void NeighbourList::list_fields(Stream& io, Self& self) {
  io.tag("neighbours");
  io.value(self.skin_);
  io.array(self.offset_);
  io.array(self.partner_);
  io.array(self.history_);
  io.array(self.touching_);
  io.array(self.reference_);
  io.value(self.builds_);
}

void NeighbourList::save_state(StateWriter& out) const {
  list_fields(out, *this);
}

void NeighbourList::load_state(StateReader& in) {
  list_fields(in, *this);
  // Saved after a build: one row per reference position, partners among them.
  const std::size_t n = reference_.size();
  if (offset_.size() != n + 1 || offset_.front() != 0 ||
      offset_.back() != static_cast<int>(partner_.size()) || history_.size() != partner_.size() ||
      touching_.size() != partner_.size())
    throw StateError("neighbour list inconsistent");
  for (std::size_t i = 0; i < n; ++i)
    if (offset_[i] > offset_[i + 1]) throw StateError("neighbour list inconsistent");
  for (int j : partner_)
    if (j < 0 || j >= static_cast<int>(n)) throw StateError("neighbour out of range");
}

template <class Stream, class Self>
void World::clock_fields(Stream& io, Self& self) {
  io.tag("world");
  io.value(self.time_);
  io.value(self.steps_);
  io.value(self.dt_);
  io.value(self.contact_evaluations_);
  io.value(self.builds_at_last_sort_);
  io.value(self.stats_);
  io.value(self.limits_.rayleigh);
  io.value(self.limits_.hertz);
  io.value(self.limits_.recommended);
  io.value(self.limits_.max_allowed);
  io.text(self.limits_.critical);
  io.texts(self.warnings_);
}

void World::save_state(StateWriter& out) const {
  clock_fields(out, *this);
  particle_fields(out, particles_);
  neighbours_.save_state(out);
  out.tag("walls");
  out.value<int>(wall_count());
  for (int w = 0; w < wall_count(); ++w) {
    out.text(walls_[w].name);
    wall_fields(out, walls_[w], wall_lists_[w]);
  }
}

void World::load_state(StateReader& in) {
  clock_fields(in, *this);
  particle_fields(in, particles_);
  check_particles(particles_);
  neighbours_.load_state(in);
  const int n = particles_.size();
  if (static_cast<int>(neighbours_.reference_positions().size()) != n)
    throw StateError("neighbour list does not match the particles");
  in.tag("walls");
  if (in.value<int>() != wall_count()) throw StateError("a different number of walls");
  for (int w = 0; w < wall_count(); ++w) {
    Wall& wall = walls_[w];
    WallCandidates& wl = wall_lists_[w];
    if (in.text() != wall.name) throw StateError("walls in a different order");
    wall_fields(in, wall, wl);
    if (wl.offset.empty() || wl.offset.size() != wl.particle.size() + 1 ||
        wl.offset.back() != static_cast<int>(wl.feature.size()) ||
        wl.history.size() != wl.feature.size())
      throw StateError("wall candidate list of '" + wall.name + "' inconsistent");
    for (int i : wl.particle)
      if (i < 0 || i >= n) throw StateError("wall candidate out of range");
  }

  // What the state implies: as prepare() leaves it, without its list build and force pass
  // (the saved forces and histories are those of the last pass).
  build_pair_params();
  force_sum_.assign(n, Vec3{});
  torque_sum_.assign(n, Vec3{});
  wall_block_force_.clear();
  prepared_ = true;
  drifted_ = false;
  drift_tally_ = DriftTally{};
  split_particles();
}

}  // namespace repose
