// Least-squares fit of the Gaussian bell h(x) = a exp(-(x - b)^2 / (2 c^2)) (+ d) to a
// contour, by Levenberg-Marquardt on Eigen dense types, with standard errors from the
// covariance s^2 (J^T J)^-1 at the optimum (s^2 = residual sum of squares / (n - p)).
#pragma once

#include <vector>

namespace repose {

struct BellFit {
  double a = 0, b = 0, c = 0, d = 0;              // same unit as the data (mm); c > 0
  double se_a = 0, se_b = 0, se_c = 0, se_d = 0;  // standard errors (0 for d when not fitted)
  double rms = 0;                                 // root mean square residual
  bool with_offset = false;                       // d was fitted (else d = 0)
  int iterations = 0;
  bool converged = false;
};

double bell_height(const BellFit& f, double x);

// Throws InputError when there are fewer points than parameters + 2, or no positive height.
BellFit fit_bell(const std::vector<double>& x, const std::vector<double>& h, bool with_offset);

}  // namespace repose
