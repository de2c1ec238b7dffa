// The finish of a force pass several particles at a time (World::integrate_rows): eight
// with AVX-512, four with AVX2. It is the force sum plus gravity, the closing half kick and
// the next step's opening half kick and drift (physics.md E24). Each value is computed by
// the same IEEE operations in the same order as the one-particle loop, so the bits are the
// same; only the loads, stores and checks are done several particles at a time.
#pragma once

#include <cstdint>
#include <utility>

#include "dem/simd.hpp"
#include "dem/vec3.hpp"

namespace repose {

// The arrays the finish reads and writes, indexed by particle row.
struct FinishArrays {
  Vec3 *position, *velocity, *omega;
  Vec3 *force, *torque;          // stored only when the step ends here (without drift)
  Vec3 *force_sum, *torque_sum;  // the pass's contact sums; cleared here
  const double *mass, *inv_mass, *inv_inertia;
  const std::uint8_t* frozen;
  const Vec3* reference;  // positions at the last list build; null: none yet
};

struct FinishParams {
  Vec3 gravity;
  double kick_h = 0.0;  // the closing half kick's step (with kick)
  double half_dt = 0.0, dt = 0.0;
  Vec3 domain_min, domain_max;
};

// What the drift found: the lowest row out of the domain or no longer finite (unchanged
// when none), and the largest squared displacement since the last build (when reference).
struct FinishTally {
  int bad;
  double max_d2;
};

// The rows per block finish_blocks takes for `wanted` on this machine: 8, 4, or 0 when it has
// no such instruction set (then the caller's loop does all).
int finish_block_width(SimdWidth wanted);

// The rows of the runs [first, second): the force sum plus gravity, then with kick the closing
// half kick, with drift the opening half kick and drift and its checks (into tally). Without
// drift the force and torque are stored. The sums are cleared. Frozen rows get no gravity
// and have zero inverse mass.
// `width` is a nonzero value of finish_block_width.
void finish_blocks(int width, const FinishArrays& a, const FinishParams& p,
                   const std::pair<int, int>* runs, int run_count, bool kick, bool drift,
                   FinishTally& tally);

}  // namespace repose
