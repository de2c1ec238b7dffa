// Gaussian-process regression (see gaussian_process.hpp). The hyperparameters come from a
// log-spaced grid of the marginal likelihood refined twice around its best point: a few
// thousand Cholesky factorisations of at most a few hundred rows, deterministic and free of
// the local optima a gradient search can stop in.
#include "numerics/gaussian_process.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace repose {
namespace {

constexpr double kMinLength = 0.15, kMaxLength = 5.0;  // in box widths

double matern52(double r) {
  const double s = std::sqrt(5.0) * r;
  return (1 + s + s * s / 3) * std::exp(-s);
}

struct Hyper {
  std::vector<double> log_length;
  double log_signal = 0, log_noise = 0;
};

// -0.5 r^T K^-1 r - sum log L_ii - n/2 log 2 pi, or -inf when K is not positive definite.
double log_likelihood(const Eigen::MatrixXd& u, const Eigen::VectorXd& r,
                      const Eigen::VectorXd& noise, const Hyper& h, bool estimate_noise) {
  const Eigen::Index n = u.rows();
  const double signal = std::exp(h.log_signal);
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      double d2 = 0;
      for (Eigen::Index c = 0; c < u.cols(); ++c) {
        const double d = (u(i, c) - u(j, c)) / std::exp(h.log_length[c]);
        d2 += d * d;
      }
      k(i, j) = k(j, i) = signal * matern52(std::sqrt(d2));
    }
  for (Eigen::Index i = 0; i < n; ++i)
    k(i, i) += (estimate_noise ? std::exp(h.log_noise) : noise(i)) + 1e-10 * signal;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  const Eigen::VectorXd alpha = llt.solve(r);
  double log_det = 0;
  for (Eigen::Index i = 0; i < n; ++i) log_det += std::log(llt.matrixL()(i, i));
  return -0.5 * r.dot(alpha) - log_det -
         0.5 * static_cast<double>(n) * std::log(2 * std::numbers::pi);
}

// Every combination of the values per parameter; returns the best and its likelihood.
std::pair<Hyper, double> grid_search(const std::vector<std::vector<double>>& values,
                                     const Eigen::MatrixXd& u, const Eigen::VectorXd& r,
                                     const Eigen::VectorXd& noise, bool estimate_noise) {
  const std::size_t d = static_cast<std::size_t>(u.cols());
  std::vector<std::size_t> at(values.size(), 0);
  Hyper best;
  double best_ll = -std::numeric_limits<double>::infinity();
  while (true) {
    Hyper h;
    for (std::size_t c = 0; c < d; ++c) h.log_length.push_back(values[c][at[c]]);
    h.log_signal = values[d][at[d]];
    if (estimate_noise) h.log_noise = values[d + 1][at[d + 1]];
    const double ll = log_likelihood(u, r, noise, h, estimate_noise);
    if (ll > best_ll) best_ll = ll, best = h;
    std::size_t p = 0;
    while (p < at.size() && ++at[p] == values[p].size()) at[p++] = 0;
    if (p == at.size()) break;
  }
  return {best, best_ll};
}

std::vector<double> spaced(double low, double high, int count) {
  std::vector<double> v;
  for (int k = 0; k < count; ++k) v.push_back(low + (high - low) * k / (count - 1));
  return v;
}

}  // namespace

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                 const Eigen::VectorXd& noise_variance, std::vector<double> box_low,
                                 std::vector<double> box_high) {
  const Eigen::Index n = x.rows(), d = x.cols();
  if (d < 1 || d > 3) throw std::invalid_argument("gaussian process: 1 to 3 dimensions");
  if (y.size() != n || (noise_variance.size() != 0 && noise_variance.size() != n))
    throw std::invalid_argument("gaussian process: sizes of x, y and noise differ");
  if (n < d + 2) throw std::invalid_argument("gaussian process: too few observations");
  if (box_low.size() != static_cast<std::size_t>(d) || box_high.size() != box_low.size())
    throw std::invalid_argument("gaussian process: the box has another dimension");
  for (Eigen::Index c = 0; c < d; ++c)
    if (!(box_high[c] > box_low[c])) throw std::invalid_argument("gaussian process: empty box");
  for (Eigen::Index i = 0; i < noise_variance.size(); ++i)
    if (!(noise_variance(i) >= 0)) throw std::invalid_argument("gaussian process: noise < 0");
  fit_.box_low = std::move(box_low);
  fit_.box_high = std::move(box_high);
  fit_.noise_estimated = noise_variance.size() == 0;
  x_ = unit(x);

  // The linear trend by least squares; the process models what it leaves.
  Eigen::MatrixXd design(n, d + 1);
  design.col(0).setOnes();
  design.rightCols(d) = x_;
  trend_ = design.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd r = y - design * trend_;

  double scale = r.squaredNorm() / static_cast<double>(n);
  if (!fit_.noise_estimated) scale = std::max(scale, noise_variance.mean());
  scale = std::max(scale, 1e-12 * (1 + y.squaredNorm() / static_cast<double>(n)));
  const double log_scale = std::log(scale);

  std::vector<std::vector<double>> values;
  for (Eigen::Index c = 0; c < d; ++c)
    values.push_back(spaced(std::log(kMinLength), std::log(kMaxLength), 9));
  values.push_back(spaced(log_scale - std::log(100.0), log_scale + std::log(100.0), 9));
  if (fit_.noise_estimated) values.push_back(spaced(log_scale - std::log(1e4), log_scale, 7));
  auto [best, ll] = grid_search(values, x_, r, noise_variance, fit_.noise_estimated);
  // Twice: five values per parameter across one step of the previous grid around the best.
  for (int round = 0; round < 2; ++round) {
    std::vector<double> centre = best.log_length;
    centre.push_back(best.log_signal);
    if (fit_.noise_estimated) centre.push_back(best.log_noise);
    for (std::size_t p = 0; p < values.size(); ++p) {
      const double step = values[p][1] - values[p][0];
      double low = centre[p] - step, high = centre[p] + step;
      if (p < static_cast<std::size_t>(d)) {
        low = std::max(low, std::log(kMinLength));
        high = std::min(high, std::log(kMaxLength));
      }
      values[p] = spaced(low, high, 5);
    }
    std::tie(best, ll) = grid_search(values, x_, r, noise_variance, fit_.noise_estimated);
  }
  if (!std::isfinite(ll)) throw std::invalid_argument("gaussian process: no positive definite fit");

  for (double l : best.log_length) fit_.length_scales.push_back(std::exp(l));
  fit_.signal_variance = std::exp(best.log_signal);
  fit_.noise_variance = fit_.noise_estimated ? std::exp(best.log_noise) : 0;
  fit_.log_marginal_likelihood = ll;

  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = kernel(x_.row(i), x_.row(j));
  for (Eigen::Index i = 0; i < n; ++i)
    k(i, i) += (fit_.noise_estimated ? fit_.noise_variance : noise_variance(i)) +
               1e-10 * fit_.signal_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  chol_l_ = llt.matrixL();
  // The trend again by generalised least squares under the fitted covariance (universal
  // kriging), so that its own uncertainty enters every prediction's sd: with few points the
  // slopes are what is least known.
  kinv_design_ = llt.solve(design);
  trend_normal_.compute(design.transpose() * kinv_design_);
  trend_ = trend_normal_.solve(kinv_design_.transpose() * y);
  alpha_ = llt.solve(y - design * trend_);
}

Eigen::MatrixXd GaussianProcess::unit(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd u(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    u.col(c) = (x.col(c).array() - fit_.box_low[c]) / (fit_.box_high[c] - fit_.box_low[c]);
  return u;
}

double GaussianProcess::kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  double d2 = 0;
  for (Eigen::Index c = 0; c < a.size(); ++c) {
    const double d = (a(c) - b(c)) / fit_.length_scales[c];
    d2 += d * d;
  }
  return fit_.signal_variance * matern52(std::sqrt(d2));
}

GaussianProcessPrediction GaussianProcess::predict(const Eigen::VectorXd& x) const {
  if (x.size() != x_.cols()) throw std::invalid_argument("gaussian process: point dimension");
  const Eigen::VectorXd u = unit(x.transpose()).row(0).transpose();
  Eigen::VectorXd k(x_.rows());
  for (Eigen::Index i = 0; i < x_.rows(); ++i) k(i) = kernel(u, x_.row(i).transpose());
  const Eigen::VectorXd v = chol_l_.triangularView<Eigen::Lower>().solve(k);
  GaussianProcessPrediction p;
  p.mean = trend_(0) + trend_.tail(u.size()).dot(u) + k.dot(alpha_);
  Eigen::VectorXd h(u.size() + 1);
  h(0) = 1;
  h.tail(u.size()) = u;
  const Eigen::VectorXd trend_residual = h - kinv_design_.transpose() * k;
  p.sd = std::sqrt(std::max(0.0, fit_.signal_variance - v.squaredNorm() +
                                     trend_residual.dot(trend_normal_.solve(trend_residual))));
  return p;
}

}  // namespace repose
