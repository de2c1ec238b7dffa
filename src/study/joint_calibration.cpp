// A calibration from several lab conditions (see joint_calibration.hpp).
#include "study/joint_calibration.hpp"

#include <algorithm>

namespace repose {

JointAnalysis analyse_conditions(const std::vector<ConditionRuns>& conditions,
                                 const FrictionBox& box, bool rule_a) {
  JointAnalysis a;
  std::vector<ConditionSurface> surfaces;
  for (const ConditionRuns& c : conditions)
    a.conditions.push_back(analyse_calibration(c.data, box, c.target, std::nullopt, rule_a));
  for (std::size_t k = 0; k < conditions.size(); ++k)
    surfaces.push_back({conditions[k].name, &a.conditions[k].surface, conditions[k].target});
  a.region = joint_region(surfaces);
  // The candidates' grid is every second point of the surfaces' (kSurfaceGrid = 2 x 20 + 1).
  static_assert(kSurfaceGrid == 2 * (kCandidateGrid - 1) + 1);
  const double limit = joint_limit(static_cast<int>(conditions.size()));
  const SurfaceGrid& grid = a.conditions.front().surface;
  for (int i = 0; i < kCandidateGrid; ++i)
    for (int j = 0; j < kCandidateGrid; ++j) {
      JointCandidate c;
      c.mu_s = grid.mu_s[2 * i];
      c.mu_r = grid.mu_r[2 * j];
      c.probability = 1;
      for (std::size_t k = 0; k < conditions.size(); ++k) {
        const GaussianProcessPrediction& p = a.conditions[k].surface(2 * i, 2 * j);
        const double d = beyond_tolerance(p, conditions[k].target);
        c.angle.push_back(p);
        c.statistic += d * d;
        c.probability *= probability_within(p, conditions[k].target);
      }
      if (c.statistic > limit) continue;
      if (rule_a) c.rule_a = c.mu_s > c.mu_r;
      a.candidates.push_back(c);
    }
  std::stable_sort(a.candidates.begin(), a.candidates.end(),
                   [](const JointCandidate& x, const JointCandidate& y) {
                     if (x.probability != y.probability) return x.probability > y.probability;
                     return x.statistic < y.statistic;
                   });
  for (std::size_t k = 0; k < a.candidates.size(); ++k)
    if (a.candidates[k].passes()) {
      a.chosen = static_cast<int>(k);
      break;
    }
  return a;
}

}  // namespace repose
