// Spatial sorting reorders the particle rows without changing the physics: after a sort the
// same particles (by id) feel the same forces, contact history included, and a sorted run
// follows the unsorted one.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "dem/spatial_sort.hpp"
#include "scenes/scenes.hpp"

using namespace repose;

namespace {

// Row of each id.
std::vector<int> rows_by_id(const Particles& p) {
  std::vector<int> row(p.size());
  for (int i = 0; i < p.size(); ++i) row[p.id[i]] = i;
  return row;
}

double mean_partner_index_gap(const World& w) {
  const NeighbourList& nl = w.neighbours();
  long sum = 0;
  for (int i = 0; i < w.particles().size(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) sum += nl.partner(k) - i;
  return static_cast<double>(sum) / std::max(1, nl.pair_count());
}

}  // namespace

TEST(SpatialSort, OrderIsAPermutationInCellOrder) {
  Particles p;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 500; ++i) p.add({u(rng), u(rng), u(rng)}, 0.01, 1000.0, 0);
  const auto order = spatial_order(p, 0.1);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 500; ++i) ASSERT_EQ(sorted[i], i);
  // z never decreases by more than a cell along the new order (z is the slowest key).
  for (int k = 1; k < 500; ++k)
    EXPECT_GT(p.position[order[k]].z, p.position[order[k - 1]].z - 0.1 - 1e-12);
  const auto inv = inverse_order(order);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(inv[order[k]], k);
  const Particles before = p;
  permute_particles(p, order);
  for (int k = 0; k < 500; ++k) {
    EXPECT_EQ(p.id[k], order[k]);
    EXPECT_EQ(p.position[k].x, before.position[order[k]].x);
  }
}

TEST(SpatialSort, SortedWorldFeelsTheSameForcesAndFollowsTheSameTrajectory) {
  DemoDropOptions o;
  o.count = 300;
  o.rolling = "epsd";
  World a = make_demo_drop(o);
  // Rows in random order, as after random insertion: sorting then swaps most pairs (i < j
  // becomes j < i), whose springs must change sign with the swap.
  std::vector<int> shuffled(a.particles().size());
  for (int i = 0; i < a.particles().size(); ++i) shuffled[i] = i;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(7));
  permute_particles(a.particles(), shuffled);
  a.run(10000);  // a heap with sticking, sliding and rolling contacts on walls and particles
  ASSERT_GT(a.last_stats().contacts, 200);
  ASSERT_GT(a.last_stats().wall_contacts, 50);
  World b = a;
  const double gap_before = mean_partner_index_gap(b);
  b.sort_particles();
  EXPECT_EQ(b.neighbours().pair_count(), a.neighbours().pair_count());
  for (int w = 0; w < a.wall_count(); ++w)
    EXPECT_EQ(b.wall_candidates(w).particle.size(), a.wall_candidates(w).particle.size());
  // Sorting brings partners closer in memory.
  EXPECT_LT(mean_partner_index_gap(b), 0.5 * gap_before);

  // One step: the net forces (largest here 1e-3 N, a settling heap), which depend on every spring's
  // history, agree id by id.
  a.step();
  b.step();
  const auto rb = rows_by_id(b.particles());
  double fmax = 0, dfmax = 0;
  for (int i = 0; i < a.particles().size(); ++i) {
    const int j = rb[a.particles().id[i]];
    fmax = std::max(fmax, norm(a.particles().force[i]));
    dfmax = std::max(dfmax, norm(a.particles().force[i] - b.particles().force[j]));
    dfmax = std::max(dfmax, norm(a.particles().torque[i] - b.particles().torque[j]) / 0.005);
  }
  EXPECT_LT(dfmax, 1e-9 * fmax) << "largest force " << fmax;
  EXPECT_EQ(a.last_stats().contacts, b.last_stats().contacts);

  // A short run: the trajectories agree to round-off growth, far below a micrometre.
  a.run(300);
  b.run(300);
  double dxmax = 0;
  for (int i = 0; i < a.particles().size(); ++i)
    dxmax = std::max(
        dxmax, norm(a.particles().position[i] - b.particles().position[rb[a.particles().id[i]]]));
  EXPECT_LT(dxmax, 1e-6);
}
