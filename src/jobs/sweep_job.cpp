// A sweep as a job (see sweep_job.hpp).
#include "jobs/sweep_job.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/option_text.hpp"
#include "io/staged_folder.hpp"
#include "study/replicates.hpp"
#include "study/study_folder.hpp"
#include "study/sweep_folder.hpp"
#include "study/sweep_plots.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

constexpr long kMaxShards = 100000;

// The tables and plots of every finished run; counts the missing ones.
void collect_into(SweepJobResult& r, const std::vector<std::string>& job_errors,
                  const std::string& title) {
  const std::vector<AngleStatistic> statistics =
      write_sweep_tables(r.folder, r.cases, r.jobs, job_errors);
  for (const PlotOutcome& p : write_sweep_plots(r.folder, title, r.axes, r.cases, statistics))
    if (!p.rendered) r.warnings.push_back(p.message);
  int single = 0;
  for (const AngleStatistic& a : statistics) single += a.n == 1;
  if (single > 0)
    r.warnings.push_back(
        std::to_string(single) + " of " + std::to_string(statistics.size()) +
        " cases have one finished run: their sem, seed_std, ci95_low and ci95_high in "
        "sweep-mean.csv are empty, since a seed-to-seed spread needs two seeds (--replicates 2 "
        "or more; one run scatters by 1-1.5 deg between seeds)");
  for (const SweepJob& j : r.jobs)
    if (!fs::exists(fs::path(j.folder) / "result.json") && r.missing++ < 5)
      r.missing_list += (r.missing_list.empty() ? "" : ", ") + r.cases[j.case_index].id + " seed " +
                        std::to_string(j.seed);
  if (r.missing > 5) r.missing_list += ", ...";
  r.collected = true;
}

}  // namespace

SweepShard sweep_shard(const std::string& text) {
  if (!text.empty()) {
    const auto slash = text.find('/');
    if (slash == std::string::npos)
      throw InputError("--shard '" + text + "': expected K/N, e.g. 2/8");
    auto whole = [&](const std::string& part, const char* what) {
      try {
        return option_whole(what, part, -(1L << 52), 1L << 52);
      } catch (const InputError&) {
        throw InputError(std::string(what) + " '" + part + "': expected a whole number");
      }
    };
    const long k = whole(text.substr(0, slash), "--shard K"),
               n = whole(text.substr(slash + 1), "--shard N");
    if (n < 1 || k < 1 || k > n || n > kMaxShards)
      throw InputError("--shard " + text + ": allowed 1 <= K <= N <= 100000");
    return {static_cast<int>(k), static_cast<int>(n)};
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return {};
  auto whole = [](const char* value, const char* what) {
    try {
      return option_whole(what, value, -(1L << 52), 1L << 52);
    } catch (const InputError&) {
      throw InputError(std::string(what) + " '" + value + "': expected a whole number");
    }
  };
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const long first = min ? whole(min, "SLURM_ARRAY_TASK_MIN") : 0;
  const long k = whole(id, "SLURM_ARRAY_TASK_ID") - first + 1,
             n = whole(count, "SLURM_ARRAY_TASK_COUNT");
  if (n < 1 || k < 1 || k > n)
    throw InputError("SLURM_ARRAY_TASK_ID " + std::string(id) + " (minimum " +
                     std::to_string(first) + ") is not one of " + std::to_string(n) + " tasks");
  return {static_cast<int>(k), static_cast<int>(n)};
}

SweepJobResult sweep_job(const SweepSpec& spec) {
  check_jobs(spec.jobs);
  if (!(spec.checkpoint_every >= 0) || !std::isfinite(spec.checkpoint_every))
    throw InputError("--checkpoint-every " + ValueRange::number_text(spec.checkpoint_every) +
                     ": out of range; allowed [0, inf) wall seconds (0: no checkpoints)");
  const Scenario& base = spec.base;
  SweepJobResult r;
  for (const std::string& v : spec.vary) r.axes.push_back(parse_sweep_axis(v));
  if (!spec.mu_s.empty())
    r.axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_s=" + spec.mu_s, "--mu-s"));
  if (!spec.mu_r.empty())
    r.axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_r=" + spec.mu_r, "--mu-r"));
  r.cases = sweep_cases(base, r.axes);
  replicate_scenarios(base, spec.replicates);  // refuses a bad count
  r.folder = spec.out ? output_folder_path(*spec.out, "--out").string()
                      : default_output_folder("sweep-" + base.name);
  claim_study_folder(
      r.folder, "sweep.json",
      sweep_definition_json(spec.scenario, spec.overrides, base, r.axes, spec.replicates), "sweep");

  const std::vector<SweepJob> all = sweep_jobs(r.folder, r.cases, spec.replicates, base.seed);
  const SweepShard& shard = spec.shard;
  for (std::size_t k = static_cast<std::size_t>(shard.index - 1); k < all.size();
       k += static_cast<std::size_t>(shard.count))
    r.jobs.push_back(all[k]);  // this shard's: every count-th from index - 1
  if (spec.on_start) spec.on_start(r.folder, r.cases.size());
  Progress p;
  p.job = "sweep";
  auto report = [&](const SweepProgress& s) {
    if (!spec.progress) return;
    p.done = s.done;
    p.total = s.done + s.left;
    p.failed = s.failed;
    p.eta_seconds = s.eta_seconds;
    char counts[160];
    std::snprintf(counts, sizeof counts, "  [done %d, running %d, left %d, failed %d, ETA %.0f s]",
                  s.done, s.running, s.left, s.failed, s.eta_seconds);
    // The case by its code and the values it runs, "c0004 (mu_s 0.3, mu_r 0.15)".
    const SweepCase& c = r.cases[s.job->case_index];
    std::string values;
    for (const auto& [key, v] : c.values)
      values += (values.empty() ? "" : ", ") + key.substr(key.rfind('.') + 1) + " " +
                ValueRange::number_text(v);
    p.message = c.id + " (" + values + ") seed " + std::to_string(s.job->seed) + ": " +
                (s.error.empty() ? (s.resumed ? "ok (continued from its checkpoint)" : "ok")
                                 : "failed: " + s.error) +
                counts;
    spec.progress(p);
  };
  r.summary = run_sweep(r.cases, r.jobs, spec.jobs, report, spec.checkpoint_every, spec.stop);
  if (shard.count == 1) collect_into(r, r.summary.job_errors, base.name + ": angle of repose");
  if (r.summary.failed > 0 && r.summary.failed == r.summary.jobs)
    throw SimulationError("every job of the sweep failed");
  return r;
}

SweepJobResult collect_sweep(const std::string& dir, const std::string& flag) {
  const SweepFolder f = load_sweep_folder(dir, flag);
  SweepJobResult r;
  r.folder_warning = f.warning;
  r.folder = dir;
  r.axes = f.axes;
  r.cases = f.cases;
  r.jobs = f.jobs;
  collect_into(r, {}, f.base.name + ": angle of repose");
  return r;
}

}  // namespace repose
