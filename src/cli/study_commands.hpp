// The study's commands as functions, so that `repose study` runs the sweeps, the
// lifting-speed study and the calibration in one go exactly as the separate commands do.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/calibrate_options.hpp"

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

// The warning of a sweep folder read back (SweepFolder::warning), if any, on stderr: the
// commands that read a sweep folder back (sweep --collect, calibrate --from) say it once per
// folder.
void warn_of_sweep_folder(const SweepFolder& f);

}  // namespace repose::cli
