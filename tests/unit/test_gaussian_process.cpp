// The Gaussian process of the response surface on functions it must recover: through exact
// data it interpolates, through noisy replicates it averages the noise out, and its sd says
// honestly how far off it may be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "numerics/gaussian_process.hpp"
#include "study/response_surface.hpp"

namespace repose {
namespace {

double smooth(double s, double r) {
  return 12 + 30 * s + 18 * r + 4 * std::sin(5 * s) * std::cos(3 * r);
}

std::vector<Observation> grid_data(int per_point, double noise_sd, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, noise_sd);
  std::vector<Observation> obs;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double s = 0.1 + 0.1 * i, r = 0.05 + 0.1 * j;
      for (int k = 0; k < per_point; ++k) obs.push_back({s, r, smooth(s, r) + noise(random)});
    }
  return obs;
}

TEST(GaussianProcess, InterpolatesExactDataAndIsSureAtIt) {
  const ResponseSurface surface(grid_data(1, 0, 1), FrictionBox{}, "test");
  double worst = 0, worst_sd_at_data = 0;
  for (double s = 0.1; s <= 0.6001; s += 0.025)
    for (double r = 0.05; r <= 0.5501; r += 0.025)
      worst = std::max(worst, std::abs(surface.predict(s, r).mean - smooth(s, r)));
  for (const PointMean& p : surface.points())
    worst_sd_at_data = std::max(worst_sd_at_data, surface.predict(p.mu_s, p.mu_r).sd);
  EXPECT_LT(worst, 0.25);  // between points 0.1 apart, of a function spanning 25 degrees
  EXPECT_LT(worst_sd_at_data, 0.05);
}

TEST(ResponseSurface, NoisePriorKeepsAFewAgreeingReplicatesFromClaimingNoNoise) {
  // The adaptive design's first nine points, the centre three times with values that agree
  // to 0.02 degrees by chance.
  std::vector<Observation> obs;
  for (double s : {0.15, 0.35, 0.55})
    for (double r : {0.1, 0.3, 0.5}) obs.push_back({s, r, smooth(s, r)});
  obs.push_back({0.35, 0.3, smooth(0.35, 0.3) + 0.02});
  obs.push_back({0.35, 0.3, smooth(0.35, 0.3) - 0.01});
  const ResponseSurface alone(obs, FrictionBox{}, "test");
  const ResponseSurface with_prior(obs, FrictionBox{}, "test", {0.8, 4});
  EXPECT_LT(alone.seed_sd(), 0.05);
  EXPECT_EQ(with_prior.noise_dof(), 2);  // the data's own
  EXPECT_NEAR(with_prior.seed_sd(), 0.8 * std::sqrt(4.0 / 6), 0.02);
  EXPECT_GT(with_prior.predict(0.55, 0.5).sd, 0.3);  // one run there: not known to 0.05
  // A sweep's 72 degrees of freedom outweigh the prior's 4.
  const ResponseSurface sweep(grid_data(3, 0.3, 7), FrictionBox{}, "test", {0.8, 4});
  const ResponseSurface sweep_alone(grid_data(3, 0.3, 7), FrictionBox{}, "test");
  EXPECT_NEAR(sweep.seed_sd(), sweep_alone.seed_sd(), 0.12);
  EXPECT_LT(sweep.seed_sd(), 0.45);
}

TEST(GaussianProcess, AveragesReplicateNoiseAndItsBandCoversTheTruth) {
  // Three replicates of seed sd 0.7 at each of 36 points, as the study's grid.
  int inside = 0, total = 0;
  double squares = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const ResponseSurface surface(grid_data(3, 0.7, seed), FrictionBox{}, "test");
    EXPECT_NEAR(surface.seed_sd(), 0.7, 0.15);  // pooled over 72 degrees of freedom
    EXPECT_EQ(surface.noise_dof(), 72);
    for (double s = 0.1; s <= 0.6001; s += 0.05)
      for (double r = 0.05; r <= 0.5501; r += 0.05) {
        const GaussianProcessPrediction p = surface.predict(s, r);
        const double e = p.mean - smooth(s, r);
        squares += e * e;
        inside += std::abs(e) <= 1.96 * p.sd;
        ++total;
      }
  }
  const double rms = std::sqrt(squares / total);
  EXPECT_LT(rms, 0.7 / std::sqrt(3.0));  // better than each point's own mean of three
  EXPECT_GT(static_cast<double>(inside) / total, 0.85);
}

TEST(GaussianProcess, EstimatesTheNoiseWithoutReplicatesOnlyRoughly) {
  // From single runs the likelihood may take some noise for surface: the median over eight
  // data sets is near the truth, one set alone can be far off. Designs therefore replicate.
  std::vector<double> estimates;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const ResponseSurface surface(grid_data(1, 0.7, seed), FrictionBox{}, "test");
    EXPECT_EQ(surface.noise_dof(), 0);
    estimates.push_back(surface.seed_sd());
  }
  std::sort(estimates.begin(), estimates.end());
  const double median = 0.5 * (estimates[3] + estimates[4]);
  EXPECT_GT(median, 0.45);
  EXPECT_LT(median, 1.0);
}

TEST(GaussianProcess, RefusesWhatCannotCarryASurface) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 2);
  EXPECT_THROW(GaussianProcess(x, Eigen::VectorXd::Zero(3), {}, {-1, -1}, {1, 1}),
               std::invalid_argument);
  EXPECT_THROW(GaussianProcess(Eigen::MatrixXd::Random(6, 2), Eigen::VectorXd::Zero(5), {},
                               {-1, -1}, {1, 1}),
               std::invalid_argument);
  EXPECT_THROW(
      GaussianProcess(Eigen::MatrixXd::Random(6, 2), Eigen::VectorXd::Zero(6), {}, {0, 0}, {0, 1}),
      std::invalid_argument);
  EXPECT_THROW(
      ResponseSurface({{0.1, 0.1, 20}, {0.2, 0.1, 21}, {0.1, 0.2, 22}}, FrictionBox{}, "the angle"),
      std::exception);
}

}  // namespace
}  // namespace repose
