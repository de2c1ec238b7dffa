// Throughput benchmark of the engine on a dense settled bed: particle-steps per second and
// nanoseconds per contact, for given sizes, thread counts and stray pellets. Not a test:
// timing only.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose {

struct BenchOptions {
  std::vector<int> sizes{2000, 20000};
  std::vector<int> threads{1, 2};
  long steps = 2000;          // timed steps per run
  double settle_time = 0.4;   // s of settling before timing (not timed)
  double time_step = 1.5e-5;  // s
  bool shuffle_rows = true;   // rows in random order, as random insertion leaves them
  int sort_interval = 10;     // spatial re-sort every this many list builds (0: never)
  // Each bed is timed with a stray pellet this far above it (m; 0: the bed alone) for each
  // value, alternated with the thread counts: a far grain must not slow the bed down.
  std::vector<double> strays{0.0};
  // Timed runs per size and thread count, alternating the thread counts (their order flips
  // every other repeat): the machine's speed drifts, and a median of runs taken in the same
  // minutes is steadier than one run.
  int repeats = 1;
  // Directory of settled beds (bed_file.hpp): a bed found there as bed-<count>.csv is loaded
  // instead of settled, and a bed settled here is saved there. Empty: settle every bed.
  // A loaded bed has no contact history: kWarmUpSteps untimed steps form it before timing.
  std::string beds_dir;
  static constexpr long kWarmUpSteps = 200;
  bool verbose = true;
};

struct BenchRun {
  int particles = 0, threads = 0;  // particles of the bed, without the stray
  double stray = 0;                // m above the bed (0: none)
  long steps = 0;
  double wall_seconds = 0;                // median of wall_seconds_runs
  std::vector<double> wall_seconds_runs;  // one per repeat, in the order they ran
  double particle_steps_per_second = 0;
  double ns_per_particle_step = 0;
  double ns_per_contact = 0;
  double contacts_per_particle = 0;
  long neighbour_builds = 0;
  double settle_wall_seconds = 0;        // 0 for a loaded bed
  bool bed_loaded = false;               // from BenchOptions::beds_dir
  double engine_bytes_per_particle = 0;  // World::memory_bytes() / particles after the run
};

std::vector<BenchRun> run_bed_benchmark(const BenchOptions& o);
// Where a bed of `count` pellets is kept in o.beds_dir.
std::string bed_path(const BenchOptions& o, int count);
nlohmann::json bench_to_json(const BenchOptions& o, const std::vector<BenchRun>& runs);

}  // namespace repose
