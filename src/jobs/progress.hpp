// The one shape in which every job of this folder reports how far it is: the command line
// prints it, the Python module hands it to its callback. A single run fills the run fields;
// a job of many runs (replicates, sweep, speed study, calibration, study) counts its runs and
// says what just finished in `message`.
#pragma once

#include <functional>
#include <string>

namespace repose {

struct Progress {
  std::string job;      // "run", "replicates", "sweep", "speed-study", "calibrate", "study"
  std::string message;  // a line for a log: what just happened
  // Runs of a job of many: finished (failed included), to run in all, failed; 0 for one run.
  int done = 0, total = 0, failed = 0;
  double eta_seconds = 0;  // wall seconds left, an estimate (0: none yet)
  // One run in progress (job "run"); see ProgressInfo.
  std::string phase;
  double time = 0, phase_time = 0, phase_limit = 0;  // s simulated
  int moving = 0;                                    // sample particles still moving
  double max_speed = 0, steps_per_second = 0;
};

using ProgressCallback = std::function<void(const Progress&)>;

}  // namespace repose
