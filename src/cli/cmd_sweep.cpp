// `repose sweep SCENARIO --vary KEY=A:B:STEP... [--mu-s A:B:STEP] [--mu-r A:B:STEP]
// [--replicates N] [--set k=v]... [--jobs J] [--out DIR] [--shard K/N]`: every case of the
// product as one-thread jobs, resumable in DIR (a rerun of the same command runs only what is
// missing; another definition into the same folder is refused), then sweep.csv,
// sweep-mean.csv and the plots. A shard (or a SLURM array task) runs every N-th job and
// leaves the tables to `repose sweep --collect DIR`, which builds them once all are in.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/scenario_toml.hpp"
#include "study/replicates.hpp"
#include "study/study_folder.hpp"
#include "study/sweep_folder.hpp"
#include "study/sweep_plots.hpp"
#include "study/sweep_runner.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

struct Shard {
  int index = 1, count = 1;  // this is shard `index` of `count`
};

long whole_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  long v = -1;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError(what + " '" + text + "': expected a whole number");
  return v;
}

// --shard K/N, else SLURM_ARRAY_TASK_ID (counted from SLURM_ARRAY_TASK_MIN, default 0) of
// SLURM_ARRAY_TASK_COUNT, else the whole sweep.
Shard shard_of(const std::string& flag) {
  if (!flag.empty()) {
    const auto slash = flag.find('/');
    if (slash == std::string::npos)
      throw InputError("--shard '" + flag + "': expected K/N, e.g. 2/8");
    const long k = whole_number(flag.substr(0, slash), "--shard K"),
               n = whole_number(flag.substr(slash + 1), "--shard N");
    if (n < 1 || k < 1 || k > n || n > 100000)
      throw InputError("--shard " + flag + ": allowed 1 <= K <= N <= 100000");
    return {static_cast<int>(k), static_cast<int>(n)};
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return {};
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const long first = min ? whole_number(min, "SLURM_ARRAY_TASK_MIN") : 0;
  const long k = whole_number(id, "SLURM_ARRAY_TASK_ID") - first + 1,
             n = whole_number(count, "SLURM_ARRAY_TASK_COUNT");
  if (n < 1 || k < 1 || k > n)
    throw InputError("SLURM_ARRAY_TASK_ID " + std::string(id) + " (minimum " +
                     std::to_string(first) + ") is not one of " + std::to_string(n) + " tasks");
  return {static_cast<int>(k), static_cast<int>(n)};
}

// The tables and plots of every finished job; says which are missing.
void collect(const std::string& dir, const std::vector<SweepCase>& cases,
             const std::vector<SweepAxis>& axes, const std::vector<SweepJob>& jobs,
             const std::vector<std::string>& job_errors, const std::string& title) {
  const std::vector<AngleStatistic> statistics = write_sweep_tables(dir, cases, jobs, job_errors);
  for (const PlotOutcome& p : write_sweep_plots(dir, title, axes, cases, statistics))
    if (!p.rendered) std::printf("warning: %s\n", p.message.c_str());
  int missing = 0;
  std::string first;
  for (const SweepJob& j : jobs)
    if (!fs::exists(fs::path(j.folder) / "result.json") && missing++ < 5)
      first +=
          (first.empty() ? "" : ", ") + cases[j.case_index].id + " seed " + std::to_string(j.seed);
  std::printf("wrote %s/sweep.csv, sweep-mean.csv and the plots", dir.c_str());
  if (missing > 0)
    std::printf("; %d of %zu jobs missing (%s%s): run the sweep (or its shards) again", missing,
                jobs.size(), first.c_str(), missing > 5 ? ", ..." : "");
  std::printf("\n");
}

// --collect DIR: the sweep rebuilt from its sweep.json.
void collect_command(const std::string& dir) {
  const SweepFolder f = load_sweep_folder(dir, "--collect");
  warn_of_sweep_folder(f);
  collect(dir, f.cases, f.axes, f.jobs, {}, f.base.name + ": angle of repose");
}

}  // namespace

void warn_of_sweep_folder(const SweepFolder& f) {
  if (!f.warning.empty()) std::fprintf(stderr, "warning: %s\n", f.warning.c_str());
}

void run_sweep_command(const SweepArgs& a) {
  if (!a.collect.empty()) return collect_command(a.collect);
  if (a.scenario.empty()) throw InputError("sweep: a SCENARIO (or --collect DIR) is needed");
  check_jobs(a.jobs);
  if (!(a.checkpoint_every >= 0) || !std::isfinite(a.checkpoint_every))
    throw InputError("--checkpoint-every " + ValueRange::number_text(a.checkpoint_every) +
                     ": out of range; allowed [0, inf) wall seconds (0: no checkpoints)");
  const Shard shard = shard_of(a.shard);
  const Scenario base = load_scenario(a.scenario, a.overrides);
  std::vector<SweepAxis> axes;
  for (const std::string& v : a.vary) axes.push_back(parse_sweep_axis(v));
  if (!a.mu_s.empty())
    axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_s=" + a.mu_s, "--mu-s"));
  if (!a.mu_r.empty())
    axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_r=" + a.mu_r, "--mu-r"));
  const std::vector<SweepCase> cases = sweep_cases(base, axes);
  replicate_scenarios(base, a.replicates);  // refuses a bad count
  const std::string dir = a.out.empty() ? default_output_folder("sweep-" + base.name) : a.out;
  claim_study_folder(dir, "sweep.json",
                     sweep_definition_json(a.scenario, a.overrides, base, axes, a.replicates),
                     "sweep");

  const std::vector<SweepJob> all = sweep_jobs(dir, cases, a.replicates, base.seed);
  std::vector<SweepJob> jobs;  // this shard's: every count-th from index - 1
  for (std::size_t k = static_cast<std::size_t>(shard.index - 1); k < all.size();
       k += static_cast<std::size_t>(shard.count))
    jobs.push_back(all[k]);
  if (!a.quiet)
    std::printf("repose sweep %s: %zu cases x %d replicates into %s\n", base.name.c_str(),
                cases.size(), a.replicates, dir.c_str());
  const SweepRunSummary s = run_sweep(
      cases, jobs, a.jobs,
      [&](const SweepProgress& p) {
        if (a.quiet) return;
        std::printf("  %s seed %llu: %s  [done %d, running %d, left %d, failed %d, ETA %.0f s]\n",
                    cases[p.job->case_index].id.c_str(),
                    static_cast<unsigned long long>(p.job->seed),
                    p.error.empty() ? (p.resumed ? "ok (continued from its checkpoint)" : "ok")
                                    : ("failed: " + p.error).c_str(),
                    p.done, p.running, p.left, p.failed, p.eta_seconds);
        std::fflush(stdout);
      },
      a.checkpoint_every);
  std::printf("sweep: %d jobs, %d already done, %d run, %d failed\n", s.jobs, s.skipped, s.ran,
              s.failed);
  if (shard.count == 1)
    collect(dir, cases, axes, jobs, s.job_errors, base.name + ": angle of repose");
  else
    std::printf("shard %d/%d done; `repose sweep --collect %s` builds the tables once all are\n",
                shard.index, shard.count, dir.c_str());
  if (s.failed > 0)
    std::printf("warning: %d jobs failed (sweep.csv has their errors); rerun to retry them\n",
                s.failed);
  if (s.failed > 0 && s.failed == s.jobs) throw SimulationError("every job of the sweep failed");
}

void register_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* c = app.add_subcommand("sweep", "Run a scenario over ranges of its keys, resumably");
  c->add_option("scenario", a->scenario, "preset name or scenario .toml");
  c->add_option("--vary", a->vary, "KEY=FROM:TO:STEP, a numeric scenario key over a range");
  c->add_option("--mu-s", a->mu_s, "FROM:TO:STEP for mu_s of the varied pair (sample-base)");
  c->add_option("--mu-r", a->mu_r, "FROM:TO:STEP for mu_r of the varied pair");
  c->add_option("--replicates", a->replicates, "seeds per case")->capture_default_str();
  c->add_option("--set", a->overrides, "override a scenario key, e.g. output.vtk=false");
  c->add_option("--jobs", a->jobs, "runs at a time (0: one per core)")->capture_default_str();
  c->add_option("--out", a->out, "folder (default runs/sweep-<name>-<time>); a rerun resumes");
  c->add_option("--shard", a->shard,
                "K/N: run every N-th job from the K-th (default: SLURM_ARRAY_TASK_ID of "
                "SLURM_ARRAY_TASK_COUNT when set)");
  c->add_option("--collect", a->collect, "build the tables and plots of this sweep folder");
  c->add_flag("--quiet", a->quiet, "no progress lines");
  c->add_option("--checkpoint-every", a->checkpoint_every,
                "SECONDS: each running job keeps a checkpoint beside its folder, written every "
                "SECONDS of wall time and on a stop; a rerun continues it mid-way");
  c->callback(
      [a]() { run_resumable_by_rerun([&] { run_sweep_command(*a); }, a->checkpoint_every > 0); });
}

}  // namespace repose::cli
