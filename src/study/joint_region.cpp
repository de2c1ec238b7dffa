// The joint region of several conditions (see joint_region.hpp).
#include "study/joint_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "numerics/chi_square.hpp"

namespace repose {
namespace {

// A joint region above this share of the smallest single one narrows it too little to tell
// the pairs of a band apart.
constexpr double kLittleShrink = 2.0 / 3.0;

}  // namespace

double beyond_tolerance(const GaussianProcessPrediction& p, const CalibrationTarget& t) {
  const double excess = std::max(0.0, std::abs(p.mean - t.angle) - t.tolerance);
  const double sd = std::sqrt(p.sd * p.sd + t.uncertainty() * t.uncertainty());
  if (sd <= 0) return excess > 0 ? INFINITY : 0.0;
  return excess / sd;
}

double joint_limit(int conditions) {
  return conditions == 1 ? 1.96 * 1.96 : chi_square_95(conditions);
}

double JointRegion::shrink() const {
  if (single.empty()) return NAN;
  const int smallest = *std::min_element(single.begin(), single.end());
  return smallest > 0 ? static_cast<double>(points.size()) / smallest : NAN;
}

JointRegion joint_region(const std::vector<ConditionSurface>& conditions) {
  if (conditions.empty()) throw std::invalid_argument("joint region: no condition");
  const SurfaceGrid& first = *conditions.front().grid;
  for (const ConditionSurface& c : conditions)
    if (c.grid->mu_s != first.mu_s || c.grid->mu_r != first.mu_r)
      throw std::invalid_argument("joint region: condition '" + c.name +
                                  "' has another grid than the first");
  const double limit = joint_limit(static_cast<int>(conditions.size()));
  JointRegion r;
  r.single.assign(conditions.size(), 0);
  r.grid_points = static_cast<int>(first.mu_s.size() * first.mu_r.size());
  for (std::size_t i = 0; i < first.mu_s.size(); ++i)
    for (std::size_t j = 0; j < first.mu_r.size(); ++j) {
      double sum = 0;
      for (std::size_t k = 0; k < conditions.size(); ++k) {
        const double d = beyond_tolerance((*conditions[k].grid)(i, j), conditions[k].target);
        sum += d * d;
        if (consistent_with_target((*conditions[k].grid)(i, j), conditions[k].target))
          ++r.single[k];
      }
      if (sum <= limit) r.points.push_back({first.mu_s[i], first.mu_r[j]});
    }
  return r;
}

std::string joint_region_summary(const JointRegion& region) {
  char line[240];
  const double s = region.shrink();
  if (region.single.size() < 2)
    std::snprintf(line, sizeof line, "one condition: the region holds %zu of %d grid points",
                  region.points.size(), region.grid_points);
  else if (!std::isfinite(s))
    std::snprintf(line, sizeof line,
                  "a condition has no consistent pair on its own: the joint region holds %zu "
                  "grid points",
                  region.points.size());
  else if (s > kLittleShrink)
    std::snprintf(line, sizeof line,
                  "the conditions add little: the joint region holds %zu grid points, %.0f %% of "
                  "the smallest single one (%d); their bands run alongside each other",
                  region.points.size(), 100 * s,
                  *std::min_element(region.single.begin(), region.single.end()));
  else
    std::snprintf(line, sizeof line,
                  "the conditions narrow the region to %zu grid points, %.0f %% of the smallest "
                  "single one (%d)",
                  region.points.size(), 100 * s,
                  *std::min_element(region.single.begin(), region.single.end()));
  return line;
}

}  // namespace repose
