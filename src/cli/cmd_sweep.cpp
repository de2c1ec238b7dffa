// `repose sweep SCENARIO --vary KEY=A:B:STEP... [--mu-s A:B:STEP] [--mu-r A:B:STEP]
// [--replicates N] [--set k=v]... [--jobs J] [--out DIR] [--shard K/N]` and `repose sweep
// --collect DIR`: the sweep job (jobs/sweep_job.hpp) with a line per finished run.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "dem/errors.hpp"
#include "io/option_text.hpp"
#include "io/scenario_toml.hpp"
#include "jobs/sweep_job.hpp"

namespace repose::cli {
namespace {

void print_collected(const SweepJobResult& r) {
  for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %s/sweep.csv, sweep-mean.csv and the plots", r.folder.c_str());
  if (r.missing > 0)
    std::printf("; %d of %zu jobs missing (%s): run the sweep (or its shards) again", r.missing,
                r.jobs.size(), r.missing_list.c_str());
  std::printf("\n");
}

}  // namespace

void run_sweep_command(const SweepArgs& a) {
  if (!a.collect.empty()) {
    const SweepJobResult r = collect_sweep(a.collect);
    if (!r.folder_warning.empty()) std::fprintf(stderr, "warning: %s\n", r.folder_warning.c_str());
    print_collected(r);
    return;
  }
  if (a.scenario.empty()) throw InputError("sweep: a SCENARIO (or --collect DIR) is needed");
  check_jobs(a.jobs);
  SweepSpec spec;
  spec.shard = sweep_shard(a.shard);
  spec.scenario = a.scenario;
  spec.overrides = a.overrides;
  spec.base = load_scenario(a.scenario, a.overrides);
  spec.vary = a.vary;
  spec.mu_s = a.mu_s;
  spec.mu_r = a.mu_r;
  spec.replicates = a.replicates;
  spec.jobs = a.jobs;
  if (!a.out.empty()) spec.out = a.out;
  spec.checkpoint_every = a.checkpoint_every;
  spec.stop = &cli_stop_token();
  if (!a.quiet) {
    spec.on_start = [&](const std::string& folder, std::size_t cases) {
      std::printf("repose sweep %s: %zu cases x %d replicates into %s\n", spec.base.name.c_str(),
                  cases, a.replicates, folder.c_str());
    };
    spec.progress = [](const Progress& p) {
      std::printf("  %s\n", p.message.c_str());
      std::fflush(stdout);
    };
  }
  print_sweep_result(sweep_job(spec), spec.shard);
}

void print_sweep_result(const SweepJobResult& r, const SweepShard& shard) {
  const SweepRunSummary& s = r.summary;
  std::printf("sweep: %d jobs, %d already done, %d run, %d failed\n", s.jobs, s.skipped, s.ran,
              s.failed);
  if (r.collected)
    print_collected(r);
  else
    std::printf("shard %d/%d done; `repose sweep --collect %s` builds the tables once all are\n",
                shard.index, shard.count, r.folder.c_str());
  if (s.failed > 0)
    std::printf("warning: %d jobs failed (sweep.csv has their errors); rerun to retry them\n",
                s.failed);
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
