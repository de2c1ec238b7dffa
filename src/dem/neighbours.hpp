// Particle-particle neighbour list: hashed cell grid plus a Verlet skin. The list holds
// every pair (i < j) closer than Ri + Rj + skin, as compressed rows by i, with the contact
// history stored contiguously beside it and carried over when the list is rebuilt.
// Rebuild only when some particle has moved more than half the skin since the last build.
// The grid's cost and memory follow the particle count, whatever volume the particles span.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/contact/contact_state.hpp"
#include "dem/particles.hpp"
#include "dem/state_stream.hpp"

namespace repose {

class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  double skin() const { return skin_; }
  void set_skin(double s) { skin_ = s; }

  // Largest squared displacement of any particle since the last build.
  double max_displacement2(const Particles& p) const;
  bool needs_rebuild(const Particles& p) const;
  bool exceeds_half_skin(double max_displacement2) const {
    return max_displacement2 > 0.25 * skin_ * skin_;
  }
  // Positions at the last build (empty before the first).
  const std::vector<Vec3>& reference_positions() const { return reference_; }

  // Rebuilds the list from the current positions; history of pairs still listed is kept.
  void build(const Particles& p, int threads);
  // The particles were reordered (new_index[old] is where each went): renumber the pairs,
  // their history and the reference positions, so the next build carries the history on.
  void renumber(const std::vector<int>& new_index);

  // Row of particle i: partners j > i in [row_begin(i), row_end(i)), ascending.
  int row_begin(int i) const { return offset_[i]; }
  int row_end(int i) const { return offset_[i + 1]; }
  int partner(int k) const { return partner_[k]; }
  ContactHistory& history(int k) { return history_[k]; }
  const ContactHistory& history(int k) const { return history_[k]; }
  // Raw arrays for the hot loop (rows as offsets into partners and histories).
  const int* offsets() const { return offset_.data(); }
  const int* partners() const { return partner_.data(); }
  ContactHistory* histories() { return history_.data(); }
  const ContactHistory* histories() const { return history_.data(); }
  // 1 while the pair touches: an open pair's history is cleared once, not every step.
  std::uint8_t* touching() { return touching_.data(); }
  const std::uint8_t* touching() const { return touching_.data(); }
  int pair_count() const { return static_cast<int>(partner_.size()); }
  long builds() const { return builds_; }
  // The list with its history and reference positions, for a checkpoint (world_state.cpp).
  void save_state(StateWriter& out) const;
  void load_state(StateReader& in);
  // Heap bytes held (list, history, reference positions, grid scratch).
  std::size_t memory_bytes() const;

 private:
  double skin_;
  std::vector<int> offset_{0}, partner_;
  std::vector<ContactHistory> history_;
  std::vector<std::uint8_t> touching_;
  std::vector<Vec3> reference_;  // positions at the last build
  long builds_ = 0;
  // The list's fields, listed once for save_state and load_state (world_state.cpp).
  template <class Stream, class Self>
  static void list_fields(Stream& io, Self& self);
  // Cell grid scratch, kept to avoid reallocations: slots of the hash table (2-4 per
  // particle) with their items, and each particle's and item's cell key.
  std::vector<int> cell_start_, cell_items_, particle_cell_;
  std::vector<std::uint64_t> cell_key_, item_key_;
};

}  // namespace repose
