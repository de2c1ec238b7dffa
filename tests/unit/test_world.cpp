// World behaviour outside the physics: bit-identical results for any thread count and
// split of the rows, with and without prefetch or the finish in lanes, and between run(k)
// and k calls of step(),
// the blow-up guards, refusal of unsafe steps and of missing pairs.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "dem/errors.hpp"
#include "dem/finish_pass.hpp"
#include "scenes/scenes.hpp"
#include "study/study_data.hpp"

namespace repose {
namespace {

std::vector<Vec3> run_demo(int threads, long steps) {
  DemoDropOptions o;
  o.count = 300;
  o.threads = threads;
  World w = make_demo_drop(o);
  w.run(steps);
  return w.particles().position;
}

bool bit_identical(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(World, SameInputAndThreadCountGiveBitIdenticalResults) {
  for (int threads : {1, 2}) {
    const auto a = run_demo(threads, 3000);
    const auto b = run_demo(threads, 3000);
    EXPECT_TRUE(bit_identical(a, b)) << threads << " thread(s)";
  }
}

TEST(World, RunGivesTheSameBitsAsSteppingOneByOne) {
  for (int threads : {1, 2}) {
    DemoDropOptions o;
    o.count = 300;
    o.threads = threads;
    World a = make_demo_drop(o), b = make_demo_drop(o);
    a.run(1);  // both prepared, and the fused pass starts from a step already taken
    b.step();
    for (long chunk : {1L, 2L, 7L, 500L, 2500L}) {
      a.run(chunk);
      for (long s = 0; s < chunk; ++s) b.step();
    }
    ASSERT_GT(a.neighbours().builds(), 2);  // the first build and rebuilds inside the runs
    EXPECT_EQ(a.step_count(), b.step_count());
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.contact_evaluations(), b.contact_evaluations());
    const Particles &pa = a.particles(), &pb = b.particles();
    EXPECT_TRUE(bit_identical(pa.position, pb.position)) << threads << " thread(s)";
    EXPECT_TRUE(bit_identical(pa.velocity, pb.velocity)) << threads << " thread(s)";
    EXPECT_TRUE(bit_identical(pa.omega, pb.omega)) << threads << " thread(s)";
    EXPECT_TRUE(bit_identical(pa.force, pb.force)) << threads << " thread(s)";
  }
}

// Everything a later step depends on, and what the runs report.
void expect_same_state(const World& a, const World& b, const std::string& what) {
  const Particles &pa = a.particles(), &pb = b.particles();
  EXPECT_TRUE(bit_identical(pa.position, pb.position)) << what;
  EXPECT_TRUE(bit_identical(pa.velocity, pb.velocity)) << what;
  EXPECT_TRUE(bit_identical(pa.omega, pb.omega)) << what;
  EXPECT_TRUE(bit_identical(pa.force, pb.force)) << what;
  EXPECT_TRUE(bit_identical(pa.torque, pb.torque)) << what;
  EXPECT_EQ(a.contact_evaluations(), b.contact_evaluations()) << what;
  EXPECT_EQ(a.last_stats().max_overlap_ratio, b.last_stats().max_overlap_ratio) << what;
  for (int w = 0; w < a.wall_count(); ++w) {
    EXPECT_EQ(a.wall(w).contact_force.x, b.wall(w).contact_force.x) << what << ", wall " << w;
    EXPECT_EQ(a.wall(w).contact_force.z, b.wall(w).contact_force.z) << what << ", wall " << w;
  }
}

World demo_world(int threads, const EngineTuning& tuning = {}) {
  DemoDropOptions o;
  o.count = 300;
  o.threads = threads;
  o.tuning = tuning;
  return make_demo_drop(o);
}

TEST(World, AnyThreadCountGivesTheSameBits) {
  World one = demo_world(1);
  one.run(3000);
  ASSERT_GT(one.last_stats().contacts, 100);  // a bed with contacts across the rows
  ASSERT_GT(one.last_stats().wall_contacts, 10);
  for (int threads : {2, 3, 5}) {
    World w = demo_world(threads);
    w.run(3000);
    expect_same_state(one, w, std::to_string(threads) + " threads");
  }
}

TEST(World, AnyThreadCountGivesTheSameBitsWithTheMomentLimiter) {
  // The limiter sums each particle's rolling torques and caps beside its torque, in the
  // same order, and holds spins by them: the same bits for any split too.
  auto limited = [](int threads) {
    DemoDropOptions o;
    o.count = 300;
    o.threads = threads;
    o.rolling = "edem_rvd";
    o.rolling_limiter = "stop";
    return make_demo_drop(o);
  };
  World one = limited(1);
  one.run(3000);
  ASSERT_GT(one.last_stats().contacts, 100);
  for (int threads : {2, 3}) {
    World w = limited(threads);
    w.run(3000);
    expect_same_state(one, w, std::to_string(threads) + " threads, edem_rvd with its limiter");
  }
}

TEST(World, WhereTheRowsAreSplitChangesNoBit) {
  World one = demo_world(1);
  one.run(2000);
  std::vector<int> splits;
  for (const std::vector<double>& shares : {std::vector<double>{1, 9}, {1, 1}, {8, 2}}) {
    EngineTuning split;
    split.thread_shares = shares;
    split.balance_threads = false;
    World w = demo_world(2, split);
    w.run(2000);
    const RowPartition& part = w.partition();
    splits.push_back(part.end(0));
    EXPECT_GT(part.ghosts(1).size(), 0u);  // pairs cross the split: ghosts are evaluated
    expect_same_state(one, w,
                      "shares " + std::to_string(shares[0]) + ":" + std::to_string(shares[1]));
  }
  // The shares moved the split: three different places, in order.
  EXPECT_LT(splits[0], splits[1]);
  EXPECT_LT(splits[1], splits[2]);
}

TEST(World, PrefetchChangesNoBit) {
  for (int threads : {1, 2}) {
    EngineTuning never, always;
    never.prefetch_from_rows = std::numeric_limits<int>::max();
    always.prefetch_from_rows = 0;  // the bed of 300 is far below the default
    World plain = demo_world(threads, never), prefetched = demo_world(threads, always);
    plain.run(3000);
    prefetched.run(3000);
    ASSERT_GT(plain.last_stats().contacts, 100);
    expect_same_state(plain, prefetched, std::to_string(threads) + " thread(s)");
  }
}

TEST(World, LaneFinishChangesNoBit) {
  // The finish several rows at a time against one at a time: frozen rows among them (a glued
  // base gets no gravity), run() with its fused drift, and step() that stores the forces.
  // Both widths where the machine has AVX-512: the widest (eight) and four.
  bool ran = false;
  for (SimdWidth width : {SimdWidth::widest, SimdWidth::four}) {
    if (finish_block_width(width) == 0) continue;
    if (width == SimdWidth::four && finish_block_width(SimdWidth::widest) == 4) continue;
    ran = true;
    for (int threads : {1, 2}) {
      EngineTuning wide, one;
      wide.simd_width = width;
      one.simd_width = SimdWidth::one;
      World in_lanes = demo_world(threads, wide), plain = demo_world(threads, one);
      for (World* w : {&in_lanes, &plain})
        for (int i = 0; i < w->particles().size(); i += 7) w->freeze_particle(i);
      in_lanes.run(3000);
      plain.run(3000);
      for (int s = 0; s < 5; ++s) {
        in_lanes.step();
        plain.step();
      }
      ASSERT_GT(plain.last_stats().contacts, 50);  // the frozen rows hang in the drop
      ASSERT_GT(plain.max_speed(), 0.0);
      expect_same_state(plain, in_lanes,
                        std::to_string(finish_block_width(width)) + " lanes, " +
                            std::to_string(threads) + " thread(s)");
    }
  }
  if (!ran) GTEST_SKIP() << "neither AVX2 nor AVX-512: every finish takes the one-row loop";
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(World, ParticleLeavingTheDomainStopsTheRunWithAClearMessage) {
  WorldSettings s;
  s.time_step = 1e-5;
  s.domain_min = {-1, -1, -1};
  s.domain_max = {1, 1, 1};
  World w(study::table(), s);
  w.particles().add({0, 0, 0}, 0.005, study::pellet().density, 0);
  w.particles().add({0.5, 0, 0}, 0.005, study::pellet().density, 0, false, {100, 0, 0});
  const std::string msg = error_of([&] { w.run(2000); });
  EXPECT_NE(msg.find("particle 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("left the domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("step 5"), std::string::npos) << msg;  // 0.5 m at 1 mm per step
}

TEST(World, TheParticleLeavingIsNamedWithTheFinishInLanesOrNot) {
  // Rows 9 and 11 leave in the same step, inside the second block of eight rows and the
  // third of four: the lower one is named, whether the finish takes eight, four or one row
  // at a time.
  for (SimdWidth width : {SimdWidth::widest, SimdWidth::four, SimdWidth::one}) {
    WorldSettings s;
    s.time_step = 1e-5;
    s.gravity = {0, 0, 0};
    s.domain_min = {-1, -1, -1};
    s.domain_max = {1, 1, 1};
    s.tuning.simd_width = width;
    World w(study::table(), s);
    for (int i = 0; i < 20; ++i) {
      const bool fast = i == 9 || i == 11;
      w.particles().add({0.5, 0.05 * i - 0.5, 0}, 0.005, study::pellet().density, 0, false,
                        {fast ? 100.0 : 0.0, 0, 0});
    }
    const std::string msg = error_of([&] { w.run(2000); });
    EXPECT_NE(msg.find("particle 9 at step 5"), std::string::npos) << msg;
  }
}

TEST(World, ASlowParticleRollingOutIsNotCalledABlowUp) {
  WorldSettings s;
  s.time_step = 1e-5;
  s.gravity = {0, 0, 0};
  s.domain_min = {-1, -1, -1};
  s.domain_max = {1, 1, 1};
  World w(study::table(), s);
  w.particles().add({0.99, 0, 0}, 0.005, study::pellet().density, 0, false,
                    {1.0, 0, 0});  // out after 1000 steps
  const std::string msg = error_of([&] { w.run(2000); });
  EXPECT_NE(msg.find("left the domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a blow-up"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("time step"), std::string::npos) << msg;
}

TEST(World, BlowUpIsReportedWithParticleStepAndLikelyCause) {
  // Two sinter spheres overlapping by 60 % of a radius: the contact force throws them
  // out at absurd speed; with a tight domain the guard names the insertion overlap.
  WorldSettings s;
  s.time_step = 1.5e-5;
  s.gravity = {0, 0, 0};
  s.domain_min = {-0.05, -0.05, -0.05};
  s.domain_max = {0.05, 0.05, 0.05};
  World w(study::table(), s);
  const int sinter = w.materials().id("sinter");
  w.particles().add({0, 0, 0}, 0.004, 3300.0, sinter);
  w.particles().add({0.0056, 0, 0}, 0.004, 3300.0, sinter);
  const std::string msg = error_of([&] { w.run(1000); });
  EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at step"), std::string::npos) << msg;
  EXPECT_NE(msg.find("overlapping at insertion"), std::string::npos) << msg;
}

TEST(World, UnsafeFixedStepAndMissingPairAreRefused) {
  WorldSettings s;
  s.time_step = 5e-5;  // > Rayleigh time of sinter (21 us)
  World w(study::table(), s);
  w.particles().add({0, 0, 0}, 0.004, 3300.0, w.materials().id("sinter"));
  EXPECT_THROW(w.prepare(), InputError);

  MaterialTable t;
  t.add(study::pellet());
  t.add(study::steel());
  t.set_pair("pellet", "pellet", study::find_pair("pellet", "pellet")->coefficients);
  World v(std::move(t), WorldSettings{});
  v.particles().add({0, 0, 0.1}, 0.005, study::pellet().density, 0);
  v.add_wall(make_plane_wall("floor", 1, {0, 0, 0}, {0, 0, 1}));
  try {
    v.prepare();
    ADD_FAILURE() << "missing pellet-steel pair accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pairs.pellet-steel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace repose
