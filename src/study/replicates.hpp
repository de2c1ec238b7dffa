// Replicates of one test: the same scenario with seeds seed, seed + 1, ..., seed + n - 1 (the
// lab repeats each test ten times), run as one-thread jobs, and the statistics of an angle
// over them: mean, standard error, seed-to-seed deviation and the 95 % interval of the mean.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pile/scenario.hpp"
#include "study/parallel_runs.hpp"

namespace repose {

struct AngleStatistic {
  int n = 0;                               // replicates with a finite angle
  double mean = NAN;                       // degrees
  double seed_std = NAN;                   // sample standard deviation over them (n - 1)
  double sem = NAN;                        // standard error of the mean, seed_std / sqrt(n)
  double ci95_low = NAN, ci95_high = NAN;  // mean -+ t(95 %, n - 1) sem
  std::vector<double> values;              // one per replicate, in seed order (NaN: none)
};

// The statistic of the finite values (NaN ones are kept in `values` but not counted).
AngleStatistic angle_statistic(std::vector<double> values);

struct ReplicateRun {
  std::uint64_t seed = 0;
  bool ok = false;
  std::string error;         // why the run failed
  double angle = NAN;        // degrees: its profile-method mean over the directions
  double image_angle = NAN;  // degrees: its silhouettes' headline angle (NaN if none)
  double wall_seconds = 0;
};

struct ReplicatesResult {
  std::vector<ReplicateRun> runs;  // in seed order
  AngleStatistic angle, image_angle;
};

constexpr int kMaxReplicates = 1000;

// The n scenarios (seeds s.seed ... s.seed + n - 1). Throws InputError naming `flag` for n
// outside [1, 1000] or seeds beyond 2^63.
std::vector<Scenario> replicate_scenarios(const Scenario& s, int n,
                                          const std::string& flag = "--replicates");

// Runs them with up to `jobs` at a time (0: one per core); on_done gets each finished run
// (index in seed order, outcome) in completion order. The outcomes, with every PileResult,
// go into *outcomes when given.
ReplicatesResult run_replicates(
    const Scenario& s, int n, int jobs,
    const std::function<void(std::size_t, const RunOutcome&)>& on_done = {},
    std::vector<RunOutcome>* outcomes = nullptr, const StopToken* stop = nullptr);

}  // namespace repose
