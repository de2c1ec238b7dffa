// Synthetic calibration runs for the unit tests: an angle function sampled on 6 x 6 points of
// the study's box, with seeded normal noise.
#pragma once

#include <random>

#include "study/calibration.hpp"

namespace repose {

// `reps` runs at each of mu_s 0.1 ... 0.6 by 0.1 and mu_r 0.05 ... 0.55 by 0.1, each f(s, r)
// plus noise of sd noise_sd from a generator seeded with `seed`.
inline CalibrationData sample(double (*f)(double, double), double noise_sd, unsigned seed,
                              int reps) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, noise_sd);
  CalibrationData d;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double s = 0.1 + 0.1 * i, r = 0.05 + 0.1 * j;
      for (int k = 0; k < reps; ++k) d.angle.push_back({s, r, f(s, r) + noise(random)});
    }
  return d;
}

}  // namespace repose
