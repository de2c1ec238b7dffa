// Ready-made scenes built from the study's materials: the demo drop into a steel cylinder,
// and the dense settled bed used by the benchmark. Each returns a ready World.
#pragma once

#include <cstdint>
#include <string>

#include "dem/world.hpp"

namespace repose {

struct DemoDropOptions {
  int count = 400;            // pellets (d = 10 mm)
  double restitution = 0.42;  // pellet-pellet pair of the study
  double mu_s = 0.65, mu_r = 0.24;
  std::string rolling = "epsd";
  std::string rolling_limiter = "none";  // "stop": the moment limiter
  double time_step = 1.5e-5;             // s (the study's step)
  int threads = 1;
  std::uint64_t seed = 1;
  EngineTuning tuning;  // changes no bit of the results
};

// A few hundred pellets on a jittered lattice inside a steel cylinder (inner diameter
// 0.10 m, height 0.30 m) standing on a steel plate at z = 0, dropped under gravity.
World make_demo_drop(const DemoDropOptions& o);

struct SettledBedOptions {
  int count = 2000;           // pellets (d = 10 mm, study values)
  double time_step = 1.5e-5;  // s
  int threads = 1;
  // Rows in random order (as random insertion leaves them) instead of lattice order.
  bool shuffle_rows = true;
  int sort_interval = 10;  // WorldSettings::sort_interval (0: never re-sort)
  std::uint64_t seed = 1;
  // Room in the domain for a stray pellet this far above the bed (add_stray_pellet), m.
  double stray_room = 0.0;
};

// Pellets on a jittered cubic lattice (spacing 1.2 d) with random velocities in a square
// steel box about twice as wide as the settled bed is high. Run it for ~0.4 s to get a
// dense random bed.
World make_settled_bed(const SettledBedOptions& o);
// The inner width of that bed's square box (m).
double settled_bed_width(int count);
// Appends one glued pellet `distance` m above the highest particle, over the bed's centre:
// a grain far from the rest, held in place so that it adds no list builds of its own.
void add_stray_pellet(World& world, double distance);

}  // namespace repose
