// Replicates: their scenarios, their runs and the statistics over them.
#include "study/replicates.hpp"

#include "dem/errors.hpp"
#include "measure/image/run_silhouettes.hpp"
#include "numerics/mean_std.hpp"
#include "numerics/student_t.hpp"

namespace repose {

AngleStatistic angle_statistic(std::vector<double> values) {
  AngleStatistic a;
  const MeanStd m = mean_std(values);
  a.values = std::move(values);
  a.n = m.count;
  a.mean = m.mean;
  if (a.n >= 2) {
    a.seed_std = m.std;
    a.sem = m.std / std::sqrt(static_cast<double>(a.n));
    const double half = student_t_95(a.n - 1) * a.sem;
    a.ci95_low = a.mean - half;
    a.ci95_high = a.mean + half;
  }
  return a;
}

std::vector<Scenario> replicate_scenarios(const Scenario& s, int n, const std::string& flag) {
  if (n < 1 || n > kMaxReplicates)
    throw InputError(flag + " = " + std::to_string(n) + " is out of range; allowed [1, " +
                     std::to_string(kMaxReplicates) + "]");
  // TOML integers are signed 64-bit: a seed written back into a scenario must stay one.
  if (s.seed > static_cast<std::uint64_t>(INT64_MAX) - static_cast<std::uint64_t>(n))
    throw InputError("key 'seed' = " + std::to_string(s.seed) + " leaves no room for " +
                     std::to_string(n) + " replicates (" + flag + "); allowed at most 2^63 - 1 - " +
                     std::to_string(n));
  std::vector<Scenario> out;
  for (int k = 0; k < n; ++k) {
    Scenario r = s;
    r.seed = s.seed + static_cast<std::uint64_t>(k);
    out.push_back(std::move(r));
  }
  return out;
}

ReplicatesResult run_replicates(const Scenario& s, int n, int jobs,
                                const std::function<void(std::size_t, const RunOutcome&)>& on_done,
                                std::vector<RunOutcome>* outcomes, const StopToken* stop) {
  const std::vector<Scenario> scenarios = replicate_scenarios(s, n);
  std::vector<RunOutcome> done = run_in_parallel(scenarios, jobs, on_done, nullptr, stop);
  ReplicatesResult r;
  std::vector<double> angles, image_angles;
  for (std::size_t k = 0; k < done.size(); ++k) {
    ReplicateRun run;
    run.seed = scenarios[k].seed;
    run.ok = done[k].ok;
    run.error = done[k].error;
    if (run.ok) {
      const PileResult& p = done[k].result;
      run.angle = p.measurement.angle_mean;
      run.image_angle = headline_silhouette_angle(p.silhouettes);
      run.wall_seconds = p.wall_seconds;
    }
    angles.push_back(run.angle);
    image_angles.push_back(run.image_angle);
    r.runs.push_back(std::move(run));
  }
  r.angle = angle_statistic(std::move(angles));
  r.image_angle = angle_statistic(std::move(image_angles));
  if (outcomes) *outcomes = std::move(done);
  return r;
}

}  // namespace repose
