// Spatial re-ordering of the particle arrays: particles close in space get close indices, so
// the contact loop reads its partners from cache lines it has just used. Matters once the
// arrays outgrow the caches (about 10^4 particles and up) and particles were inserted or
// have mixed in random order; the order is a pure function of the positions (deterministic).
#pragma once

#include <vector>

#include "dem/particles.hpp"

namespace repose {

// The new order: order[new_index] = old_index, by cells of the given width, stable within a
// cell. The axis with the most cells is the slowest key and the one with the fewest the
// fastest (ties: z slowest, x fastest): a pair then reaches at most about one slab of cells
// across the longest axis ahead in the rows, which keeps partners near in memory and the
// rows that two threads share few (a flat pile has many particles per horizontal layer).
std::vector<int> spatial_order(const Particles& p, double cell_width);

// Reorders every array of p so that row k holds what row order[k] held.
void permute_particles(Particles& p, const std::vector<int>& order);

// new_index[old_index] for an order as above.
std::vector<int> inverse_order(const std::vector<int>& order);

}  // namespace repose
