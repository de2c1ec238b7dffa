// The response surface (see response_surface.hpp).
#include "study/response_surface.hpp"

#include <cmath>

#include "dem/errors.hpp"

namespace repose {
namespace {

std::vector<PointMean> point_means(const std::vector<Observation>& observations,
                                   std::vector<std::vector<double>>& values) {
  std::vector<PointMean> points;
  for (const Observation& o : observations) {
    std::size_t k = 0;
    while (k < points.size() && !(points[k].mu_s == o.mu_s && points[k].mu_r == o.mu_r)) ++k;
    if (k == points.size()) {
      points.push_back({o.mu_s, o.mu_r, 0, 0});
      values.emplace_back();
    }
    values[k].push_back(o.value);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    double sum = 0;
    for (double v : values[k]) sum += v;
    points[k].n = static_cast<int>(values[k].size());
    points[k].mean = sum / points[k].n;
  }
  return points;
}

// The pooled within-point variance and its degrees of freedom.
std::pair<double, int> pooled_variance(const std::vector<PointMean>& points,
                                       const std::vector<std::vector<double>>& values) {
  double squares = 0;
  int dof = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (double v : values[k]) squares += (v - points[k].mean) * (v - points[k].mean);
    dof += points[k].n - 1;
  }
  return {dof > 0 ? squares / dof : 0.0, dof};
}

}  // namespace

ResponseSurface::ResponseSurface(const std::vector<Observation>& observations,
                                 const FrictionBox& box, const std::string& what,
                                 NoisePrior prior) {
  std::vector<std::vector<double>> values;
  points_ = point_means(observations, values);
  observations_ = static_cast<int>(observations.size());
  if (points_.size() < 4)
    throw InputError(what +
                     ": a response surface needs at least 4 distinct (mu_s, mu_r) points "
                     "with a result, " +
                     std::to_string(points_.size()) + " given");
  const auto [variance, dof] = pooled_variance(points_, values);
  noise_dof_ = dof >= 2 ? dof : 0;
  const int total_dof = noise_dof_ + std::max(prior.dof, 0);
  const double pooled = total_dof > 0 ? (noise_dof_ * (noise_dof_ > 0 ? variance : 0.0) +
                                         std::max(prior.dof, 0) * prior.sd * prior.sd) /
                                            total_dof
                                      : 0.0;
  process_.emplace(make(points_, pooled, total_dof, box));
  seed_sd_ = std::sqrt(total_dof > 0 ? pooled : process_->fit().noise_variance);
}

GaussianProcess ResponseSurface::make(const std::vector<PointMean>& points, double variance,
                                      int dof, const FrictionBox& box) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n), noise(dof > 0 ? n : 0);
  for (Eigen::Index k = 0; k < n; ++k) {
    x(k, 0) = points[k].mu_s;
    x(k, 1) = points[k].mu_r;
    y(k) = points[k].mean;
    if (dof > 0) noise(k) = std::max(variance, 1e-12) / points[k].n;
  }
  return GaussianProcess(x, y, noise, {box.mu_s_low, box.mu_r_low}, {box.mu_s_high, box.mu_r_high});
}

GaussianProcessPrediction ResponseSurface::predict(double mu_s, double mu_r) const {
  return process_->predict(Eigen::Vector2d(mu_s, mu_r));
}

SurfaceGrid evaluate_on_grid(const ResponseSurface& surface, const FrictionBox& box, int n) {
  SurfaceGrid g;
  for (int k = 0; k < n; ++k) {
    g.mu_s.push_back(box.mu_s_low + (box.mu_s_high - box.mu_s_low) * k / (n - 1));
    g.mu_r.push_back(box.mu_r_low + (box.mu_r_high - box.mu_r_low) * k / (n - 1));
  }
  for (double s : g.mu_s)
    for (double r : g.mu_r) g.at.push_back(surface.predict(s, r));
  return g;
}

}  // namespace repose
