// One consistent set of pairs for several groups: every group's pile, run with every other
// group's pair at its calibrated value, reproduces its lab angle.
//
// The first pass is the group-by-group calibration (each group with the other pairs at its
// scenario's values, from its sweep or adaptively, rule (b) between groups, each choice
// verified): the study's way, the answer the set is compared with, and the surfaces the later
// passes start from. It fixes the pile materials' own pairs, on which the other groups' angles
// depend strongly (their pile); the pile groups depend on the steel pairs only weakly (the
// cylinder wall). So each later pass goes through the groups that depend on the pile pairs
// first (fewest touched pairs first) and the pile groups last, and runs each group whose
// other pairs moved since its verification again with the set: the verification of its
// choice, and when that misses, the choice again on the group's surface shifted by the miss
// (the other pairs move a group's angle over its whole box far more than they bend it) with a
// short adaptive design from there, verified; a steel group prefers the candidates below its
// material's particle pair (rule (b) while choosing). Rule (b) is recorded after every pass
// and moves no choice: a move would undo the verifications of both groups. The iteration
// stops when every group's verification under the set holds, when no pair moved in a pass, or
// after the last pass; a group last verified under other values than the final set's is then
// verified once more, so every reported verification is of the set.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/group_calibration.hpp"

namespace repose {

inline constexpr int kDefaultConsistentPasses = 4;

struct ConsistentSettings {
  int max_passes = kDefaultConsistentPasses;  // the group-by-group pass included, >= 2
  // Runs a group's new choice may use in one pass beyond the verification that missed
  // (0: two verifications and two design batches).
  int correction_budget = 0;
};

// A pair of materials, in sorted order: pellet-steel and steel-pellet are one pair.
using MaterialPair = std::pair<std::string, std::string>;

struct SetEntry {
  std::string group;   // the group that calibrates it
  std::string prefix;  // its key prefix in that group, "pairs.pellet-steel"
  double mu_s = 0, mu_r = 0;
};
using PairSet = std::map<MaterialPair, SetEntry>;

// What one pass did to one group.
struct ConsistentStep {
  int pass = 0;
  std::string group;
  // "calibrated" (the first pass), "verified" (again, under the set, and it holds), "chose
  // again" (it missed), "final check" (verified under the final set). A
  // group whose verification under the set holds has no step in a pass.
  std::string action;
  double mu_s = 0, mu_r = 0;            // its choice after the step
  std::optional<AngleStatistic> angle;  // the step's verification
  bool within_tolerance = false;
  double shift = 0;  // degrees the verification moved the surface by ("chose again")
  int simulations = 0;
  std::map<std::string, std::pair<double, double>> under;  // the other pairs it ran with
};

struct ConsistentCalibration {
  std::vector<GroupCalibration> groups;          // the final state, in the requests' order
  std::vector<GroupCalibration> group_by_group;  // after the first pass
  PairSet set;
  std::vector<ConsistentStep> steps;
  int passes = 0;
  std::string stopped;  // why the iteration stopped
  bool all_within = false;
  int simulations = 0;
};

// The pairs of materials present in a scenario's test (sample, base and container).
std::vector<MaterialPair> pairs_in_test(const Scenario& s);

// The scenario with every pair of the set it has (both materials in its test) at the set's
// values, except `own` (the pair it calibrates).
Scenario with_pair_set(const Scenario& s, const PairSet& set, const MaterialPair& own);

// The groups' order of dependence: the pile material's own pair first, then by how many of the
// other groups' pairs the group's test touches (fewest first); otherwise as given.
std::vector<std::size_t> dependence_order(const std::vector<GroupCalibrationRequest>& requests);

// The order of a later pass: the dependence order with the pile materials' own pairs last.
std::vector<std::size_t> later_pass_order(const std::vector<GroupCalibrationRequest>& requests);

// Needs two requests or more; each group's runs under a set of its other pairs go into its
// dir/set-<digest of their values>/ (verification/ and cases/), the final check's too.
ConsistentCalibration calibrate_consistently(const std::vector<GroupCalibrationRequest>& requests,
                                             const ConsistentSettings& settings,
                                             const CalibrationProgress& progress);

// {"passes", "stopped", "all_within", "set": [...], "steps": [...], "simulations"}.
nlohmann::json consistent_json(const ConsistentCalibration& c);

// The set as TOML: the materials and pairs of every group's scenario, the calibrated pairs at
// the set's values, to paste into a scenario or to read as one.
std::string pair_set_toml(const ConsistentCalibration& c);

}  // namespace repose
