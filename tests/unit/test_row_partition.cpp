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

// A random cloud, listed once; rows in random order so that pairs reach far, or sorted along
// x as the spatial sort leaves them, so that the rows other threads read form a band around
// each boundary with gaps of rows nobody else reads.
NeighbourList random_list(int n, std::uint64_t seed, bool sorted_along_x = false) {
  Particles p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.08);
  std::vector<Vec3> x(n);
  for (Vec3& xi : x) xi = {u(rng), u(rng), u(rng)};
  if (sorted_along_x)
    std::sort(x.begin(), x.end(), [](const Vec3& a, const Vec3& b) { return a.x < b.x; });
  for (const Vec3& xi : x) p.add(xi, 0.004, 2284.0, 0);
  NeighbourList list(0.002);
  list.build(p, 1);
  return list;
}

TEST(RowPartition, GhostsAndSharedRowsMatchBruteForce) {
  const int n = 700;
  for (bool sorted : {false, true}) {
    const NeighbourList list = random_list(n, 3, sorted);
    ASSERT_GT(list.pair_count(), 2 * n);
    // Rows made shared by the gaps and blocks only, and rows left free: the sorted rows must
    // have both, or the rule is not tested.
    int widened = 0, free_rows = 0;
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
        // Shared rows: those another thread reads (a lower row lists them, or they list a
        // partner past hi), with the gaps of at most kSharedGap rows between them, widened to
        // whole blocks of kSharedBlock rows; as merged ascending runs.
        std::vector<int> read_rows;
        for (int i = lo; i < hi; ++i) {
          bool read =
              list.row_end(i) > list.row_begin(i) && list.partner(list.row_end(i) - 1) >= hi;
          for (int r = 0; r < lo && !read; ++r)
            for (int k = list.row_begin(r); k < list.row_end(r); ++k) read |= list.partner(k) == i;
          if (read) read_rows.push_back(i);
        }
        std::vector<int> shared_expected, shared_found;
        for (int i = lo; i < hi; ++i) {
          const int block = lo + (i - lo) / RowPartition::kSharedBlock * RowPartition::kSharedBlock;
          bool shared = false;
          for (std::size_t a = 0; a < read_rows.size() && !shared; ++a) {
            // Row i's block holds a read row, or a gap between two read rows near enough.
            const int x = read_rows[a];
            shared = x >= block && x < block + RowPartition::kSharedBlock;
            for (int q = block; q < std::min(block + RowPartition::kSharedBlock, hi) && !shared;
                 ++q)
              shared = a + 1 < read_rows.size() && x < q && q < read_rows[a + 1] &&
                       read_rows[a + 1] - x <= RowPartition::kSharedGap;
          }
          if (shared) shared_expected.push_back(i);
        }
        EXPECT_TRUE(std::includes(shared_expected.begin(), shared_expected.end(), read_rows.begin(),
                                  read_rows.end()));
        widened += static_cast<int>(shared_expected.size() - read_rows.size());
        free_rows += hi - lo - static_cast<int>(shared_expected.size());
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
    if (sorted) {
      EXPECT_GT(widened, 0) << "gaps and blocks were exercised";
      EXPECT_GT(free_rows, 0) << "rows nobody else reads stay free";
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
