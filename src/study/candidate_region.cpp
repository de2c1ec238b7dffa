// The target and the candidate region (see candidate_region.hpp).
#include "study/candidate_region.hpp"

#include <algorithm>
#include <cmath>

#include "numerics/student_t.hpp"

namespace repose {
namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double total_sd(const GaussianProcessPrediction& p, const CalibrationTarget& t) {
  return std::sqrt(p.sd * p.sd + t.uncertainty() * t.uncertainty());
}

}  // namespace

double CalibrationTarget::uncertainty() const {
  return repeats > 0 ? sd / std::sqrt(static_cast<double>(repeats)) : sd;
}

double probability_within(const GaussianProcessPrediction& p, const CalibrationTarget& t) {
  const double offset = p.mean - t.angle, sd = total_sd(p, t);
  if (sd <= 0) return std::abs(offset) <= t.tolerance ? 1.0 : 0.0;
  return normal_cdf((t.tolerance - offset) / sd) - normal_cdf((-t.tolerance - offset) / sd);
}

double verification_pass_probability(const GaussianProcessPrediction& p, double seed_sd, int n,
                                     const CalibrationTarget& t) {
  if (n < 2 || !(seed_sd >= 0)) return 0;
  const double room = t.tolerance - student_t_95(n - 1) * seed_sd / std::sqrt(n);
  if (room <= 0) return 0;
  const double offset = p.mean - t.angle;
  const double sd = std::sqrt(p.sd * p.sd + seed_sd * seed_sd / n);
  if (sd <= 0) return std::abs(offset) < room ? 1.0 : 0.0;
  return normal_cdf((room - offset) / sd) - normal_cdf((-room - offset) / sd);
}

int replicates_to_pass(double seed_sd, double tolerance, int minimum, int maximum) {
  constexpr double kNinetyPercentTwoSided = 1.6449;
  if (!(seed_sd >= 0)) return minimum;
  int n = std::max(minimum, 2);
  for (; n < maximum; ++n) {
    const double se = seed_sd / std::sqrt(n);
    if (tolerance - student_t_95(n - 1) * se >= kNinetyPercentTwoSided * se) break;
  }
  return std::max(n, minimum);
}

bool consistent_with_target(const GaussianProcessPrediction& p, const CalibrationTarget& t) {
  return std::abs(p.mean - t.angle) <= t.tolerance + 1.96 * total_sd(p, t);
}

std::vector<FrictionPoint> iso_curve(const SurfaceGrid& g, double level) {
  std::vector<FrictionPoint> points;
  auto crossing = [&](double a, double b) { return (level - a) / (b - a); };
  for (std::size_t i = 0; i < g.mu_s.size(); ++i)
    for (std::size_t j = 0; j < g.mu_r.size(); ++j) {
      const double here = g(i, j).mean;
      if (j + 1 < g.mu_r.size()) {
        const double up = g(i, j + 1).mean;
        if ((here - level) * (up - level) < 0)
          points.push_back(
              {g.mu_s[i], g.mu_r[j] + crossing(here, up) * (g.mu_r[j + 1] - g.mu_r[j])});
      }
      if (i + 1 < g.mu_s.size()) {
        const double right = g(i + 1, j).mean;
        if ((here - level) * (right - level) < 0)
          points.push_back(
              {g.mu_s[i] + crossing(here, right) * (g.mu_s[i + 1] - g.mu_s[i]), g.mu_r[j]});
      }
    }
  return points;
}

}  // namespace repose
