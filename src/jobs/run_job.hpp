// One lifting-cylinder test as a job: the scenario as given (text, source, overrides), run
// with progress and a stop token, optionally into its folder (result.json, profile.csv,
// final.csv, the silhouettes, ParaView files), written into a staging folder that is renamed
// into place at the end, so that a failed or stopped run never leaves a half-written result.
// With a checkpoint interval the staging folder also holds the run's last checkpoint, and
// resume_run_job continues it there to the same last bit. `repose run` and the Python
// module's run() are this call.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/scenario_toml.hpp"
#include "jobs/progress.hpp"
#include "pile/protocol.hpp"
#include "pile/stop_token.hpp"

namespace repose {

// What a run is about to do, for the caller's first line.
struct RunStart {
  std::string scenario_name;
  std::string folder;                      // where the results go ("" when none are written)
  std::string staging;                     // where they are written meanwhile
  std::optional<double> checkpoint_every;  // wall seconds
  std::optional<CheckpointPlace> resumed_from;
  std::string checkpoint_file;  // of a resumed run
};

struct RunSpec {
  ScenarioSource scenario;             // its TOML text and its name in messages
  std::vector<std::string> overrides;  // "dotted.key=value", applied in order
  // The run's folder. Unset: with default_folder runs/<name>-<time>, else nothing is written.
  std::optional<std::string> out;
  bool default_folder = false;
  int threads = 1;
  std::optional<double> checkpoint_every;  // wall seconds; needs a folder
  ProgressCallback progress;               // job "run", every progress_interval simulated s
  double progress_interval = 0.25;
  std::function<void(const RunStart&)> on_start;
  const StopToken* stop = nullptr;
};

// `repose run --resume DIR`: continues the run that was given `out` from its last checkpoint.
struct ResumeSpec {
  std::string out;
  // Given again (a preset or a .toml, as the user named it): checked to be the checkpoint's
  // scenario (with its overrides).
  std::optional<std::string> scenario;
  std::vector<std::string> overrides;
  std::optional<double> checkpoint_every;  // a new interval; unset: the checkpoint's
  int threads = 1;
  ProgressCallback progress;
  double progress_interval = 0.25;
  std::function<void(const RunStart&)> on_start;
  const StopToken* stop = nullptr;
};

struct RunJobResult {
  PileResult pile;
  nlohmann::json result;              // result.json, whether written or not
  std::vector<std::string> warnings;  // the run's and the image measurement's
  std::string folder;                 // "" when nothing was written
};

// Throws InputError for bad input (nothing created), SimulationError for a run that blows
// up and Interrupted on a stop (saying what was kept).
RunJobResult run_job(const RunSpec& spec);
RunJobResult resume_run_job(const ResumeSpec& spec);

// The checkpoint file a run keeps in its staging folder.
constexpr const char* kRunCheckpointName = "checkpoint.bin";

}  // namespace repose
