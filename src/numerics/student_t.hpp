// The two-sided 95 % quantile of Student's t distribution, for confidence intervals of a mean
// over a few replicates.
#pragma once

namespace repose {

// t such that P(|T| <= t) = 0.95 for `dof` degrees of freedom (>= 1): exact to six digits up
// to 30, from the Cornish-Fisher expansion above (error below 1e-5). NaN for dof < 1.
double student_t_95(int dof);

}  // namespace repose
