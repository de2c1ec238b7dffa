// Gaussian-process regression over a box of a few dimensions: a linear trend plus a Matern
// 5/2 process with one length scale per dimension, each observation with its own noise
// variance (a mean of n replicates carries the pooled seed variance / n). The length scales
// and the process's variance are chosen by the largest marginal likelihood; the noise too
// when the caller has no estimate of it. The response surface of a calibration.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace repose {

struct GaussianProcessFit {
  // Inputs in the box's own units; the box maps them to [0, 1] per dimension.
  std::vector<double> box_low, box_high;
  std::vector<double> length_scales;  // in units of the box's width (0.15 ... 5)
  double signal_variance = 0;         // of the process around the trend
  double noise_variance = 0;          // the estimated one (when estimated), per observation
  double log_marginal_likelihood = 0;
  bool noise_estimated = false;
};

struct GaussianProcessPrediction {
  double mean = 0;
  // Of the latent function (the noise-free surface), not of one more run; it includes the
  // uncertainty of the trend's coefficients.
  double sd = 0;
};

class GaussianProcess {
 public:
  // x: one row per observation (n x d, n >= d + 2), y: the observed values, noise_variance:
  // one per observation (>= 0), or empty to estimate one common variance. Throws
  // std::invalid_argument for mismatched sizes, too few observations or a degenerate box.
  GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                  const Eigen::VectorXd& noise_variance, std::vector<double> box_low,
                  std::vector<double> box_high);

  GaussianProcessPrediction predict(const Eigen::VectorXd& x) const;
  const GaussianProcessFit& fit() const { return fit_; }

 private:
  Eigen::MatrixXd unit(const Eigen::MatrixXd& x) const;  // rows mapped into [0, 1]^d
  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  GaussianProcessFit fit_;
  Eigen::MatrixXd x_;            // unit coordinates
  Eigen::VectorXd trend_;        // intercept, then one slope per dimension (unit coordinates)
  Eigen::MatrixXd kinv_design_;  // K^-1 H, H the trend's design matrix
  Eigen::LDLT<Eigen::MatrixXd> trend_normal_;  // of H^T K^-1 H, the trend's precision
  Eigen::VectorXd alpha_;                      // K^-1 (y - trend)
  Eigen::MatrixXd chol_l_;                     // lower Cholesky factor of K
};

}  // namespace repose
