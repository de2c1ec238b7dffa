// A calibration from several lab conditions of one scenario (lift speeds, bases, fills):
// each condition's runs fit its own surface and band (analyse_calibration), the joint region
// is the pairs one joint test of all conditions keeps (joint_region), and the candidates are
// the points of the candidates' grid inside it, ranked by the chance that every condition's
// angle lies within its tolerance.
#pragma once

#include <string>
#include <vector>

#include "study/calibration.hpp"
#include "study/joint_region.hpp"

namespace repose {

struct ConditionRuns {
  std::string name;  // "" for the scenario as given, else its condition ("protocol.lift_speed=0.1")
  CalibrationData data;
  CalibrationTarget target;
};

struct JointCandidate {
  double mu_s = 0, mu_r = 0;
  std::vector<GaussianProcessPrediction> angle;  // per condition
  double probability = 0;  // that every condition's angle lies within its tolerance
  double statistic = 0;    // the joint test's sum of squared distances beyond the tolerances
  std::optional<bool> rule_a;
  bool passes() const { return rule_a.value_or(true); }
};

struct JointAnalysis {
  std::vector<CalibrationAnalysis> conditions;  // each condition alone, in the given order
  JointRegion region;
  std::vector<JointCandidate> candidates;  // best first
  int chosen = -1;                         // the first that passes its rules; -1: none
  const JointCandidate* choice() const { return chosen >= 0 ? &candidates[chosen] : nullptr; }
};

// Throws InputError when a condition's data cannot carry a surface (fewer than 4 points).
JointAnalysis analyse_conditions(const std::vector<ConditionRuns>& conditions,
                                 const FrictionBox& box, bool rule_a = true);

}  // namespace repose
