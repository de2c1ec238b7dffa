// A grain far from a bed leaves the bed alone: the bed's neighbour rows are the same with and
// without it, the bed then runs to the same bits, and the grid's scratch memory does not grow
// with the grain's distance (the hashed cell grid holds occupied cells only).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "scenes/scenes.hpp"

namespace repose {
namespace {

// A settled-bed scene of 800 pellets run until its lattice has collapsed into contacts. No
// spatial re-sort: the sort orders rows by the positions of all particles, the far one too.
World collapsed_bed(double stray_room) {
  SettledBedOptions o;
  o.count = 800;
  o.threads = 2;
  o.sort_interval = 0;
  o.stray_room = stray_room;
  World w = make_settled_bed(o);
  w.run(3000);
  return w;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int n) {
  return std::memcmp(a.data(), b.data(), n * sizeof(Vec3)) == 0;
}

TEST(NeighbourGrid, AFarGrainLeavesTheBedsRowsAndBitsAlone) {
  const World bed = collapsed_bed(20.0);
  const int n = bed.particles().size();
  for (double distance : {10.0, 20.0}) {
    World alone = bed, with_stray = bed;
    add_stray_pellet(with_stray, distance);
    alone.prepare();
    with_stray.prepare();
    const NeighbourList &a = alone.neighbours(), &b = with_stray.neighbours();
    ASSERT_GT(a.pair_count(), n);  // a bed in contact: over one listed pair per pellet
    ASSERT_EQ(a.pair_count(), b.pair_count());
    for (int i = 0; i <= n; ++i) ASSERT_EQ(a.offsets()[i], b.offsets()[i]) << "row " << i;
    EXPECT_EQ(b.row_end(n), b.row_begin(n));  // the far grain has no partner
    for (int k = 0; k < a.pair_count(); ++k) ASSERT_EQ(a.partner(k), b.partner(k)) << k;
    const long builds0 = a.builds();
    alone.run(400);
    with_stray.run(400);
    EXPECT_GT(a.builds(), builds0);  // the rows were rebuilt on the way
    EXPECT_EQ(b.builds(), a.builds());
    EXPECT_TRUE(same_bits(alone.particles().position, with_stray.particles().position, n));
    EXPECT_TRUE(same_bits(alone.particles().velocity, with_stray.particles().velocity, n));
    EXPECT_TRUE(same_bits(alone.particles().omega, with_stray.particles().omega, n));
  }
}

TEST(NeighbourGrid, ScratchMemoryDoesNotGrowWithTheGrainsDistance) {
  const World bed = collapsed_bed(1000.0);
  std::vector<std::size_t> bytes;
  for (double distance : {0.5, 10.0, 900.0}) {
    World w = bed;
    add_stray_pellet(w, distance);
    w.prepare();
    bytes.push_back(w.neighbours().memory_bytes());
  }
  EXPECT_EQ(bytes[1], bytes[0]);
  EXPECT_EQ(bytes[2], bytes[0]);
}

}  // namespace
}  // namespace repose
