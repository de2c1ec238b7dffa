// Replicates as a job: one scenario with seeds seed ... seed + n - 1 as one-thread runs,
// `jobs` at a time, each replicate's files under DIR/replicates/<seed>/ and DIR/result.json
// with the angle's statistics over them, the folder written whole or not at all. `repose run
// --replicates N` and the Python module's replicates() are this call.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "jobs/progress.hpp"
#include "pile/scenario.hpp"
#include "pile/stop_token.hpp"
#include "study/replicates.hpp"

namespace repose {

struct ReplicatesSpec {
  Scenario scenario;
  int count = 10;
  int jobs = 0;  // runs at a time (0: one per core)
  // The folder. Unset: with default_folder runs/<name>-<time>, else nothing is written.
  std::optional<std::string> out;
  bool default_folder = false;
  ProgressCallback progress;  // job "replicates", once per finished replicate
  std::function<void(const std::string& folder)> on_start;
  const StopToken* stop = nullptr;
};

struct ReplicatesJobResult {
  ReplicatesResult statistics;
  nlohmann::json result;             // DIR/result.json, whether written or not
  std::vector<RunOutcome> outcomes;  // in seed order, every run's PileResult
  int failed = 0;
  std::string folder;  // "" when nothing was written
};

// The folder of a replicate inside the replicates' folder.
std::string replicate_folder(std::uint64_t seed);

// The statistic as result.json holds it.
nlohmann::json angle_statistic_json(const AngleStatistic& a);

// Throws InputError for bad input (nothing created), SimulationError when every replicate
// failed (nothing written) and Interrupted on a stop (nothing kept).
ReplicatesJobResult replicates_job(const ReplicatesSpec& spec);

}  // namespace repose
