// A sweep as a job: a scenario over ranges of its keys (any numeric key, or mu_s and mu_r of
// the varied pair), every case and seed as a one-thread run, resumable in its folder (the
// same spec again runs only what is missing; another definition into the folder is refused),
// then sweep.csv, sweep-mean.csv and the plots. A shard (or a SLURM array task) runs every
// N-th run and leaves the tables to collect_sweep, which builds them once all are in. `repose
// sweep` and the Python module's sweep() are this call.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "jobs/progress.hpp"
#include "pile/stop_token.hpp"
#include "study/sweep_definition.hpp"
#include "study/sweep_runner.hpp"

namespace repose {

struct SweepShard {
  int index = 1, count = 1;  // this is shard `index` of `count`
};

// "K/N", or "" for SLURM_ARRAY_TASK_ID (counted from SLURM_ARRAY_TASK_MIN, default 0) of
// SLURM_ARRAY_TASK_COUNT when they are set, else the whole sweep. Throws InputError.
SweepShard sweep_shard(const std::string& text);

struct SweepSpec {
  std::string scenario;                // as the user named it (a preset or a .toml path)
  std::vector<std::string> overrides;  // as given
  Scenario base;                       // the scenario resolved with the overrides
  std::vector<std::string> vary;       // "KEY=FROM:TO:STEP"
  std::string mu_s, mu_r;              // "FROM:TO:STEP" of the varied pair's, or ""
  int replicates = 1;
  int jobs = 0;                    // runs at a time (0: one per core)
  std::optional<std::string> out;  // unset: runs/sweep-<name>-<time>
  SweepShard shard;                // see sweep_shard
  double checkpoint_every = 0;     // wall seconds between a running run's checkpoints; 0: none
  ProgressCallback progress;       // job "sweep", once per finished run
  std::function<void(const std::string& folder, std::size_t cases)> on_start;
  const StopToken* stop = nullptr;
};

struct SweepJobResult {
  std::string folder;
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
  std::vector<SweepJob> jobs;  // this shard's
  SweepRunSummary summary;
  bool collected = false;             // the tables and plots were written (the whole sweep)
  int missing = 0;                    // runs without a result when collected
  std::string missing_list;           // the first few of them, for a message
  std::string folder_warning;         // of a folder read back (SweepFolder::warning)
  std::vector<std::string> warnings;  // the plots', and cases without an interval
};

// Throws InputError for bad input (nothing created), SimulationError when every run failed
// and Interrupted on a stop (the finished runs stay).
SweepJobResult sweep_job(const SweepSpec& spec);

// The tables and plots of a sweep folder from its sweep.json and the runs present.
SweepJobResult collect_sweep(const std::string& dir, const std::string& flag = "--collect");

}  // namespace repose
