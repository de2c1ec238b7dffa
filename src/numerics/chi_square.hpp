// The 95 % quantile of the chi-square distribution, for joint tests of several independent
// normal deviations (the conditions of a calibration).
#pragma once

namespace repose {

// x such that P(X <= x) = 0.95 for `dof` degrees of freedom (>= 1): a table of four decimals
// up to 30, the Wilson-Hilferty cube above (relative error below 2e-4 there). NaN for dof < 1.
double chi_square_95(int dof);

}  // namespace repose
