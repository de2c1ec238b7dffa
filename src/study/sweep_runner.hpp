// Runs a sweep into a folder, resumably: each case x replicate is one one-thread job whose
// files land in DIR/cases/<case-id>/<seed>/ (renamed into place when complete, so a folder
// with a result.json is a finished job and a rerun skips it); then the tables of every
// finished job, sweep.csv and sweep-mean.csv.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "study/replicates.hpp"
#include "study/sweep_definition.hpp"

namespace repose {

struct SweepJob {
  std::size_t case_index = 0;
  std::uint64_t seed = 0;
  std::string folder;  // DIR/cases/<case-id>/<seed>
};

struct SweepProgress {
  int done = 0, failed = 0, running = 0, left = 0;  // of this invocation's jobs
  double eta_seconds = 0;                           // from the mean wall time so far
  const SweepJob* job = nullptr;                    // the one that just finished
  std::string error;                                // its error when it failed
  bool resumed = false;                             // it continued from its checkpoint
};

struct SweepRunSummary {
  int jobs = 0, skipped = 0, ran = 0, failed = 0;
  std::vector<std::string> job_errors;  // one per job: "" or why it failed
};

// Where a job of the sweep in `dir` keeps its files: dir/cases/<case-id>/<seed>.
std::string sweep_job_folder(const std::string& dir, const SweepCase& c, std::uint64_t seed);

// Every (case, seed) of the sweep, seeds first_seed ... first_seed + replicates - 1.
std::vector<SweepJob> sweep_jobs(const std::string& dir, const std::vector<SweepCase>& cases,
                                 int replicates, std::uint64_t first_seed);

// Whether the job's folder is in place (it holds a result.json): a finished job.
bool job_finished(const SweepJob& j);

// Runs the jobs not yet finished, `jobs` at a time (0: one per core). A failed job leaves no
// folder (it runs again on the next resume); its error is in the summary. With
// checkpoint_seconds > 0 each running job keeps a checkpoint beside its folder
// (DIR/cases/<case-id>/<seed>.checkpoint, see RunCheckpointPaths), so that a job stopped or
// killed mid-way continues from it on the next resume. A request of `stop` ends it with
// Interrupted (see run_in_parallel).
SweepRunSummary run_sweep(const std::vector<SweepCase>& cases, const std::vector<SweepJob>& jobs,
                          int parallel, const std::function<void(const SweepProgress&)>& progress,
                          double checkpoint_seconds = 0, const StopToken* stop = nullptr);

// Where a job keeps its checkpoint while it runs.
std::string job_checkpoint_path(const SweepJob& j);

// sweep.csv (one row per job: the varied keys, seed, status, the headline angle, the four
// directions, the silhouettes' angle, the bell's a and c in mm, pile height and base radius
// in m, wall seconds, error) and sweep-mean.csv (per case: the varied keys, n, mean, sem, seed
// std, the silhouettes' mean) from the folders present, written atomically into dir.
// job_errors (one per job, as run_sweep returns them) mark the jobs that failed. Returns the
// headline angle's statistic per case.
std::vector<AngleStatistic> write_sweep_tables(const std::string& dir,
                                               const std::vector<SweepCase>& cases,
                                               const std::vector<SweepJob>& jobs,
                                               const std::vector<std::string>& job_errors);

}  // namespace repose
