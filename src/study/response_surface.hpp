// The response surface of a calibration: one quantity (the angle, or the bell's a or c)
// over the box of the varied pair's (mu_s, mu_r), a Gaussian process through the replicates.
// Replicates at the same point are averaged; the noise of a mean is the seed variance pooled
// over every point with replicates, divided by its count (estimated by the process itself
// when no point has two).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "numerics/gaussian_process.hpp"

namespace repose {

struct FrictionBox {
  double mu_s_low = 0.1, mu_s_high = 0.6;
  double mu_r_low = 0.05, mu_r_high = 0.55;
};

struct Observation {
  double mu_s = 0, mu_r = 0;
  double value = 0;  // one replicate's value (finite)
};

// Observations per distinct point, in the order first seen.
struct PointMean {
  double mu_s = 0, mu_r = 0;
  int n = 0;
  double mean = 0;
};

// What is known of the seed-to-seed scatter before the runs: a standard deviation worth `dof`
// degrees of freedom, pooled with the replicates' own. A few replicates alone can agree by
// chance (three runs within 0.03 degrees have been seen where one run scatters by 0.8), and a
// noise near zero makes the surface pass through every mean and claim to know it exactly.
struct NoisePrior {
  double sd = 0;
  int dof = 0;  // 0: none, the replicates alone (or, without any, the process's estimate)
};

class ResponseSurface {
 public:
  // Throws InputError (naming `what`) for fewer than 4 distinct points.
  ResponseSurface(const std::vector<Observation>& observations, const FrictionBox& box,
                  const std::string& what, NoisePrior prior = {});

  GaussianProcessPrediction predict(double mu_s, double mu_r) const;
  const GaussianProcessFit& fit() const { return process_->fit(); }
  const std::vector<PointMean>& points() const { return points_; }
  // The seed-to-seed standard deviation of one run: pooled over points with replicates
  // (`noise_dof` degrees of freedom, the prior's not counted) and the prior, else the
  // process's own estimate (noise_dof 0, no prior).
  double seed_sd() const { return seed_sd_; }
  int noise_dof() const { return noise_dof_; }
  int observations() const { return observations_; }

 private:
  static GaussianProcess make(const std::vector<PointMean>& points, double pooled_variance, int dof,
                              const FrictionBox& box);
  std::vector<PointMean> points_;
  int observations_ = 0, noise_dof_ = 0;
  double seed_sd_ = 0;
  std::optional<GaussianProcess> process_;
};

// The surface on an n x n grid over the box (mu_s-major: index i * n + j is mu_s[i], mu_r[j]).
struct SurfaceGrid {
  std::vector<double> mu_s, mu_r;
  std::vector<GaussianProcessPrediction> at;
  const GaussianProcessPrediction& operator()(std::size_t i, std::size_t j) const {
    return at[i * mu_r.size() + j];
  }
};

SurfaceGrid evaluate_on_grid(const ResponseSurface& surface, const FrictionBox& box, int n);

}  // namespace repose
