// A sweep read back from its folder: the definition in sweep.json rebuilt into the scenario,
// its axes, cases and jobs, and the figures of a finished job's result.json. What collecting a
// sweep's shards and calibrating from a sweep start from.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/sweep_definition.hpp"
#include "study/sweep_runner.hpp"

namespace repose {

struct SweepFolder {
  std::string dir;
  nlohmann::json definition;  // sweep.json
  Scenario base;
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
  std::vector<SweepJob> jobs;
};

// Throws InputError naming `flag` and the folder when it holds no sweep.json or one that is
// not a sweep's definition.
SweepFolder load_sweep_folder(const std::string& dir, const std::string& flag);

// A finished job's figures (NaN where absent); finished is false without a result.json.
struct SweepJobFigures {
  bool finished = false;
  double angle = NAN;                 // degrees, the headline
  double image_angle = NAN;           // degrees, the silhouettes'
  double bell_a = NAN, bell_c = NAN;  // mm, the bell averaged over the views
};

SweepJobFigures read_sweep_job(const SweepJob& job);

}  // namespace repose
