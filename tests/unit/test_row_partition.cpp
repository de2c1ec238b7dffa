// The row split between threads (RowPartition) against brute force: aligned boundaries,
// exactly the ghost pairs that cross into each thread, exactly the rows other threads read,
// and a split that moves towards the faster thread.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "dem/row_partition.hpp"

namespace repose {
namespace {

// A random cloud, listed once; rows in random order so that pairs reach far.
NeighbourList random_list(int n, std::uint64_t seed) {
  Particles p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.08);
  for (int i = 0; i < n; ++i) p.add({u(rng), u(rng), u(rng)}, 0.004, 2284.0, 0);
  NeighbourList list(0.002);
  list.build(p, 1);
  return list;
}

TEST(RowPartition, GhostsAndSharedRowsMatchBruteForce) {
  const int n = 700;
  const NeighbourList list = random_list(n, 3);
  ASSERT_GT(list.pair_count(), 2 * n);
  for (int threads : {1, 2, 3, 7}) {
    RowPartition part;
    part.assign(std::vector<long>(n, 1), threads, list);
    ASSERT_EQ(part.threads(), threads);
    EXPECT_EQ(part.begin(0), 0);
    EXPECT_EQ(part.end(threads - 1), n);
    for (int t = 0; t < threads; ++t) {
      const int lo = part.begin(t), hi = part.end(t);
      EXPECT_LE(lo, hi);
      if (t > 0) {
        EXPECT_EQ(lo % RowPartition::kAlign, 0) << "thread " << t;
      }
      // Ghosts: every pair listed below lo with its partner in [lo, hi), in list order.
      std::vector<std::pair<int, int>> expected, found;
      for (int r = 0; r < lo; ++r)
        for (int k = list.row_begin(r); k < list.row_end(r); ++k)
          if (list.partner(k) >= lo && list.partner(k) < hi) expected.push_back({r, k});
      for (const GhostPair& g : part.ghosts(t)) found.push_back({g.row, g.pair});
      EXPECT_EQ(found, expected) << threads << " threads, thread " << t;
      if (t > 0 && hi > lo) {
        EXPECT_FALSE(found.empty()) << "random rows: pairs cross";
      }
      // Shared rows: exactly those another thread reads (a lower row lists them, or they
      // list a partner past hi), as merged ascending runs.
      std::vector<int> shared_expected, shared_found;
      for (int i = lo; i < hi; ++i) {
        bool read = list.row_end(i) > list.row_begin(i) && list.partner(list.row_end(i) - 1) >= hi;
        for (int r = 0; r < lo && !read; ++r)
          for (int k = list.row_begin(r); k < list.row_end(r); ++k) read |= list.partner(k) == i;
        if (read) shared_expected.push_back(i);
      }
      int previous_end = -1;
      for (const auto& [first, last] : part.shared_runs(t)) {
        EXPECT_LT(previous_end, first) << "runs ascending, disjoint and merged";
        EXPECT_LT(first, last);
        for (int i = first; i < last; ++i) shared_found.push_back(i);
        previous_end = last;
      }
      EXPECT_EQ(shared_found, shared_expected) << threads << " threads, thread " << t;
      // The free runs are the rest: together with the shared ones every row once.
      std::vector<int> covered(hi - lo, 0);
      for (const auto* runs : {&part.shared_runs(t), &part.free_runs(t)})
        for (const auto& [first, last] : *runs)
          for (int i = first; i < last; ++i) ++covered[i - lo];
      EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), hi - lo);
    }
  }
}

TEST(RowPartition, SharesPlaceTheSplitAndRebalancingFollowsSpeed) {
  const int n = 1600;
  const NeighbourList list = random_list(n, 5);
  RowPartition part;
  part.set_shares({0.25, 0.75});
  part.assign(std::vector<long>(n, 1), 2, list);
  EXPECT_EQ(part.end(0), 400);
  // Thread 1 runs six times as fast as thread 0: at balance thread 0 has 1/7 of the rows,
  // and each call goes half way there.
  const double speed0 = 1.0, speed1 = 6.0, target = 1.0 / 7.0;
  double share = 0.25;
  for (int call = 0; call < 3; ++call) {
    part.rebalance({part.end(0) / speed0, (n - part.end(0)) / speed1}, list);
    share = 0.5 * share + 0.5 * target;
    EXPECT_NEAR(part.share(0), share, 1e-12) << "call " << call;
    EXPECT_NEAR(part.end(0), share * n, RowPartition::kAlign) << "call " << call;
  }
  // No measurement (a thread without work or time): the split stays.
  const int before = part.end(0);
  part.rebalance({0.0, 1.0}, list);
  EXPECT_EQ(part.end(0), before);
}

}  // namespace
}  // namespace repose
