// A dense bed of pellets in a square steel box, the benchmark's workload.
#include <cmath>
#include <random>

#include <algorithm>

#include "dem/errors.hpp"
#include "dem/spatial_sort.hpp"
#include "scenes/scenes.hpp"
#include "study/study_data.hpp"

namespace repose {

namespace {
constexpr double kDiameter = 0.010, kSpacing = 1.2 * kDiameter;
// Lattice sites per side: width L and height L/2 hold the bed at the lattice's packing.
int sites_per_side(int count) {
  return std::max(2, static_cast<int>(std::ceil(std::cbrt(2.0 * count))));
}
}  // namespace

double settled_bed_width(int count) {
  return sites_per_side(count) * kSpacing;
}

World make_settled_bed(const SettledBedOptions& o) {
  if (o.count < 1 || o.count > 10000000)
    throw InputError("key 'count' = " + std::to_string(o.count) +
                     " is out of range; allowed [1, 10000000]");
  const double d = kDiameter, r = 0.5 * d, spacing = kSpacing;
  const int per_side = sites_per_side(o.count);
  const double width = settled_bed_width(o.count);
  WorldSettings s;
  s.time_step = o.time_step;
  s.threads = o.threads;
  s.sort_interval = o.sort_interval;
  s.domain_min = {-width, -width, -0.1};
  s.domain_max = {2 * width, 2 * width, 4 * width + 1.0 + o.stray_room};
  World world(study::table(), s);
  const int pellet = world.materials().id("pellet");
  const int steel = world.materials().id("steel");
  world.add_wall(make_plane_wall("floor", steel, {0, 0, 0}, {0, 0, 1}));
  world.add_wall(make_plane_wall("x-", steel, {0, 0, 0}, {1, 0, 0}));
  world.add_wall(make_plane_wall("x+", steel, {width, 0, 0}, {-1, 0, 0}));
  world.add_wall(make_plane_wall("y-", steel, {0, 0, 0}, {0, 1, 0}));
  world.add_wall(make_plane_wall("y+", steel, {0, width, 0}, {0, -1, 0}));
  std::mt19937_64 rng(o.seed);
  // Jitter (at most 0.087 d per particle, so no overlaps) and random velocities make the
  // lattice collapse into a random packing instead of standing as columns.
  std::uniform_real_distribution<double> jitter(-0.05 * d, 0.05 * d), speed(-0.2, 0.2);
  int placed = 0;
  for (int iz = 0; placed < o.count; ++iz)
    for (int iy = 0; iy < per_side && placed < o.count; ++iy)
      for (int ix = 0; ix < per_side && placed < o.count; ++ix) {
        const Vec3 x{(ix + 0.5) * spacing + jitter(rng), (iy + 0.5) * spacing + jitter(rng),
                     r + 0.1 * d + iz * spacing + jitter(rng)};
        world.particles().add(x, r, 2284.0, pellet, false, {speed(rng), speed(rng), speed(rng)});
        ++placed;
      }
  if (o.shuffle_rows) {
    std::vector<int> order(world.particles().size());
    for (int i = 0; i < world.particles().size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    permute_particles(world.particles(), order);
  }
  return world;
}

void add_stray_pellet(World& world, double distance) {
  Particles& p = world.particles();
  Vec3 lo = p.position.at(0), hi = lo;
  for (const Vec3& x : p.position) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  p.add({0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), hi.z + distance}, 0.5 * kDiameter, 2284.0,
        world.materials().id("pellet"), true);
}

}  // namespace repose
