// The engine demo: pellets dropped into a steel cylinder on a steel plate.
#include <cmath>
#include <random>

#include "dem/errors.hpp"
#include "scenes/scenes.hpp"
#include "study/study_data.hpp"

namespace repose {

World make_demo_drop(const DemoDropOptions& o) {
  if (o.count < 1 || o.count > 100000)
    throw InputError("key 'count' = " + std::to_string(o.count) +
                     " is out of range; allowed [1, 100000]");
  MaterialTable table = study::table();
  table.set_pair("pellet", "pellet", {o.restitution, o.mu_s, o.mu_r});
  WorldSettings s;
  s.time_step = o.time_step;
  s.threads = o.threads;
  s.tuning = o.tuning;
  s.contact.rolling = parse_rolling_model(o.rolling);
  s.contact.rolling_limiter = parse_rolling_limiter(o.rolling_limiter);
  const double inner_d = 0.10, height = 0.30, d = 0.010, r = 0.5 * d;
  s.domain_min = {-0.5, -0.5, -0.1};
  s.domain_max = {0.5, 0.5, 1.0};
  World world(std::move(table), s);
  const int pellet = world.materials().id("pellet");
  const int steel = world.materials().id("steel");
  world.add_wall(make_plane_wall("floor", steel, {0, 0, 0}, {0, 0, 1}));
  world.add_wall(make_shell_wall("cylinder", steel,
                                 ShellGeometry::cylinder(0, 0, inner_d, 0.0, height, 0.002)));

  // Square lattice clipped to the cylinder, layer above layer, with a small jitter.
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> jitter(-0.01 * d, 0.01 * d);
  const double spacing = 1.05 * d;
  const double reach = 0.5 * inner_d - r - 0.02 * d;
  int placed = 0;
  for (int layer = 0; placed < o.count; ++layer) {
    const double z = r + 0.05 * d + layer * spacing;
    for (int iy = -20; iy <= 20 && placed < o.count; ++iy)
      for (int ix = -20; ix <= 20 && placed < o.count; ++ix) {
        const double x = ix * spacing, y = iy * spacing;
        if (std::hypot(x, y) > reach) continue;
        world.particles().add({x + jitter(rng), y + jitter(rng), z}, r, 2284.0, pellet);
        ++placed;
      }
  }
  return world;
}

}  // namespace repose
