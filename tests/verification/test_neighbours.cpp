// Neighbour search against brute force (issue test 6): the Verlet list and the wall
// candidate lists hold every pair within reach, on random polydisperse configurations with
// frozen particles and walls, also with particles far from the rest; the list's rows are
// brute force's to the last entry, and no contact is missed while particles move within the
// skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "dem/walls/mesh_shapes.hpp"
#include "study/study_data.hpp"
#include "support/record.hpp"
#include "support/rigs.hpp"

namespace repose {
namespace {

World random_world(std::uint64_t seed, int n, int threads) {
  WorldSettings s = testing::quiet_settings(1e-5);
  s.threads = threads;
  s.skin = 0.0008;
  World w(study::table(), s);
  const int pellet = w.materials().id("pellet"), steel = w.materials().id("steel");
  w.add_wall(make_plane_wall("floor", steel, {0, 0, 0.002}, {0, 0, 1}));
  w.add_wall(make_shell_wall("cylinder", steel,
                             ShellGeometry::cylinder(0.05, 0.05, 0.08, 0.0, 0.06, 0.002)));
  w.add_wall(make_mesh_wall("tube", steel, make_tube_mesh(0.03, 0.0, 0.05, 24)));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.1), r(0.002, 0.006), f(0.0, 1.0);
  for (int i = 0; i < n; ++i)
    w.particles().add({u(rng), u(rng), 0.6 * u(rng)}, r(rng), study::pellet().density, pellet,
                      f(rng) < 0.2);
  return w;
}

std::set<std::pair<int, int>> listed_pairs(const World& w) {
  std::set<std::pair<int, int>> s;
  const auto& nl = w.neighbours();
  for (int i = 0; i < w.particles().size(); ++i)
    for (int k = nl.row_begin(i); k < nl.row_end(i); ++k) s.insert({i, nl.partner(k)});
  return s;
}

std::set<std::pair<int, int>> brute_pairs(const Particles& p, double reach_extra) {
  std::set<std::pair<int, int>> s;
  for (int i = 0; i < p.size(); ++i)
    for (int j = i + 1; j < p.size(); ++j) {
      if (p.frozen[i] && p.frozen[j]) continue;
      const double reach = p.radius[i] + p.radius[j] + reach_extra;
      if (norm2(p.position[j] - p.position[i]) < reach * reach) s.insert({i, j});
    }
  return s;
}

TEST(Neighbours, VerletListEqualsBruteForce) {
  for (std::uint64_t seed : {1, 2, 3})
    for (int threads : {1, 2}) {
      World w = random_world(seed, 1500, threads);
      w.prepare();
      const auto listed = listed_pairs(w);
      const auto brute = brute_pairs(w.particles(), w.neighbours().skin());
      EXPECT_EQ(listed, brute) << "seed " << seed << ", threads " << threads;
      testing::record("6 neighbour list = brute force", "pairs, seed " + std::to_string(seed),
                      static_cast<double>(brute.size()), static_cast<double>(listed.size()));
    }
}

// The list as compressed rows, the way brute force orders it: rows by i, partners ascending.
struct Rows {
  std::vector<int> offset{0}, partner;
};

Rows brute_rows(const Particles& p, double skin) {
  Rows r;
  for (int i = 0; i < p.size(); ++i) {
    for (int j = i + 1; j < p.size(); ++j) {
      if (p.frozen[i] && p.frozen[j]) continue;
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (norm2(p.position[j] - p.position[i]) < reach * reach) r.partner.push_back(j);
    }
    r.offset.push_back(static_cast<int>(r.partner.size()));
  }
  return r;
}

Rows listed_rows(const World& w) {
  const NeighbourList& nl = w.neighbours();
  const int n = w.particles().size();
  Rows r;
  r.offset.assign(nl.offsets(), nl.offsets() + n + 1);
  r.partner.assign(nl.partners(), nl.partners() + nl.pair_count());
  return r;
}

TEST(Neighbours, ListRowsAreBruteForcesAlsoWithParticlesFarAway) {
  for (std::uint64_t seed : {4, 5})
    for (int threads : {1, 2}) {
      World w = random_world(seed, 1500, threads);
      const int pellet = w.materials().id("pellet");
      // Grains thrown far off on every side (one pair of them touching), which stretch the
      // particles' bounding box a thousandfold.
      for (const Vec3& x :
           {Vec3{10.05, 0.05, 0.03}, Vec3{-700.0, 0.02, 0.5}, Vec3{0.05, 0.05, 950.0},
            Vec3{500.0, -500.0, 500.0}, Vec3{500.007, -500.0, 500.0}})
        w.particles().add(x, 0.004, study::pellet().density, pellet);
      w.prepare();
      const Rows listed = listed_rows(w);
      const Rows brute = brute_rows(w.particles(), w.neighbours().skin());
      EXPECT_EQ(listed.offset, brute.offset) << "seed " << seed << ", threads " << threads;
      EXPECT_EQ(listed.partner, brute.partner) << "seed " << seed << ", threads " << threads;
      const int far_pair_row = w.particles().size() - 2;
      EXPECT_EQ(brute.offset[far_pair_row + 1] - brute.offset[far_pair_row], 1);
      testing::record(
          "6 neighbour rows = brute force, far grains",
          "pairs, seed " + std::to_string(seed) + ", threads " + std::to_string(threads),
          static_cast<double>(brute.partner.size()), static_cast<double>(listed.partner.size()));
    }
}

TEST(Neighbours, WallCandidatesEqualBruteForce) {
  World w = random_world(7, 1500, 2);
  w.prepare();
  const Particles& p = w.particles();
  const double skin = w.neighbours().skin();
  for (int wi = 0; wi < w.wall_count(); ++wi) {
    std::set<int> brute;
    for (int i = 0; i < p.size(); ++i) {
      if (p.frozen[i]) continue;
      const double reach = p.radius[i] + skin;
      const auto& g = w.wall(wi).geometry;
      double d;
      if (auto* pl = std::get_if<PlaneGeometry>(&g))
        d = pl->signed_distance(p.position[i]);
      else if (auto* sh = std::get_if<ShellGeometry>(&g))
        d = sh->closest(p.position[i]).distance;
      else {
        const auto& mesh = *std::get<std::shared_ptr<const TriangleMesh>>(g);
        d = INFINITY;
        for (int t = 0; t < mesh.triangle_count(); ++t)
          d = std::min(d, norm(p.position[i] - mesh.closest_point(t, p.position[i]).point));
      }
      if (d < reach) brute.insert(i);
    }
    const auto& wl = w.wall_candidates(wi);
    const std::set<int> listed(wl.particle.begin(), wl.particle.end());
    // Meshes are listed by triangle boxes, a superset of the exact distance test.
    if (wi == 2)
      EXPECT_TRUE(std::includes(listed.begin(), listed.end(), brute.begin(), brute.end()));
    else
      EXPECT_EQ(listed, brute) << "wall " << w.wall(wi).name;
    testing::record("6 wall candidates vs brute force", w.wall(wi).name,
                    static_cast<double>(brute.size()), static_cast<double>(listed.size()));
  }
}

TEST(Neighbours, NoContactMissedWhileParticlesMoveWithinHalfTheSkin) {
  World w = random_world(11, 1500, 1);
  w.prepare();
  const auto listed = listed_pairs(w);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> dir(0.0, 1.0);
  Particles& p = w.particles();
  const double step = 0.499 * w.neighbours().skin();
  for (int i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    Vec3 d{dir(rng), dir(rng), dir(rng)};
    p.position[i] += d * (step / norm(d));
  }
  ASSERT_FALSE(w.neighbours().needs_rebuild(p));
  const auto touching = brute_pairs(p, 0.0);
  for (const auto& pr : touching) EXPECT_TRUE(listed.count(pr)) << pr.first << "-" << pr.second;
  // One step further and the list must ask to be rebuilt.
  p.position[0] += Vec3{0.6 * w.neighbours().skin(), 0, 0};
  EXPECT_TRUE(w.neighbours().needs_rebuild(p));
}

TEST(Neighbours, HistorySurvivesRebuilds) {
  // Two touching spheres sheared slowly (below the Coulomb limit): the tangential spring
  // must keep growing while the list is rebuilt around them every few steps.
  WorldSettings s = testing::quiet_settings(1e-5);
  s.skin = 2e-8;  // tiny skin: shearing at 1e-4 m/s rebuilds every 10 steps
  World w(study::table(), s);
  const int pellet = w.materials().id("pellet");
  w.particles().add({0, 0, 0}, 0.005, study::pellet().density, pellet, true);
  w.particles().add({0.00999, 0, 0}, 0.005, study::pellet().density, pellet);
  w.prepare();
  double last = 0;
  const long builds0 = w.neighbours().builds();
  for (int k = 0; k < 1000; ++k) {
    w.particles().velocity[1] = {0, 1e-4, 0};  // imposed shear, normal motion removed
    w.particles().position[1].x = 0.00999;
    w.particles().omega[1] = {};
    w.step();
    const double h = norm(w.neighbours().history(w.neighbours().row_begin(0)).tangential);
    EXPECT_GT(h, last) << "spring reset at step " << k;
    last = h;
  }
  EXPECT_GT(w.neighbours().builds() - builds0, 50);
  // Appending a particle re-prepares the world; the existing contact keeps its spring.
  w.particles().add({0.5, 0.5, 0.5}, 0.005, study::pellet().density, pellet);
  w.particles().velocity[1] = {0, 1e-4, 0};
  w.particles().omega[1] = {};
  w.step();
  const double after_append = norm(w.neighbours().history(w.neighbours().row_begin(0)).tangential);
  EXPECT_GT(after_append, last);
  last = after_append;
  // The spring carries most of the imposed shear 1e-6 m (the torque half-kick spins the
  // sphere a little each step, so not all of it).
  EXPECT_GT(last, 0.5e-6);
}

}  // namespace
}  // namespace repose
