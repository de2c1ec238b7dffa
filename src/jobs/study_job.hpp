// The whole study as a job: the friction sweep of every group into DIR/sweeps/<group>/, the
// lifting-speed study into DIR/speed-study/, the calibration of every group from its sweep into
// DIR/calibration/ and DIR/report.md over all of it. Each part is the job of its own name run
// into its folder, so the same spec again resumes wherever the study stopped; DIR/study.json
// refuses another study into DIR. `repose study` is this call.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "jobs/calibrate_job.hpp"
#include "jobs/progress.hpp"
#include "jobs/speed_study_job.hpp"
#include "jobs/sweep_job.hpp"
#include "pile/stop_token.hpp"
#include "study/study_data.hpp"

namespace repose {

struct StudySpec {
  std::optional<std::string> out;                                // unset: runs/study-<time>
  std::vector<std::string> groups;                               // empty: the seven
  std::string mu_s = study::kSweepMuS, mu_r = study::kSweepMuR;  // FROM:TO:STEP
  int replicates = 3;                                            // seeds per sweep case
  std::string speeds = study::kSpeedStudySpeeds;                 // START:STOP:STEP or A,B,C
  int seeds = 3;                                                 // per speed
  bool speed_study = true;
  double tolerance = 1.0;            // degrees
  int verification_replicates = 10;  // of each group's verification
  bool consistent = false;           // the calibration as one consistent set of pairs
  std::vector<std::string> overrides;
  int jobs = 0;  // runs at a time (0: one per core)
  // Every part's lines (job "sweep", "speed-study", "calibrate"), and one of job "study" as each
  // part starts.
  ProgressCallback progress;
  const StopToken* stop = nullptr;
};

struct StudyJobResult {
  std::string folder;
  std::string report;                  // DIR/report.md
  std::vector<SweepJobResult> sweeps;  // in the order of the groups
  std::optional<SpeedStudyJobResult> speed_study;
  CalibrateJobResult calibration;
};

// Every refusal of every part happens before the first run. Throws InputError for bad input,
// SimulationError when every run of a part failed, Interrupted on a stop (the finished runs
// stay; the same spec again continues).
StudyJobResult study_job(StudySpec spec);

// The command line that reproduces a study (for its report).
std::string study_command_line(const StudySpec& spec, const std::string& dir);

}  // namespace repose
