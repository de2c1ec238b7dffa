// The lifting-speed study (docs/study.md): one scenario run at several lift speeds and
// seeds, the angle per run (profile method and silhouettes), its mean over seeds per speed,
// and the spread (max - min of the per-speed means) over a speed band, 0.2-0.7 m/s in the
// study.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pile/scenario.hpp"
#include "study/parallel_runs.hpp"

namespace repose {

struct SpeedStudyOptions {
  std::vector<double> speeds;              // m/s
  int seeds = 2;                           // seeds scenario.seed, +1, ..., +seeds-1 at each speed
  int jobs = 0;                            // concurrent runs (0: one per hardware thread)
  double band_low = 0.2, band_high = 0.7;  // m/s, the band of the spread
};

struct SpeedRun {
  double speed = 0;  // m/s
  std::uint64_t seed = 0;
  double angle_mean = 0, angle_std = 0;  // degrees, the run's four directions
  double image_angle_mean = NAN;         // degrees, its silhouettes (NaN if not measured)
  double wall_seconds = 0;
  bool ok = false;
  std::string error;
  std::vector<std::string> warnings;
};

struct SpeedMean {
  double speed = 0;
  int runs = 0;           // finished runs with a valid angle
  double angle_mean = 0;  // degrees, mean over the seeds
  double angle_std = 0;   // degrees, standard deviation over the seeds (NaN for one)
  double angle_min = 0, angle_max = 0;
  double image_angle_mean = 0;  // degrees, mean over the seeds of the silhouette angle
};

struct SpeedStudyResult {
  std::vector<SpeedRun> runs;     // speed-major, then seed
  std::vector<SpeedMean> speeds;  // one per speed, in the order given
  double spread = 0;  // degrees, max - min of the per-speed means inside the band (NaN if < 2)
  double image_spread = 0;  // the same for the silhouette angle
  int speeds_in_band = 0;
  // The change across the band from a least-squares line through every run in it (angle
  // against speed), with its standard error: seed noise averages out here, where the spread
  // of a few seeds' means mostly measures that noise. NaN without 3 runs at 2 speeds.
  double trend = 0, trend_se = 0;
  double image_trend = 0, image_trend_se = 0;
};

// Parses "START:STOP:STEP" (inclusive, e.g. 0.1:0.7:0.1) or "A,B,C". Throws InputError
// naming `flag` for anything else, a non-positive speed or step, or more than 1000 speeds.
std::vector<double> parse_speed_list(const std::string& text, const std::string& flag);

// The scenarios of the study, in the order of SpeedStudyResult::runs.
std::vector<Scenario> speed_study_scenarios(const Scenario& base, const SpeedStudyOptions& o);

// Runs them (on_run gets each finished run, in completion order) and summarises.
SpeedStudyResult run_speed_study(const Scenario& base, const SpeedStudyOptions& o,
                                 const std::function<void(const SpeedRun&)>& on_run = {},
                                 std::vector<RunOutcome>* outcomes = nullptr);

// The summary of given runs (also used to re-summarise kept runs).
SpeedStudyResult summarise_speed_runs(std::vector<SpeedRun> runs, const SpeedStudyOptions& o);

}  // namespace repose
