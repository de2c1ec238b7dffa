// Calibrating one group or several at once: each group's varied pair from its sweep's runs or
// by the adaptive design, then the study's rule (b) between each material's
// particle-particle and particle-steel groups (which may move a choice along its band), then
// the verification of every choice with fresh replicates, and the calibration.json of each
// and of all. What `repose calibrate` and `repose study` run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/calibration_json.hpp"
#include "study/calibration_runs.hpp"
#include "study/sweep_folder.hpp"

namespace repose {

struct GroupCalibrationRequest {
  Scenario base;
  CalibrationSettings settings;
  CalibrationRecord record;          // group, scenario, target source (mode and source set here)
  std::string dir;                   // the group's folder: cases/, verification/, its files
  std::optional<SweepFolder> sweep;  // calibrate from it; else the adaptive design
};

struct GroupCalibration {
  GroupCalibrationRequest request;
  CalibrationOutcome outcome;
  std::optional<bool> rule_b;  // checked when the group's partner was calibrated too
  std::string rule_b_partner;
  nlohmann::json json;  // its calibration.json
};

// The pairs rule (b) compares, among the study's groups: pile material, particle-particle
// group, particle-steel group.
struct RuleBPair {
  const char* material;
  const char* particle;
  const char* steel;
};
const std::vector<RuleBPair>& rule_b_pairs();

std::vector<GroupCalibration> calibrate_groups(const std::vector<GroupCalibrationRequest>& requests,
                                               const CalibrationProgress& progress);

// {"groups": [each calibration.json], "rule_b": [...], "simulations", "wall_seconds"}.
nlohmann::json groups_json(const std::vector<GroupCalibration>& groups, double wall_seconds);

}  // namespace repose
