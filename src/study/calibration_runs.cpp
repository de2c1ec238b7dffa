// The runs of a calibration (see calibration_runs.hpp).
#include "study/calibration_runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "dem/errors.hpp"
#include "io/number_text.hpp"
#include "measure/image/flank_angles.hpp"
#include "pile/scenario_keys.hpp"
#include "study/job_figures.hpp"
#include "study/sweep_folder.hpp"

namespace repose {
namespace fs = std::filesystem;
namespace {

constexpr std::uint64_t kDesignFirstSeed = 1;
// Rounds in a row with no pair consistent with the target before the design gives up.
constexpr int kEmptyRegionRounds = 3;
// The chance of passing at which the design verifies its choice.
constexpr double kVerifyWhenLikely = 0.7;

// Where a batch of runs stands in the calibration: the runs before it and the budget
// (0: no budget, a verification of a sweep's choice).
struct RunCount {
  int before = 0, budget = 0;
};

// Runs the jobs not yet finished, one progress line per finished run: its place in the
// budget, what it is for, the pair it ran and its seed.
SweepRunSummary run_jobs(const std::vector<SweepCase>& cases, const std::vector<SweepJob>& jobs,
                         const CalibrationSettings& settings, const CalibrationProgress& progress,
                         const char* what, RunCount count = {}) {
  auto line_of = [&](const SweepProgress& p) {
    if (!progress) return;
    // The runs of the batch already on disk are not reported: they come first. (`done`
    // counts the failed ones too; `left` the running ones.)
    const int skipped = static_cast<int>(jobs.size()) - (p.done + p.left);
    const int n = count.before + skipped + p.done;
    char place[64];
    if (count.budget > 0)
      std::snprintf(place, sizeof place, "run %d of %d", n, count.budget);
    else
      std::snprintf(place, sizeof place, "run %d of %zu", skipped + p.done, jobs.size());
    const SweepCase& c = cases[p.job->case_index];
    char line[320];
    std::snprintf(line, sizeof line, "  %s: %s mu_s %.4f mu_r %.4f seed %llu: %s", place, what,
                  c.values.at(0).second, c.values.at(1).second,
                  static_cast<unsigned long long>(p.job->seed), p.error.empty() ? "ok" : "failed");
    progress(line + (p.error.empty() ? std::string() : ": " + p.error));
  };
  return run_sweep(cases, jobs, settings.jobs, line_of, 0, settings.stop);
}

Verification verification_of(const std::vector<SweepJob>& jobs, double mu_s, double mu_r,
                             const CalibrationTarget& target) {
  Verification v;
  v.mu_s = mu_s;
  v.mu_r = mu_r;
  BellCurve bell;
  int bells = 0;
  for (const SweepJob& j : jobs) {
    v.folders.push_back(j.folder);
    const JobFigures f = read_job_figures(j.folder);
    if (!f.finished || !std::isfinite(f.angle)) {
      ++v.failed;
      continue;
    }
    v.seeds.push_back(j.seed);
    v.data.angle.push_back({mu_s, mu_r, f.angle});
    if (std::isfinite(f.bell_a)) v.data.bell_a.push_back({mu_s, mu_r, f.bell_a});
    if (std::isfinite(f.bell_c)) v.data.bell_c.push_back({mu_s, mu_r, f.bell_c});
    if (std::isfinite(f.bell_a) && std::isfinite(f.bell_c)) {
      bell.a += f.bell_a, bell.c += f.bell_c, bell.angle_deg += f.image_angle;
      ++bells;
    }
  }
  std::vector<double> angles;
  for (const Observation& o : v.data.angle) angles.push_back(o.value);
  v.angle = angle_statistic(angles);
  if (bells > 0) {
    bell.a /= bells, bell.c /= bells, bell.angle_deg /= bells;
    bell.gaussian_angle_deg = bell_inflection_angle_deg(bell.a, bell.c);
    bell.source = "verification";
    v.bell = bell;
  }
  v.within_tolerance = v.angle.n >= 2 && v.angle.ci95_low >= target.angle - target.tolerance &&
                       v.angle.ci95_high <= target.angle + target.tolerance;
  return v;
}

std::string second_stage_line(double seed_sd, int replicates) {
  char line[160];
  std::snprintf(line, sizeof line,
                "  the seed scatter at the pair (%.2f deg) asks for %d replicates in all", seed_sd,
                replicates);
  return line;
}

int points_with_results(const CalibrationData& d) {
  std::vector<std::pair<double, double>> points;
  for (const Observation& o : d.angle)
    if (std::find(points.begin(), points.end(), std::make_pair(o.mu_s, o.mu_r)) == points.end())
      points.emplace_back(o.mu_s, o.mu_r);
  return static_cast<int>(points.size());
}

}  // namespace

SweepCase friction_case(const Scenario& base, const std::string& prefix, double mu_s, double mu_r) {
  SweepCase c;
  c.scenario = base;
  c.values = {{prefix + ".mu_s", mu_s}, {prefix + ".mu_r", mu_r}};
  char id[64];
  std::snprintf(id, sizeof id, "s%.4f-r%.4f", mu_s, mu_r);
  c.id = id;
  for (const auto& [key, v] : c.values) set_scenario_number(c.scenario, key, v);
  try {
    check_scenario_keys(c.scenario);
    validate_scenario(c.scenario);
  } catch (const InputError& e) {
    throw InputError("calibration case " + c.id + ": " + e.what());
  }
  return c;
}

CalibrationData calibration_data(const std::vector<SweepCase>& cases,
                                 const std::vector<SweepJob>& jobs, const std::string& prefix) {
  CalibrationData d;
  for (const SweepJob& j : jobs) {
    const JobFigures f = read_job_figures(j.folder);
    if (!f.finished || !std::isfinite(f.angle)) continue;
    const Scenario& s = cases[j.case_index].scenario;
    const double mu_s = scenario_number(s, prefix + ".mu_s");
    const double mu_r = scenario_number(s, prefix + ".mu_r");
    d.angle.push_back({mu_s, mu_r, f.angle});
    if (std::isfinite(f.bell_a)) d.bell_a.push_back({mu_s, mu_r, f.bell_a});
    if (std::isfinite(f.bell_c)) d.bell_c.push_back({mu_s, mu_r, f.bell_c});
  }
  return d;
}

int verification_replicates_after(const Verification& first_stage, int replicates,
                                  const CalibrationTarget& target) {
  if (first_stage.angle.n < 2) return replicates;
  return replicates_to_pass(first_stage.angle.seed_std, target.tolerance, replicates,
                            kMaxVerificationFactor * replicates);
}

Verification run_verification(const Scenario& base, double mu_s, double mu_r,
                              const CalibrationSettings& settings, const std::string& dir,
                              const CalibrationProgress& progress) {
  const std::vector<SweepCase> cases = {friction_case(base, settings.pair, mu_s, mu_r)};
  auto stage = [&](int replicates) {
    const std::vector<SweepJob> jobs =
        sweep_jobs(dir, cases, replicates, settings.verification_first_seed);
    // sweep_jobs puts them in dir/cases/<id>/<seed>: a verification keeps dir/<id>/<seed>.
    std::vector<SweepJob> placed = jobs;
    for (SweepJob& j : placed)
      j.folder = (fs::path(dir) / cases[0].id / std::to_string(j.seed)).string();
    run_jobs(cases, placed, settings, progress, "verification");
    return verification_of(placed, mu_s, mu_r, settings.target);
  };
  Verification v = stage(settings.verification_replicates);
  const int all =
      verification_replicates_after(v, settings.verification_replicates, settings.target);
  if (all > settings.verification_replicates) {
    if (progress) progress(second_stage_line(v.angle.seed_std, all));
    v = stage(all);
  }
  if (v.angle.n == 0)
    throw SimulationError("calibration: every run of the verification of " + cases[0].id +
                          " failed (" + dir + "); the same command again retries them");
  return v;
}

CalibrationOutcome analyse_sweep_runs(const std::vector<SweepCase>& cases,
                                      const std::vector<SweepJob>& jobs,
                                      const CalibrationSettings& settings) {
  CalibrationOutcome o;
  const CalibrationData data = calibration_data(cases, jobs, settings.pair);
  const int missing = static_cast<int>(jobs.size() - data.angle.size());
  if (missing > 0)
    o.warnings.push_back(std::to_string(missing) + " of " + std::to_string(jobs.size()) +
                         " runs of the sweep have no result and are left out of the fit");
  o.analysis =
      analyse_calibration(data, settings.box, settings.target, settings.lab_bell, settings.rule_a);
  o.runs = data;
  o.simulations = static_cast<int>(jobs.size());
  return o;
}

int runs_outside(const std::vector<std::string>& folders, const std::vector<std::string>& design) {
  int outside = 0;
  for (const std::string& f : folders)
    outside += std::none_of(design.begin(), design.end(), [&](const std::string& d) {
      return std::filesystem::path(d).lexically_normal() ==
             std::filesystem::path(f).lexically_normal();
    });
  return outside;
}

int minimum_adaptive_budget(int verification_replicates) {
  return 11 + verification_replicates;
}

CalibrationOutcome calibrate_adaptively(const Scenario& base, const CalibrationSettings& settings,
                                        const std::string& dir, const CalibrationProgress& progress,
                                        const DesignPrior& prior) {
  const FrictionBox& box = settings.box;
  const int n = kSurfaceGrid;  // the lattice of the design is the surface's grid
  auto mu_s_at = [&](int i) { return box.mu_s_low + (box.mu_s_high - box.mu_s_low) * i / (n - 1); };
  auto mu_r_at = [&](int j) { return box.mu_r_low + (box.mu_r_high - box.mu_r_low) * j / (n - 1); };
  std::vector<SweepCase> cases;
  std::vector<int> case_lattice;         // i * n + j of each case
  std::vector<std::uint64_t> next_seed;  // per case, the design's next seed
  std::vector<SweepJob> jobs;
  auto case_of = [&](int i, int j) {
    const auto at = std::find(case_lattice.begin(), case_lattice.end(), i * n + j);
    if (at != case_lattice.end()) return static_cast<std::size_t>(at - case_lattice.begin());
    cases.push_back(friction_case(base, settings.pair, mu_s_at(i), mu_r_at(j)));
    case_lattice.push_back(i * n + j);
    next_seed.push_back(kDesignFirstSeed);
    return cases.size() - 1;
  };
  // A job joins the batch; the calibration's jobs hold it once (a verification with more
  // replicates at a verified point runs its earlier seeds again, found finished).
  auto add_job = [&](std::size_t c, std::uint64_t seed, std::vector<SweepJob>& batch) {
    batch.push_back({c, seed, sweep_job_folder(dir, cases[c], seed)});
    if (std::none_of(jobs.begin(), jobs.end(),
                     [&](const SweepJob& j) { return j.case_index == c && j.seed == seed; }))
      jobs.push_back(batch.back());
  };
  const int batch_size = settings.design_batch;
  auto lattice_of = [&](double mu_s, double mu_r) {
    const int i = static_cast<int>(
        std::lround((mu_s - box.mu_s_low) / (box.mu_s_high - box.mu_s_low) * (n - 1)));
    const int j = static_cast<int>(
        std::lround((mu_r - box.mu_r_low) / (box.mu_r_high - box.mu_r_low) * (n - 1)));
    return i * n + j;
  };
  // Every observation the fits see: the prior's and this design's runs.
  auto all_data = [&] {
    return merged_data(prior.data, calibration_data(cases, jobs, settings.pair));
  };

  // The first design: a 3 x 3 grid at 0.1, 0.5 and 0.9 of the box, the centre run three times.
  std::vector<SweepJob> batch;
  if (points_with_results(prior.data) < 4) {
    for (int i : {4, 20, 36})
      for (int j : {4, 20, 36}) {
        const std::size_t c = case_of(i, j);
        for (int r = 0; r < (i == 20 && j == 20 ? 3 : 1); ++r) add_job(c, next_seed[c]++, batch);
      }
    run_jobs(cases, batch, settings, progress, "design",
             {0, settings.earlier_stages.empty() ? settings.budget
                                                 : settings.earlier_stages.front().budget});
    if (points_with_results(all_data()) < 4)
      throw SimulationError(
          "calibration: fewer than 4 of the first design's 9 points have a "
          "result (" +
          dir + "/cases); the same command again retries them");
  }

  CalibrationOutcome o;
  std::map<int, int> verified;  // lattice point -> the replicates it was verified with
  for (const auto& [mu_s, mu_r] : prior.verified)
    verified[lattice_of(mu_s, mu_r)] = settings.verification_replicates;
  auto used = [&] { return static_cast<int>(jobs.size()); };
  auto runs_text = [](int n) { return std::to_string(n) + (n == 1 ? " run" : " runs"); };
  // A folder that grew runs the budgets and replicates it had first, each to its end, so
  // that the runs it holds are again the design's, then goes on with the new ones.
  // Equal stages in a row are one (a folder whose passes alone grew).
  std::vector<DesignStage> stages;
  auto add_stage = [&](const DesignStage& s) {
    if (stages.empty() || stages.back().budget != s.budget ||
        stages.back().replicates != s.replicates)
      stages.push_back(s);
  };
  for (const DesignStage& s : settings.earlier_stages) add_stage(s);
  add_stage({settings.budget, settings.verification_replicates});
  for (const DesignStage& stage : stages) {
    const int budget = stage.budget, replicates = stage.replicates;
    // A stage before ended with a verification that holds, with as many replicates as this
    // one asks for: the calibration is done and this stage runs nothing.
    if (o.verification && o.verification->within_tolerance) {
      const auto held = verified.find(lattice_of(o.verification->mu_s, o.verification->mu_r));
      if (held != verified.end() && held->second >= replicates) break;
    }
    o.ended.clear();
    int empty_rounds = 0;  // rounds in a row whose region held no grid point
    while (true) {
      const CalibrationData data = all_data();
      o.analysis =
          analyse_calibration(data, box, settings.target, settings.lab_bell, settings.rule_a);
      if (settings.below_particle_pair)
        choose_below_particle_pair(o.analysis, *settings.below_particle_pair);
      const int left = budget - used();
      const Candidate* choice = o.analysis.choice();
      if (choice) {
        const int point = lattice_of(choice->mu_s, choice->mu_r);
        const int i = point / n, j = point % n;
        const auto held = verified.find(point);
        const bool new_point = held == verified.end() || held->second < replicates;
        // Verify once a verification is likely to pass (its runs, at the choice, are also the
        // surface's best data there when it does not), or once the surface is sure.
        const bool sure =
            choice->angle.sd <= 0.25 * settings.target.tolerance ||
            verification_pass_probability(choice->angle, o.analysis.fit.seed_sd, replicates,
                                          settings.target) >= kVerifyWhenLikely;
        const bool last_chance = left < replicates + batch_size;
        // A point verified before with fewer replicates needs only the ones it lacks.
        const int lacking = replicates - (held == verified.end() ? 0 : held->second);
        if (left >= lacking && new_point && (sure || last_chance)) {
          const std::size_t c = case_of(i, j);
          std::vector<SweepJob> check;
          auto verify_with = [&](int all) {
            const int counted = used();
            for (int r = static_cast<int>(check.size()); r < all; ++r)
              add_job(c, settings.verification_first_seed + static_cast<std::uint64_t>(r), check);
            // The check's runs counted before (an earlier stage's, a smaller verification's)
            // are found on disk, and run_jobs counts those it finds.
            const int earlier = static_cast<int>(check.size()) - (used() - counted);
            run_jobs(cases, check, settings, progress, "verification", {counted - earlier, budget});
            verified[point] = all;
            o.verification = verification_of(check, mu_s_at(i), mu_r_at(j), settings.target);
          };
          verify_with(replicates);
          // The second stage, as far as the budget goes (decided by the scatter, not the mean).
          const int all =
              std::min(verification_replicates_after(*o.verification, replicates, settings.target),
                       replicates + (budget - used()));
          if (all > replicates) {
            if (progress) progress(second_stage_line(o.verification->angle.seed_std, all));
            verify_with(all);
          }
          if (progress) {
            char line[200];
            std::snprintf(
                line, sizeof line,
                "  verified mu_s %.4f mu_r %.4f: %.2f +- %.2f deg (95 %%) against %.2f: %s",
                mu_s_at(i), mu_r_at(j), o.verification->angle.mean,
                o.verification->angle.ci95_high - o.verification->angle.mean, settings.target.angle,
                o.verification->within_tolerance ? "within the tolerance" : "not yet");
            progress(line);
          }
          // Without room left for a design run and another verification the choice stays the
          // verified pair: an unverified choice is not what this returns.
          const bool room_for_another = budget - used() - replicates >= 1;
          if (o.verification->within_tolerance)
            o.ended = "the verification came within the tolerance after " + runs_text(used()) +
                      " of the budget of " + std::to_string(budget);
          else if (last_chance || !room_for_another)
            o.ended = "the budget left after this verification (" + runs_text(budget - used()) +
                      ") holds no design run beside another verification of " +
                      runs_text(replicates);
          if (!o.ended.empty()) break;
          continue;
        }
      }
      // A target no pair of the box reaches, kEmptyRegionRounds rounds running: the box's angles,
      // not the surface's uncertainty, keep it out, and more runs would only sharpen the answer
      // "no".
      empty_rounds = o.analysis.region.empty() ? empty_rounds + 1 : 0;
      if (empty_rounds >= kEmptyRegionRounds) {
        double low = INFINITY, high = -INFINITY;
        for (const GaussianProcessPrediction& p : o.analysis.surface.at)
          low = std::min(low, p.mean), high = std::max(high, p.mean);
        char line[200];
        std::snprintf(line, sizeof line,
                      "no pair of the box is consistent with the target after %d rounds: the "
                      "box's angles are %.2f-%.2f deg, the target %.2f +- %.2f deg",
                      kEmptyRegionRounds, low, high, settings.target.angle,
                      settings.target.tolerance);
        o.ended = line;
        break;
      }
      // Room for design runs that still leaves a verification in the budget.
      const int room = std::min(batch_size, left - replicates);
      if (room < 1) {
        o.ended = "the budget left (" + runs_text(left) + ") holds no design run beside a " +
                  "verification of " + runs_text(replicates);
        break;
      }
      // The next batch: where the band is least certain, 1.96 sd - |mean - target| largest,
      // picks at least 4 lattice steps apart.
      std::vector<std::pair<double, int>> score;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const GaussianProcessPrediction& p = o.analysis.surface(i, j);
          score.push_back({1.96 * p.sd - std::abs(p.mean - settings.target.angle), i * n + j});
        }
      std::sort(score.begin(), score.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      batch.clear();
      const int before_batch = used();
      std::vector<int> picked;
      for (const auto& [value, point] : score) {
        if (static_cast<int>(picked.size()) >= room) break;
        bool near = false;
        for (int q : picked)
          near = near || (std::abs(q / n - point / n) < 4 && std::abs(q % n - point % n) < 4);
        if (near) continue;
        picked.push_back(point);
        const std::size_t c = case_of(point / n, point % n);
        add_job(c, next_seed[c]++, batch);
      }
      run_jobs(cases, batch, settings, progress, "design", {before_batch, budget});
    }
  }
  o.runs = all_data();
  o.simulations = used();
  for (const SweepJob& j : jobs) o.run_folders.push_back(j.folder);
  if (progress) progress("  stopped: " + o.ended);
  return o;
}

}  // namespace repose
