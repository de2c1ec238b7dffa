// The lifting-speed study as a job: the angle at several lift speeds and seeds, run as a sweep
// over protocol.lift_speed and so resumable in its folder (the same spec again runs only what
// is missing; another study into the folder is refused, DIR/sweep.json holding the
// definition). Each run's files land in DIR/cases/<case-id>/<seed>/; the job writes
// DIR/speed.csv (one row per run), DIR/speed-mean.csv (one row per speed), DIR/study.json and
// the plot speed.png/.svg with its gnuplot script. `repose speed-study` and `repose study`
// run it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/gnuplot_plot.hpp"
#include "jobs/progress.hpp"
#include "pile/stop_token.hpp"
#include "study/speed_study.hpp"

namespace repose {

struct SpeedStudySpec {
  std::string scenario;                // as the user named it (a preset or a .toml path)
  std::vector<std::string> overrides;  // as given
  Scenario base;                       // the scenario resolved with the overrides
  SpeedStudyOptions options;           // speeds, seeds, jobs
  std::optional<std::string> out;      // unset: runs/speed-<name>-<time>
  ProgressCallback progress;           // job "speed-study", once per finished run
  // Before the first run: the folder, the runs in all and those already done.
  std::function<void(const std::string& folder, std::size_t runs, std::size_t done)> on_start;
  const StopToken* stop = nullptr;
};

struct SpeedStudyJobResult {
  std::string folder;
  SpeedStudyOptions options;  // as run
  SpeedStudyResult result;
  nlohmann::json study;  // study.json
  PlotOutcome plot;
  int failed = 0;
};

// Throws InputError for bad input (nothing created), SimulationError when every run failed
// (the folder then goes as it came) and Interrupted on a stop (the finished runs stay).
SpeedStudyJobResult speed_study_job(const SpeedStudySpec& spec);

}  // namespace repose
