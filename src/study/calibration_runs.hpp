// The runs of a calibration: friction cases of a scenario (its varied pair's mu_s and mu_r
// set), the data of their finished runs, the verification of a choice with fresh replicates,
// and the adaptive design that picks each next case where it best narrows the band of pairs
// near the target. Runs go through the sweep runner, so a killed calibration resumes where
// it stopped and repeats no finished run.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/calibration.hpp"
#include "study/replicates.hpp"
#include "study/sweep_runner.hpp"

namespace repose {

inline constexpr int kDefaultDesignBatch = 2;

// A budget and verification replicates an adaptive design ran with.
struct DesignStage {
  int budget = 0, replicates = 0;
};
inline constexpr int kMaxDesignBatch = 64;

struct CalibrationSettings {
  // The varied pair's key prefix, "pairs.glass-glass": its mu_s and mu_r are what the
  // calibration sets (by default the sample against the base, varied_pair_prefix).
  std::string pair;
  CalibrationTarget target;
  FrictionBox box;
  std::optional<BellCurve> lab_bell;
  bool rule_a = true;  // the study's rule (a), mu_s > mu_r: its groups' by default
  int verification_replicates = 10;
  std::uint64_t verification_first_seed = 1001;
  int jobs = 0;                     // runs at a time (0: one per core)
  const StopToken* stop = nullptr;  // ends the calibration with Interrupted (its runs stay)
  int budget = 0;  // simulations the adaptive design may use, its verifications included
  // Design runs per round of the adaptive design. Part of the design, not of the machine:
  // the same command picks the same runs on any number of cores, so a calibration resumed
  // elsewhere reuses every finished run.
  int design_batch = kDefaultDesignBatch;
  // Rule (b) while choosing, for a particle-steel group whose particle-particle pair is
  // already chosen: the design prefers candidates below it (choose_below_particle_pair).
  std::optional<FrictionPoint> below_particle_pair;
  // The budgets and replicates the calibration's folder ran with before they were raised,
  // oldest first: the design runs each to its end before it goes on with `budget`.
  std::vector<DesignStage> earlier_stages;
};

// The scenario with the pair's (key prefix "pairs.A-B") mu_s and mu_r set, checked; id
// "s0.3000-r0.1500".
SweepCase friction_case(const Scenario& base, const std::string& pair, double mu_s, double mu_r);

// One observation per finished job (the pair's mu_s, mu_r read from the case's scenario).
CalibrationData calibration_data(const std::vector<SweepCase>& cases,
                                 const std::vector<SweepJob>& jobs, const std::string& pair);

struct Verification {
  double mu_s = 0, mu_r = 0;
  AngleStatistic angle;
  std::vector<std::uint64_t> seeds;  // of the finished replicates, in the order of `values`
  std::optional<BellCurve> bell;     // the mean bell over them (when they have silhouettes)
  int failed = 0;
  bool within_tolerance = false;     // the mean's 95 % interval inside target -+ tolerance
  CalibrationData data;              // its finished runs, as observations of the surface
  std::vector<std::string> folders;  // of every run it used, finished or failed
  int runs() const { return static_cast<int>(folders.size()); }
};

// How many of `folders` (a verification's runs) are not among `design` (the runs an adaptive
// design made, a pair it verified among them): the runs a verification adds to the count.
int runs_outside(const std::vector<std::string>& folders, const std::vector<std::string>& design);

using CalibrationProgress = std::function<void(const std::string&)>;

// A verification in two stages: `replicates` first, whose seed scatter at the
// pair decides how many it runs in all (replicates_to_pass, at most kMaxVerificationFactor
// times as many); the test is of them all. The second stage depends on the first's scatter
// only, never on its mean, so the verification stays one test at 95 %.
inline constexpr int kMaxVerificationFactor = 4;
int verification_replicates_after(const Verification& first_stage, int replicates,
                                  const CalibrationTarget& target);

// Runs the fresh replicates of (mu_s, mu_r), in two stages, into dir/<case-id>/<seed>/ (those
// finished are kept) and measures them.
Verification run_verification(const Scenario& base, double mu_s, double mu_r,
                              const CalibrationSettings& settings, const std::string& dir,
                              const CalibrationProgress& progress);

struct CalibrationOutcome {
  CalibrationAnalysis analysis;
  std::optional<Verification> verification;
  CalibrationData runs;  // every finished run, the verifications' included
  int simulations = 0;   // runs used (finished or failed), the verification's included
  std::vector<std::string> run_folders;  // the adaptive design's runs (none from a sweep)
  std::string ended;  // why the adaptive design stopped where it did ("" from a sweep)
  std::vector<std::string> warnings;
};

// From the runs of a sweep of the varied pair: the analysis and its choice, not yet verified
// (a check across groups may still change the choice).
CalibrationOutcome analyse_sweep_runs(const std::vector<SweepCase>& cases,
                                      const std::vector<SweepJob>& jobs,
                                      const CalibrationSettings& settings);

// The smallest budget the adaptive design accepts: its first design and one verification.
int minimum_adaptive_budget(int verification_replicates);

// What an adaptive design knows before its first run: observations of a surface fitted
// elsewhere (shifted onto this scenario) and the pairs already verified in it.
struct DesignPrior {
  CalibrationData data;
  std::vector<std::pair<double, double>> verified;  // (mu_s, mu_r) on the design's lattice
};

// Without a sweep: a 3 x 3 design over the box (the centre three times, for the seed noise),
// then batches of design_batch cases where 1.96 sd - |mean - target| is largest (a replicate
// when that is a case already run), a verification (two stages, as far as the budget goes)
// once it is likely to pass or the choice's sd is below a quarter of the tolerance, and again
// after any that misses; stops when a verification passes or the budget is spent. Runs into
// dir/cases/<case-id>/<seed>/. Each progress line counts the run against the budget and names the
// pair it ran. With a prior of 4 points or more the first design is left out, the prior's
// observations join every fit and its verified pairs are not verified again; the budget and the
// outcome's runs count the new runs only, its `runs` holds the prior's too.
CalibrationOutcome calibrate_adaptively(const Scenario& base, const CalibrationSettings& settings,
                                        const std::string& dir, const CalibrationProgress& progress,
                                        const DesignPrior& prior = {});

}  // namespace repose
