// Random insertion of the sample: no overlaps, inside the cylinder, sizes from the
// distribution, deterministic for a seed, and quick for 10^4 particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pile/container.hpp"
#include "pile/sample_generation.hpp"
#include "study/study_data.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

TEST(SampleGeneration, TenThousandParticlesWithoutOverlapInsideTheCylinder) {
  SampleSpec s;
  s.count = 10000;
  s.distribution = "uniform";
  s.diameter_min = 0.008;
  s.diameter_max = 0.013;
  std::mt19937_64 rng(3);
  const auto d = draw_sample_diameters(s, study::pellet().density, rng);
  ASSERT_EQ(d.size(), 10000u);
  for (double x : d) {
    EXPECT_GE(x, 0.008);
    EXPECT_LE(x, 0.013);
  }
  std::vector<double> r(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) r[k] = 0.5 * d[k];
  const auto c = insert_without_overlap(r, 0.1, 0.02, 0.3, rng);
  ASSERT_EQ(c.size(), r.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_LE(std::hypot(c[i].x, c[i].y) + r[i], 0.1 + 1e-12) << i;
    EXPECT_GE(c[i].z - r[i], 0.02 - 1e-12) << i;
  }
  // No overlaps: sort by z and compare neighbours within reach.
  std::vector<int> order(c.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a].z < c[b].z; });
  long overlaps = 0;
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size() && c[order[b]].z - c[order[a]].z < 0.013; ++b) {
      const int i = order[a], j = order[b];
      if (norm(c[i] - c[j]) < r[i] + r[j]) ++overlaps;
    }
  EXPECT_EQ(overlaps, 0);
}

TEST(SampleGeneration, SameSeedSamePositionsAndMassSetsTheCount) {
  SampleSpec s;
  s.count = 0;
  s.mass = 4.0;  // kg of 10 mm pellets: 3345 of them
  std::mt19937_64 a(7), b(7);
  const auto da = draw_sample_diameters(s, study::pellet().density, a),
             db = draw_sample_diameters(s, study::pellet().density, b);
  EXPECT_EQ(da.size(), 3345u);
  std::vector<double> r(da.size(), 0.005);
  const auto ca = insert_without_overlap(r, 0.05, 0.0, 0.3, a);
  const auto cb = insert_without_overlap(r, 0.05, 0.0, 0.3, b);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i) EXPECT_EQ(norm(ca[i] - cb[i]), 0.0);
}

TEST(SampleGeneration, TruncatedNormalStaysInItsRange) {
  SampleSpec s;
  s.count = 5000;
  s.distribution = "normal";
  s.diameter_min = 0.006;
  s.diameter_max = 0.008;
  s.diameter_mean = 0.007;
  s.diameter_std = 0.002;
  std::mt19937_64 rng(1);
  double mean = 0;
  for (double x : draw_sample_diameters(s, 3300.0, rng)) {
    EXPECT_GE(x, 0.006);
    EXPECT_LE(x, 0.008);
    mean += x / 5000;
  }
  EXPECT_NEAR(mean, 0.007, 1e-4);  // symmetric truncation keeps the mean
}

TEST(SampleGeneration, FunnelFillsClearOfItsWallsFromTheOutletUp) {
  ContainerSpec f;
  f.kind = "funnel";
  f.top_diameter = 0.25;
  f.outlet_diameter = 0.06;
  f.cone_height = 0.15;
  f.neck_height = 0.02;
  World w(study::table(), WorldSettings{});
  const double base = 0.01;
  const std::vector<int> walls = add_container_walls(w, f, base);
  ASSERT_EQ(walls.size(), 2u);  // neck and cone
  std::vector<double> r(2500, 0.005);
  std::mt19937_64 rng(5);
  const auto c =
      insert_without_overlap(r, container_insertion_reach(f, 1e-4), 0.125, base, 0.3, rng);
  ASSERT_EQ(c.size(), r.size());
  int in_neck = 0, above_top = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_GE(c[i].z - r[i], base - 1e-12) << i;
    for (int k : walls) {
      const auto& shell = std::get<ShellGeometry>(w.wall(k).geometry);
      EXPECT_GE(shell.closest(c[i]).distance, r[i]) << "particle " << i << " touches wall " << k;
    }
    in_neck += c[i].z < base + f.neck_height;
    above_top += c[i].z > base + f.total_height();
  }
  // The whole region is filled: the neck gets particles, and 2500 pellets at 30 % (4.4
  // litres) need more than the 3.2 litres of the funnel, so the column goes on above it.
  EXPECT_GT(in_neck, 5);
  EXPECT_GT(above_top, 100);
}

// Draws that cannot succeed stop with a message instead of spinning or exhausting memory,
// even for a spec that skipped the scenario checks.
TEST(SampleGeneration, HopelessDrawsStopWithTheKey) {
  SampleSpec s;
  s.count = 1;
  s.distribution = "normal";
  s.diameter_std = 1e6;  // almost no draw lands in [0.008, 0.013]
  std::mt19937_64 rng(1);
  testing::expect_input_error([&] { draw_sample_diameters(s, study::pellet().density, rng); },
                              {"sample.diameter_std", "[0.008, 0.013]"});
  SampleSpec m;
  m.count = 0;
  m.mass = 1e12;
  testing::expect_input_error([&] { draw_sample_diameters(m, study::pellet().density, rng); },
                              {"sample.mass", "2000000"});
}

TEST(SampleGeneration, InsertionRegionNarrowerThanAParticleGivesBothSizes) {
  std::mt19937_64 rng(1);
  testing::expect_input_error(
      [&] { insert_without_overlap(std::vector<double>(3, 0.005), 0.001, 0.0, 0.3, rng); },
      {"insertion region", "radius 0.001 m", "0.005 m"});
}

}  // namespace
}  // namespace repose
