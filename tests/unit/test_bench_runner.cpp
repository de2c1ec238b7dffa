// The settled-bed benchmark's bookkeeping (not its timing): repeats are all recorded, the
// reported wall time is their median, the counts are those of every run (the same state
// and thread count repeat to the last bit), a stray pellet adds a case that does the bed's
// work, and a repeat count or stray distance out of range is refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "bench/bench_runner.hpp"
#include "dem/errors.hpp"

namespace repose {
namespace {

BenchOptions small_bench(int repeats) {
  BenchOptions o;
  o.sizes = {250};
  o.threads = {1, 2};
  o.steps = 40;
  o.settle_time = 0.02;
  o.repeats = repeats;
  o.verbose = false;
  return o;
}

TEST(BenchRunner, RepeatsAreRecordedAndTheMedianIsReported) {
  const std::vector<BenchRun> runs = run_bed_benchmark(small_bench(3));
  const std::vector<BenchRun> once = run_bed_benchmark(small_bench(1));
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_EQ(once.size(), 2u);
  for (std::size_t c = 0; c < runs.size(); ++c) {
    const BenchRun& r = runs[c];
    ASSERT_EQ(r.wall_seconds_runs.size(), 3u);
    std::vector<double> sorted = r.wall_seconds_runs;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(r.wall_seconds, sorted[1]);
    EXPECT_DOUBLE_EQ(r.particle_steps_per_second, 250.0 * 40 / sorted[1]);
    EXPECT_EQ(r.threads, c == 0 ? 1 : 2);
    EXPECT_GT(r.contacts_per_particle, 0.0);
    EXPECT_EQ(r.contacts_per_particle, once[c].contacts_per_particle);
    EXPECT_EQ(r.neighbour_builds, once[c].neighbour_builds);
    ASSERT_EQ(once[c].wall_seconds_runs.size(), 1u);
    EXPECT_EQ(once[c].wall_seconds, once[c].wall_seconds_runs[0]);
  }
  const nlohmann::json j = bench_to_json(small_bench(3), runs);
  EXPECT_EQ(j["repeats"], 3);
  EXPECT_EQ(j["runs"][0]["wall_seconds_runs"].size(), 3u);
}

TEST(BenchRunner, AStrayPelletAddsACaseWithTheBedsWork) {
  BenchOptions o = small_bench(2);
  o.strays = {0.0, 10.0};
  const std::vector<BenchRun> runs = run_bed_benchmark(o);
  ASSERT_EQ(runs.size(), 4u);
  for (std::size_t c = 0; c < 2; ++c) {
    const BenchRun &alone = runs[c], &stray = runs[2 + c];
    EXPECT_EQ(alone.stray, 0.0);
    EXPECT_EQ(stray.stray, 10.0);
    EXPECT_EQ(stray.threads, alone.threads);
    EXPECT_EQ(stray.particles, 250);
    ASSERT_EQ(stray.wall_seconds_runs.size(), 2u);
    // The glued pellet far above touches nothing and moves no list rebuild.
    EXPECT_EQ(stray.contacts_per_particle, alone.contacts_per_particle);
    EXPECT_EQ(stray.neighbour_builds, alone.neighbour_builds);
  }
  EXPECT_EQ(bench_to_json(o, runs)["runs"][3]["stray_m"], 10.0);
}

TEST(BenchRunner, RepeatCountOutOfRangeIsRefused) {
  EXPECT_THROW(run_bed_benchmark(small_bench(0)), InputError);
  EXPECT_THROW(run_bed_benchmark(small_bench(101)), InputError);
  BenchOptions o = small_bench(1);
  o.strays = {-1.0};
  EXPECT_THROW(run_bed_benchmark(o), InputError);
}

}  // namespace
}  // namespace repose
