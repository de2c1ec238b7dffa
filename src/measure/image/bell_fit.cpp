// A small hand-written Levenberg-Marquardt (Marquardt's diagonal scaling) for 3 or 4
// parameters: the problem is tiny and smooth, so the textbook loop is all it needs.
#include "measure/image/bell_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "dem/errors.hpp"

namespace repose {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// Residuals r = model - h and the Jacobian of the model at p = (a, b, c[, d]).
double evaluate(const std::vector<double>& x, const std::vector<double>& h, const Vec& p, Vec* r,
                Mat* J) {
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  const double a = p[0], b = p[1], c = p[2], d = p.size() > 3 ? p[3] : 0.0;
  double ss = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = x[i] - b, e = std::exp(-u * u / (2 * c * c));
    const double ri = a * e + d - h[i];
    ss += ri * ri;
    if (r) (*r)[i] = ri;
    if (J) {
      (*J)(i, 0) = e;
      (*J)(i, 1) = a * e * u / (c * c);
      (*J)(i, 2) = a * e * u * u / (c * c * c);
      if (p.size() > 3) (*J)(i, 3) = 1.0;
    }
  }
  return ss;
}

}  // namespace

double bell_height(const BellFit& f, double x) {
  const double u = x - f.b;
  return f.a * std::exp(-u * u / (2 * f.c * f.c)) + f.d;
}

BellFit fit_bell(const std::vector<double>& x, const std::vector<double>& h, bool with_offset) {
  const int np = with_offset ? 4 : 3;
  if (x.size() != h.size() || x.size() < static_cast<std::size_t>(np + 2))
    throw InputError("bell fit: " + std::to_string(x.size()) + " contour points, need at least " +
                     std::to_string(np + 2));
  // Start from the moments of the contour: height-weighted mean and spread.
  double w = 0, wx = 0, hmax = 0, hmin = h[0];
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double hi = std::max(0.0, h[i]);
    w += hi;
    wx += hi * x[i];
    hmax = std::max(hmax, h[i]);
    hmin = std::min(hmin, h[i]);
  }
  if (!(w > 0)) throw InputError("bell fit: the contour has no positive height");
  const double b0 = wx / w;
  double wxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) wxx += std::max(0.0, h[i]) * (x[i] - b0) * (x[i] - b0);
  const double d0 = with_offset ? std::min(0.0, hmin) : 0.0;
  Vec p(np);
  p[0] = hmax - d0;
  p[1] = b0;
  p[2] = std::max(std::sqrt(wxx / w), 1e-6 * (std::abs(b0) + 1.0));
  if (with_offset) p[3] = d0;

  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  Vec r(n);
  Mat J(n, np);
  double ss = evaluate(x, h, p, &r, &J);
  double lambda = 1e-3;
  BellFit f;
  for (f.iterations = 0; f.iterations < 200; ++f.iterations) {
    const Mat A = J.transpose() * J;
    const Vec g = J.transpose() * r;
    Mat Ad = A;
    Ad.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
    const Vec step = Ad.ldlt().solve(-g);
    Vec trial = p + step;
    trial[2] = std::abs(trial[2]);  // c enters squared; keep the reported width positive
    const double ss_trial = evaluate(x, h, trial, nullptr, nullptr);
    if (std::isfinite(ss_trial) && ss_trial < ss) {
      const double gain = ss - ss_trial;
      p = trial;
      ss = evaluate(x, h, p, &r, &J);
      lambda = std::max(lambda / 3.0, 1e-12);
      if (gain <= 1e-14 * (ss + 1e-300) || step.norm() <= 1e-12 * (p.norm() + 1e-12)) {
        f.converged = true;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e12) {  // no step lowers the residual: we are at the minimum
        f.converged = true;
        break;
      }
    }
  }
  f.a = p[0];
  f.b = p[1];
  f.c = std::abs(p[2]);
  f.d = with_offset ? p[3] : 0.0;
  f.with_offset = with_offset;
  f.rms = std::sqrt(ss / static_cast<double>(n));
  const double s2 = n > np ? ss / static_cast<double>(n - np) : 0.0;
  const Mat A = J.transpose() * J;
  const Mat cov = A.ldlt().solve(Mat::Identity(np, np)) * s2;
  f.se_a = std::sqrt(std::max(0.0, cov(0, 0)));
  f.se_b = std::sqrt(std::max(0.0, cov(1, 1)));
  f.se_c = std::sqrt(std::max(0.0, cov(2, 2)));
  if (with_offset) f.se_d = std::sqrt(std::max(0.0, cov(3, 3)));
  return f;
}

}  // namespace repose
