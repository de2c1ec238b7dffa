// The engine's state as bytes, for checkpoints: everything a step reads that earlier steps
// wrote. What is derived from it (pair parameters, the threads' split, the ghost-history
// copies, scratch) is rebuilt on loading, so a loaded world may run on any thread count.
#include <string>

#include "dem/world.hpp"

namespace repose {
namespace {

void save_particles(const Particles& p, StateWriter& out) {
  out.tag("particles");
  out.array(p.position);
  out.array(p.velocity);
  out.array(p.omega);
  out.array(p.force);
  out.array(p.torque);
  out.array(p.radius);
  out.array(p.mass);
  out.array(p.inv_mass);
  out.array(p.inv_inertia);
  out.array(p.inv_roll_inertia);
  out.array(p.material);
  out.array(p.frozen);
  out.array(p.id);
}

void load_particles(Particles& p, StateReader& in) {
  in.tag("particles");
  in.array(p.position);
  in.array(p.velocity);
  in.array(p.omega);
  in.array(p.force);
  in.array(p.torque);
  in.array(p.radius);
  in.array(p.mass);
  in.array(p.inv_mass);
  in.array(p.inv_inertia);
  in.array(p.inv_roll_inertia);
  in.array(p.material);
  in.array(p.frozen);
  in.array(p.id);
  const std::size_t n = p.radius.size();
  for (std::size_t size :
       {p.position.size(), p.velocity.size(), p.omega.size(), p.force.size(), p.torque.size(),
        p.mass.size(), p.inv_mass.size(), p.inv_inertia.size(), p.inv_roll_inertia.size(),
        p.material.size(), p.frozen.size(), p.id.size()})
    if (size != n) throw StateError("particle arrays of different lengths");
}

}  // namespace

void NeighbourList::save_state(StateWriter& out) const {
  out.tag("neighbours");
  out.value(skin_);
  out.array(offset_);
  out.array(partner_);
  out.array(history_);
  out.array(touching_);
  out.array(reference_);
  out.value(builds_);
}

void NeighbourList::load_state(StateReader& in) {
  in.tag("neighbours");
  in.value(skin_);
  in.array(offset_);
  in.array(partner_);
  in.array(history_);
  in.array(touching_);
  in.array(reference_);
  in.value(builds_);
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

void World::save_state(StateWriter& out) const {
  out.tag("world");
  out.value(time_);
  out.value(steps_);
  out.value(dt_);
  out.value(contact_evaluations_);
  out.value(builds_at_last_sort_);
  out.value(stats_);
  out.value(limits_.rayleigh);
  out.value(limits_.hertz);
  out.value(limits_.recommended);
  out.value(limits_.max_allowed);
  out.text(limits_.critical);
  out.texts(warnings_);
  save_particles(particles_, out);
  neighbours_.save_state(out);
  out.tag("walls");
  out.value<int>(wall_count());
  for (int w = 0; w < wall_count(); ++w) {
    const Wall& wall = walls_[w];
    const WallCandidates& wl = wall_lists_[w];
    out.text(wall.name);
    out.value(wall.velocity);
    out.value(wall.displacement);
    out.value(wall.contact_force);
    out.array(wl.particle);
    out.array(wl.offset);
    out.array(wl.feature);
    out.array(wl.history);
    out.value(wl.displacement_at_build);
    out.value(wl.built);
  }
}

void World::load_state(StateReader& in) {
  in.tag("world");
  in.value(time_);
  in.value(steps_);
  in.value(dt_);
  in.value(contact_evaluations_);
  in.value(builds_at_last_sort_);
  in.value(stats_);
  in.value(limits_.rayleigh);
  in.value(limits_.hertz);
  in.value(limits_.recommended);
  in.value(limits_.max_allowed);
  limits_.critical = in.text();
  in.texts(warnings_);
  load_particles(particles_, in);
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
    in.value(wall.velocity);
    in.value(wall.displacement);
    in.value(wall.contact_force);
    in.array(wl.particle);
    in.array(wl.offset);
    in.array(wl.feature);
    in.array(wl.history);
    in.value(wl.displacement_at_build);
    in.value(wl.built);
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
