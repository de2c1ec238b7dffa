// The lifting-speed study (docs/study.md): one scenario run at several lift speeds and
// seeds, the angle per run (profile method and silhouettes), its mean over seeds per speed,
// and the spread (max - min of the per-speed means) over a speed band, 0.2-0.7 m/s in the
// study. Its runs are a sweep over protocol.lift_speed (sweep_runner.hpp): each speed one
// case, each speed x seed one job in DIR/cases/<case-id>/<seed>/, so a rerun resumes.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pile/scenario.hpp"
#include "study/sweep_definition.hpp"
#include "study/sweep_runner.hpp"

namespace repose {

struct SpeedStudyOptions {
  std::vector<double> speeds;       // m/s
  int seeds = 2;                    // seeds scenario.seed, +1, ..., +seeds-1 at each speed
  int jobs = 0;                     // concurrent runs (0: one per hardware thread)
  const StopToken* stop = nullptr;  // ends the study with Interrupted (finished runs stay)
  // m/s, the band of the spread: the summary's, so not part of the study's definition.
  double band_low = 0.2, band_high = 0.7;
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
  std::string folder;  // its job folder DIR/cases/<case-id>/<seed>, which a failed run lacks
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

// The study as sweep jobs, in the order of SpeedStudyResult::runs.
struct SpeedStudyPlan {
  std::vector<SweepCase> cases;  // one per speed, in the order given: c0000 is the first
  std::vector<SweepJob> jobs;    // speed-major, then seed scenario.seed, +1, ..., +seeds-1
};

// The plan of a study into `dir`. Throws InputError for a seed count outside [1, 1000] and,
// naming --speeds, for a speed listed twice or one the scenario refuses, before anything runs.
SpeedStudyPlan plan_speed_study(const Scenario& base, const SpeedStudyOptions& o,
                                const std::string& dir);

// The study's definition as its folder's sweep.json holds it: the command, the scenario's
// name, its overrides and resolved form, the speeds, the seed count and the first seed. Two
// studies with equal definitions run the same jobs and may share a folder.
nlohmann::json speed_study_definition_json(const std::string& scenario_source,
                                           const std::vector<std::string>& overrides,
                                           const Scenario& base, const SpeedStudyOptions& o);

// The run of one job from its folder's result.json; without one, a failed run with `error`.
SpeedRun speed_run_of_job(const SweepJob& job, double speed, const std::string& error);

// Runs the jobs of the plan not finished yet, o.jobs at a time; on_run gets each run this
// call finishes (in completion order) with the sweep's progress. Then summarises every job
// from its folder, so a resumed study gives what one uninterrupted run gives. `summary`
// receives the counts (jobs, already done, run, failed).
SpeedStudyResult run_speed_study(
    const SpeedStudyPlan& plan, const SpeedStudyOptions& o,
    const std::function<void(const SpeedRun&, const SweepProgress&)>& on_run = {},
    SweepRunSummary* summary = nullptr);

// The summary of given runs (also used to re-summarise kept runs).
SpeedStudyResult summarise_speed_runs(std::vector<SpeedRun> runs, const SpeedStudyOptions& o);

}  // namespace repose
