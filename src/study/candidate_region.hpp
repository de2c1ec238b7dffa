// Which (mu_s, mu_r) reproduce a lab angle: the target with its own uncertainty and a
// tolerance, the probability that a pair's angle lies within the tolerance, the region of
// pairs consistent with the target at 95 %, and the iso-angle curve.
#pragma once

#include <cmath>
#include <vector>

#include "numerics/gaussian_process.hpp"
#include "study/response_surface.hpp"

namespace repose {

struct CalibrationTarget {
  double angle = 0;      // degrees, the lab's mean
  double sd = 0;         // degrees, the standard deviation over the lab's repeats
  int repeats = 10;      // how many repeats the mean is of
  double tolerance = 1;  // degrees
  // The standard uncertainty of the lab's mean, sd / sqrt(repeats).
  double uncertainty() const;
};

// P(|f - T| <= tolerance) for the surface's f ~ N(mean, sd^2) and the lab's T ~ N(angle,
// uncertainty^2).
double probability_within(const GaussianProcessPrediction& p, const CalibrationTarget& t);

// The chance that a verification of n fresh runs at a point passes: its mean (the surface's
// prediction there, give or take the surface's sd and the noise of n runs of sd seed_sd)
// must lie so near the target that its 95 % interval, t seed_sd / sqrt(n) each side, fits
// within the tolerance. 0 when that interval alone is wider than the tolerance.
double verification_pass_probability(const GaussianProcessPrediction& p, double seed_sd, int n,
                                     const CalibrationTarget& t);

// The fresh runs a verification needs so that a pair whose true angle is the target passes
// with a chance of 90 %: the room its 95 % interval leaves inside the tolerance, tolerance -
// t seed_sd / sqrt(n), holds 1.645 standard errors of the mean. At least `minimum` (the
// user's replicates; enough for the study's seed scatter of about 0.8 degrees), at most
// `maximum`.
int replicates_to_pass(double seed_sd, double tolerance, int minimum, int maximum);

// A pair is a candidate when the 95 % interval of f - T, (mean - angle) -+ 1.96 sqrt(sd^2 +
// uncertainty^2), meets [-tolerance, tolerance]: it cannot be ruled out that the pair
// reproduces the lab within the tolerance. The region widens as either uncertainty grows.
bool consistent_with_target(const GaussianProcessPrediction& p, const CalibrationTarget& t);

struct FrictionPoint {
  double mu_s = 0, mu_r = 0;
};

// Two pairs equal but for rounding (a point of the candidates' grid and of the design's).
inline bool same_pair(double mu_s_a, double mu_r_a, double mu_s_b, double mu_r_b) {
  return std::abs(mu_s_a - mu_s_b) < 1e-9 && std::abs(mu_r_a - mu_r_b) < 1e-9;
}

// Where the surface's mean crosses `level`, interpolated linearly along every line of the
// grid (both directions): the points of the iso-angle curve, in grid order.
std::vector<FrictionPoint> iso_curve(const SurfaceGrid& grid, double level);

}  // namespace repose
