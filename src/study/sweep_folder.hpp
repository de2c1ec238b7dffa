// A sweep read back from its folder: the definition in sweep.json rebuilt into the scenario the
// sweep ran (its resolved scenario, not what its preset or file name resolves to now), its
// axes, cases and jobs, and the figures of a finished job's result.json. What collecting a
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
  Scenario base;              // the scenario the sweep ran, before the varied keys
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
  std::vector<SweepJob> jobs;
  std::string warning;  // for the user, once: the base was rebuilt from the scenario's name
};

// The base is sweep.json's "resolved_scenario" (sweep_definition_json). A sweep.json without
// one (written before it was recorded) is read with its scenario's name and overrides as they
// resolve now, and `warning` says so. Throws InputError naming `flag` and the folder when it
// holds no sweep.json, one that is not a sweep's definition, a resolved scenario this version
// cannot read, or (without one) a name that does not resolve from the current directory.
SweepFolder load_sweep_folder(const std::string& dir, const std::string& flag);

}  // namespace repose
