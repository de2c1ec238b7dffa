// The pairs consistent with several lab conditions at once. Each condition (the same scenario
// at another lift speed, on another base, ...) has its own response surface of the angle and
// its own target; a pair belongs to the joint region when one joint test of all conditions
// keeps it at 95 %, not a chain of separate tests.
//
// For condition k with the surface's m_k and sd s_k at the pair and the target T_k (its
// uncertainty u_k, tolerance tau_k), d_k = max(0, |m_k - T_k| - tau_k) / sqrt(s_k^2 + u_k^2)
// is how far the predicted angle lies beyond the tolerance band, in its own standard
// deviations. The pair is kept when sum_k d_k^2 <= chi^2(0.95, K) (joint_limit). With one
// condition that is d <= 1.96: the single region (consistent_with_target). The joint test may
// keep a pair that one condition alone rules out, so the joint region need not lie inside
// every single one.
#pragma once

#include <string>
#include <vector>

#include "study/candidate_region.hpp"

namespace repose {

struct ConditionSurface {
  std::string name;          // "protocol.lift_speed=0.1", or "" for the base scenario
  const SurfaceGrid* grid;   // every condition's on the same grid
  CalibrationTarget target;  // its lab angle
};

// The joint test's bound on sum_k d_k^2 for `conditions` conditions: chi^2(0.95, K), and for
// one exactly 1.96^2, the single region's.
double joint_limit(int conditions);

// d_k of one condition at one surface point.
double beyond_tolerance(const GaussianProcessPrediction& p, const CalibrationTarget& t);

struct JointRegion {
  std::vector<FrictionPoint> points;  // the joint region's grid points
  std::vector<int> single;            // each condition's own region, in grid points
  int grid_points = 0;
  // The joint region's size over the smallest single region's (1: the conditions add nothing).
  double shrink() const;
};

// Throws std::invalid_argument when the conditions are none or their grids differ.
JointRegion joint_region(const std::vector<ConditionSurface>& conditions);

// What the conditions add, in one sentence: how far the joint region narrows the smallest
// single one, or that it does not (a ratio above two thirds: their bands run alongside).
std::string joint_region_summary(const JointRegion& region);

}  // namespace repose
