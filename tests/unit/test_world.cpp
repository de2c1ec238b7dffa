// World behaviour outside the physics: bit-identical results for a given thread count and
// between run(k) and k calls of step(), the blow-up guards, refusal of unsafe steps and of
// missing pairs.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "dem/errors.hpp"
#include "scenes/scenes.hpp"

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

TEST(World, ThreadCountsAgreeClosely) {
  const auto a = run_demo(1, 1500);
  const auto b = run_demo(2, 1500);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, norm(a[i] - b[i]));
  EXPECT_LT(worst, 1e-6);  // only summation order differs (chaos grows it later)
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
  w.particles().add({0, 0, 0}, 0.005, 2284.0, 0);
  w.particles().add({0.5, 0, 0}, 0.005, 2284.0, 0, false, {100, 0, 0});
  const std::string msg = error_of([&] { w.run(2000); });
  EXPECT_NE(msg.find("particle 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("left the domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("step 5"), std::string::npos) << msg;  // 0.5 m at 1 mm per step
}

TEST(World, ASlowParticleRollingOutIsNotCalledABlowUp) {
  WorldSettings s;
  s.time_step = 1e-5;
  s.gravity = {0, 0, 0};
  s.domain_min = {-1, -1, -1};
  s.domain_max = {1, 1, 1};
  World w(study::table(), s);
  w.particles().add({0.99, 0, 0}, 0.005, 2284.0, 0, false, {1.0, 0, 0});  // out after 1000 steps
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
  t.set_pair("pellet", "pellet", {0.42, 0.65, 0.24});
  World v(std::move(t), WorldSettings{});
  v.particles().add({0, 0, 0.1}, 0.005, 2284.0, 0);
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
