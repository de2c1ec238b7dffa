// The candidate region and the choice on synthetic angle functions with known iso-curves, with
// and without seed noise; the probability and consistency rules; the study's rules.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration_samples.hpp"
#include "study/calibration.hpp"
#include "study/candidate_region.hpp"

namespace repose {
namespace {

// A plane whose iso-angle lines are mu_r = (T - 10 - 30 mu_s) / 20, and a curved surface
// (angle rising ever more slowly with mu_r, as the study's figure 6) solved for mu_r exactly.
double plane(double s, double r) {
  return 10 + 30 * s + 20 * r;
}
double curved(double s, double r) {
  return 8 + 25 * std::sqrt(s) + 12 * std::log1p(6 * r);
}
double curved_iso(double s, double angle) {
  return std::expm1((angle - 8 - 25 * std::sqrt(s)) / 12) / 6;
}

TEST(CandidateRegion, AVerificationPassesWhenItsIntervalCanFitWithinTheTolerance) {
  const CalibrationTarget t{20.0, 0.0, 10, 1.0};
  // Ten runs of sd 0.65: the interval is t(9) 0.65 / sqrt(10) = 0.465 each side, so the
  // mean must land within 0.535 of the target; it scatters by 0.65 / sqrt(10) = 0.206 about
  // a surface known exactly there: 2 Phi(0.535 / 0.206) - 1.
  EXPECT_NEAR(verification_pass_probability({20.0, 0.0}, 0.65, 10, t), 0.9908, 1e-3);
  // The surface's own uncertainty and an offset lower the chance; so does a noisier seed.
  const double sure = verification_pass_probability({20.0, 0.0}, 0.65, 10, t);
  EXPECT_LT(verification_pass_probability({20.0, 0.4}, 0.65, 10, t), sure);
  EXPECT_LT(verification_pass_probability({20.6, 0.0}, 0.65, 10, t), 0.5);
  // An interval wider than the tolerance never fits; one replicate has no interval.
  EXPECT_EQ(verification_pass_probability({20.0, 0.0}, 1.5, 10, t), 0.0);
  EXPECT_EQ(verification_pass_probability({20.0, 0.0}, 0.65, 1, t), 0.0);
}

TEST(CandidateRegion, ReplicatesToPassGrowWithTheSeedScatter) {
  // At the study's scatter ten runs suffice: 1 - 2.262 * 0.8 / sqrt(10) = 0.428 holds 1.645
  // standard errors (0.416).
  EXPECT_EQ(replicates_to_pass(0.8, 1.0, 10, 40), 10);
  // A scatter of 1.2 deg: 20 runs leave 0.438 for 0.441, 21 leave 0.454 for 0.431.
  EXPECT_EQ(replicates_to_pass(1.2, 1.0, 10, 40), 21);
  // The same in tenths: only the ratio of scatter to tolerance counts.
  EXPECT_EQ(replicates_to_pass(0.12, 0.1, 10, 40), 21);
  // Never fewer than asked, never more than allowed; no scatter asks for nothing more.
  EXPECT_EQ(replicates_to_pass(0.0, 1.0, 10, 40), 10);
  EXPECT_EQ(replicates_to_pass(5.0, 1.0, 10, 40), 40);
  EXPECT_EQ(replicates_to_pass(NAN, 1.0, 10, 40), 10);
  // At the count it returns, a pair on the target passes with 90 % (the interval's room holds
  // 1.645 standard errors of the mean).
  const int n = replicates_to_pass(1.2, 1.0, 10, 40);
  EXPECT_GE(verification_pass_probability({20.0, 0.0}, 1.2, n, {20.0, 0.0, 10, 1.0}), 0.9);
  EXPECT_LT(verification_pass_probability({20.0, 0.0}, 1.2, n - 1, {20.0, 0.0, 10, 1.0}), 0.9);
}

TEST(CandidateRegion, ProbabilityAndConsistencyFollowTheNormalLaw) {
  CalibrationTarget t{20.0, 0.0, 10, 1.0};
  EXPECT_DOUBLE_EQ(probability_within({20.0, 0.0}, t), 1.0);
  EXPECT_DOUBLE_EQ(probability_within({21.5, 0.0}, t), 0.0);
  EXPECT_NEAR(probability_within({20.0, 1.0}, t), 0.6827, 1e-4);
  t.sd = std::sqrt(10.0);  // the lab's mean then carries sd 1 itself
  EXPECT_NEAR(t.uncertainty(), 1.0, 1e-12);
  EXPECT_NEAR(probability_within({20.0, 0.0}, t), 0.6827, 1e-4);
  // Consistent while the 95 % interval of the difference meets the tolerance band: the
  // lab's uncertainty widens the region.
  EXPECT_TRUE(consistent_with_target({22.9, 0.0}, t));   // 2.9 <= 1 + 1.96
  EXPECT_FALSE(consistent_with_target({23.0, 0.0}, t));  // 3.0 > 2.96
  t.sd = 0;
  EXPECT_FALSE(consistent_with_target({22.9, 0.0}, t));
}

TEST(CandidateRegion, IsoCurveOfAPlaneIsItsLine) {
  const CalibrationAnalysis a =
      analyse_calibration(sample(plane, 0, 1, 1), FrictionBox{}, {25.0, 0.5, 10, 1.0}, {});
  ASSERT_GT(a.iso.size(), 10u);
  for (const FrictionPoint& p : a.iso) EXPECT_NEAR(p.mu_r, (15 - 30 * p.mu_s) / 20, 0.005);
}

TEST(CandidateRegion, NoisyCurvedSurfaceKeepsTheTrueCurveInsideItsRegion) {
  const double target = 24.0, tolerance = 1.0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const CalibrationAnalysis a = analyse_calibration(sample(curved, 0.7, seed, 3), FrictionBox{},
                                                      {target, 1.3, 10, tolerance}, {});
    // The fitted iso-curve lies near the true one (in mu_r at the same mu_s).
    double worst = 0;
    for (const FrictionPoint& p : a.iso)
      if (p.mu_s > 0.15 && p.mu_s < 0.55)
        worst = std::max(worst, std::abs(p.mu_r - curved_iso(p.mu_s, target)));
    EXPECT_LT(worst, 0.06) << "seed " << seed;
    // Every grid point whose true angle is within the tolerance is in the region, and none
    // whose true angle is 3 degrees off.
    int true_inside = 0, true_found = 0, far_found = 0;
    for (std::size_t i = 0; i < a.surface.mu_s.size(); ++i)
      for (std::size_t j = 0; j < a.surface.mu_r.size(); ++j) {
        const double s = a.surface.mu_s[i], r = a.surface.mu_r[j];
        bool in = false;
        for (const FrictionPoint& p : a.region) in = in || (p.mu_s == s && p.mu_r == r);
        const double off = std::abs(curved(s, r) - target);
        if (off <= tolerance) ++true_inside, true_found += in;
        if (off >= 3.0) far_found += in;
      }
    EXPECT_EQ(true_found, true_inside) << "seed " << seed;
    EXPECT_EQ(far_found, 0) << "seed " << seed;
    // The choice passes rule (a) and its true angle is within the tolerance.
    ASSERT_NE(a.choice(), nullptr);
    EXPECT_EQ(a.choice()->rule_a, std::optional<bool>(true));
    EXPECT_GT(a.choice()->mu_s, a.choice()->mu_r);
    EXPECT_LT(std::abs(curved(a.choice()->mu_s, a.choice()->mu_r) - target), tolerance);
    // Candidates come best first.
    for (std::size_t k = 1; k < a.candidates.size(); ++k)
      EXPECT_GE(a.candidates[k - 1].probability, a.candidates[k].probability);
  }
}

TEST(CandidateRegion, TargetOutsideTheBoxLeavesNoRegion) {
  const CalibrationAnalysis a =
      analyse_calibration(sample(plane, 0, 1, 1), FrictionBox{}, {60.0, 0.5, 10, 1.0}, {});
  EXPECT_TRUE(a.region.empty());
  EXPECT_EQ(a.choice(), nullptr);
}

TEST(CalibrationRules, RuleAFailsWhereRollingExceedsSlidingFriction) {
  // Target where only mu_r > mu_s pairs reach it: every candidate fails (a), none is chosen.
  const CalibrationAnalysis a = analyse_calibration(sample(plane, 0, 1, 1), FrictionBox{},
                                                    {10 + 30 * 0.1 + 20 * 0.55, 0.0, 10, 0.3}, {});
  ASSERT_FALSE(a.candidates.empty());
  for (const Candidate& c : a.candidates) EXPECT_EQ(c.rule_a, std::optional(c.mu_s > c.mu_r));
  int failing = 0;
  for (const Candidate& c : a.candidates) {
    if (c.rule_a.value()) continue;
    ++failing;
    EXPECT_FALSE(c.passes());
  }
  EXPECT_GT(failing, 0);
}

TEST(CalibrationRules, RuleAOffLeavesEveryCandidateFreeOfIt) {
  // The same target without the study's rule (a): nothing is checked, a candidate is chosen.
  const CalibrationAnalysis a = analyse_calibration(
      sample(plane, 0, 1, 1), FrictionBox{}, {10 + 30 * 0.1 + 20 * 0.55, 0.0, 10, 0.3}, {}, false);
  ASSERT_FALSE(a.candidates.empty());
  for (const Candidate& c : a.candidates) EXPECT_FALSE(c.rule_a.has_value());
  ASSERT_NE(a.choice(), nullptr);
  EXPECT_EQ(a.chosen, 0);
}

TEST(CalibrationRefit, VerificationRunsJoinTheSurfaceAndTheChoiceStays) {
  // A plane sampled coarsely, then ten runs at one point: the refitted surface goes through
  // more observations and is surer there, while the candidates and the choice are kept.
  const CalibrationData first = sample(plane, 0.7, 3, 1);
  CalibrationAnalysis a = analyse_calibration(first, FrictionBox{}, {25.0, 0.5, 10, 1.0}, {});
  ASSERT_NE(a.choice(), nullptr);
  const Candidate chosen = *a.choice();
  CalibrationData check;
  for (int k = 0; k < 10; ++k)
    check.angle.push_back({chosen.mu_s, chosen.mu_r, plane(chosen.mu_s, chosen.mu_r) + 0.1 * k});
  const CalibrationData all = merged_data(first, check);
  EXPECT_EQ(all.angle.size(), first.angle.size() + 10);
  EXPECT_EQ(merged_data(all, check).angle.size(), all.angle.size());  // a run read twice is one
  const GaussianProcessPrediction before =
      ResponseSurface(first.angle, FrictionBox{}, "the angle", kAngleNoisePrior)
          .predict(chosen.mu_s, chosen.mu_r);
  refit_surface(a, all);
  EXPECT_EQ(a.fit.observations, static_cast<int>(all.angle.size()));
  const GaussianProcessPrediction after =
      ResponseSurface(all.angle, FrictionBox{}, "the angle", kAngleNoisePrior)
          .predict(chosen.mu_s, chosen.mu_r);
  EXPECT_LT(after.sd, before.sd);
  ASSERT_NE(a.choice(), nullptr);
  EXPECT_EQ(a.choice()->mu_s, chosen.mu_s);
  EXPECT_EQ(a.choice()->mu_r, chosen.mu_r);
}

TEST(CalibrationRules, ParticleSteelRulePicksPairsWithLargerParticleCoefficients) {
  // Both iso-lines cross the box: the best candidates of each need not keep rule (b); the
  // rule finds a pair that does.
  auto steep = [](double s, double r) { return 14 + 30 * s + 20 * r; };
  auto flat = [](double s, double r) { return 2 + 30 * s + 20 * r; };
  CalibrationData dp, ds;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double s = 0.1 + 0.1 * i, r = 0.05 + 0.1 * j;
      dp.angle.push_back({s, r, steep(s, r)});
      ds.angle.push_back({s, r, flat(s, r)});
    }
  CalibrationAnalysis p = analyse_calibration(ds, FrictionBox{}, {21.0, 0.0, 10, 1.0}, {});
  CalibrationAnalysis st = analyse_calibration(dp, FrictionBox{}, {27.0, 0.0, 10, 1.0}, {});
  ASSERT_TRUE(p.choice() && st.choice());
  EXPECT_TRUE(apply_particle_steel_rule(p, st));
  EXPECT_GT(p.choice()->mu_s, st.choice()->mu_s);
  EXPECT_GT(p.choice()->mu_r, st.choice()->mu_r);
  EXPECT_TRUE(p.choice()->passes() && st.choice()->passes());
  EXPECT_EQ(p.choice()->rule_b, true);
  // A steel pile that needs more friction than the particle pile can have everywhere: failed.
  CalibrationAnalysis p2 = analyse_calibration(ds, FrictionBox{}, {8.0, 0.0, 10, 1.0}, {});
  CalibrationAnalysis st2 = analyse_calibration(dp, FrictionBox{}, {40.0, 0.0, 10, 1.0}, {});
  ASSERT_TRUE(p2.choice() && st2.choice());
  EXPECT_FALSE(apply_particle_steel_rule(p2, st2));
  ASSERT_NE(p2.choice(), nullptr);  // each keeps its own best, marked failed
  EXPECT_EQ(p2.choice()->rule_b, false);
  EXPECT_FALSE(p2.choice()->passes());
}

Candidate candidate_at(double mu_s, double mu_r) {
  Candidate c;
  c.mu_s = mu_s;
  c.mu_r = mu_r;
  return c;
}

TEST(CalibrationRules, ASteelGroupChosenBelowItsParticlePairKeepsBothChoices) {
  CalibrationAnalysis particle, steel;
  particle.candidates = {candidate_at(0.5, 0.3), candidate_at(0.7, 0.5)};
  particle.chosen = 0;
  steel.candidates = {candidate_at(0.6, 0.2), candidate_at(0.55, 0.25), candidate_at(0.4, 0.2)};
  steel.chosen = 0;
  // Below (0.5, 0.3) in both only the third: the design's choice.
  EXPECT_TRUE(choose_below_particle_pair(steel, {0.5, 0.3}));
  EXPECT_EQ(steel.chosen, 2);
  EXPECT_EQ(steel.candidates[0].rule_b, false);
  // Across the groups the two choices already satisfy the rule and stay, though (0.7, 0.5)
  // with (0.6, 0.2) has the smaller sum of ranks (1 against 2).
  for (Candidate& c : steel.candidates) c.rule_b.reset();
  EXPECT_TRUE(apply_particle_steel_rule(particle, steel));
  EXPECT_EQ(particle.chosen, 0);
  EXPECT_EQ(steel.chosen, 2);
  // Choices that do not satisfy it move to the pair of the smallest sum of ranks.
  steel.chosen = 0;
  for (Candidate& c : steel.candidates) c.rule_b.reset();
  EXPECT_TRUE(apply_particle_steel_rule(particle, steel));
  EXPECT_EQ(particle.chosen, 1);
  EXPECT_EQ(steel.chosen, 0);
  // No candidate below: the marks go and the choice is the best without the rule.
  for (Candidate& c : steel.candidates) c.rule_b.reset();
  EXPECT_FALSE(choose_below_particle_pair(steel, {0.3, 0.1}));
  EXPECT_EQ(steel.chosen, 0);
  EXPECT_FALSE(steel.candidates[0].rule_b.has_value());
}

}  // namespace
}  // namespace repose
