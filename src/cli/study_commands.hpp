// The study's commands as functions, and what each prints of its job's result, which `repose
// study` prints for each of its parts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/calibrate_options.hpp"
#include "jobs/speed_study_job.hpp"
#include "jobs/sweep_job.hpp"

namespace repose::cli {

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> vary, overrides;
  std::string mu_s, mu_r;
  int replicates = 1;
  int jobs = 0;
  std::string out;
  std::string shard;    // "K/N", 1 <= K <= N
  std::string collect;  // a sweep folder to build the tables of
  bool quiet = false;
  double checkpoint_every = 0;  // wall seconds between a running job's checkpoints; 0: none
};

struct SpeedStudyArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string speeds = "0.1:0.7:0.1";
  int seeds = 2;
  int jobs = 0;
  std::optional<std::string> out;  // unset: runs/speed-<name>-<timestamp>; "" is refused
  bool quiet = false;
};

// Each throws InputError for bad input before any run and SimulationError when every run
// failed; a rerun with the same arguments resumes.
void run_sweep_command(const SweepArgs& a);
void run_speed_study_command(const SpeedStudyArgs& a);
void run_calibrate_command(const CalibrateArgs& a);

// What each job's command prints when the job is done (the study prints all three).
void print_sweep_result(const SweepJobResult& r, const SweepShard& shard);
void print_speed_study_result(const SpeedStudyJobResult& r);
// The result's warnings from the `printed_warnings`-th on, then each group's line.
void print_calibration_result(const CalibrateJobResult& r, std::size_t printed_warnings = 0);

}  // namespace repose::cli
