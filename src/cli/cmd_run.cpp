// `repose run <preset|file.toml> [--set k=v]... [--out DIR] [--threads N] [--quiet]`:
// one lifting-cylinder test, end to end (the job: jobs/run_job.hpp); with `--replicates N
// [--jobs J]` the same test with N seeds (cli/run_replicates.cpp). With `--checkpoint-every S`
// the staging folder also holds the run's last checkpoint, and `repose run --resume DIR`
// continues it there.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/run_args.hpp"
#include "cli/stop_signals.hpp"
#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/json_number.hpp"
#include "jobs/run_job.hpp"

namespace repose::cli {
namespace {

// The progress line of one run: redrawn in place on a terminal, one per report otherwise.
ProgressCallback progress_printer(bool quiet, bool tty) {
  if (quiet) return {};
  return [tty](const Progress& p) {
    std::printf(
        "%s%-7s t = %6.3f s  phase %5.2f / %.2f s  moving %5d  max speed %.2e m/s  "
        "%.0f steps/s  ETA <= %.0f s%s",
        tty ? "\r" : "", p.phase.c_str(), p.time, p.phase_time, p.phase_limit, p.moving,
        p.max_speed, p.steps_per_second, p.eta_seconds, tty ? "   " : "\n");
    std::fflush(stdout);
  };
}

void print_result(const RunJobResult& r) {
  const PileMeasurement& m = r.pile.measurement;
  const PileResult& p = r.pile;
  std::printf("angle of repose (profile method, %s):", p.scenario.name.c_str());
  for (std::size_t k = 0; k < m.directions.size() && k < kNamedDirections; ++k) {
    const DirectionProfile& d = m.directions[k];
    std::printf("  %s %.2f", d.name.c_str(), d.valid ? d.angle_deg : NAN);
  }
  std::printf(
      "\n  mean %.2f +- %.2f deg (mean over %zu directions, standard error and std %.2f over "
      "the named ones; four "
      "directions %.2f; cone fit %.2f)\n  pile height %.4f m (settled fill %.4f m), base "
      "radius %.4f m\n  %d particles (+%d base), %ld steps, %.2f s simulated, %.1f s wall, "
      "%.3g particle-steps/s\n",
      m.angle_mean, m.angle_sem, m.directions.size(), m.angle_std, m.four_mean, m.cone_angle_deg,
      m.height, p.settled_height, m.base_radius, p.particles, p.base_particles, p.steps,
      p.simulated_seconds, p.wall_seconds, p.particle_steps_per_second);
  const nlohmann::json& image = r.result["image"];
  if (image.contains("angle"))
    std::printf("  image (silhouettes): line fit %.2f deg, bell inflection %.2f deg\n",
                json_or_nan(image["angle"]["mean"]),
                json_or_nan(image["angle"]["gaussian"]["mean"]));
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("wrote %s/result.json\n", r.folder.c_str());
}

// Runs the job with the terminal's progress line, ended before anything else is printed.
template <class Spec, class Job>
void run_printed(const RunArgs& a, Spec spec, Job job) {
  const bool tty = !a.quiet && isatty(fileno(stdout));
  spec.threads = a.threads;
  spec.progress = progress_printer(a.quiet, tty);
  spec.progress_interval = tty ? 0.02 : 0.25;
  spec.stop = &cli_stop_token();
  RunJobResult r;
  try {
    r = job(spec);
  } catch (...) {
    if (tty) std::printf("\n");
    throw;
  }
  if (tty) std::printf("\n");
  print_result(r);
}

void run(const RunArgs& a) {
  RunSpec spec;
  spec.scenario = read_scenario_source(a.scenario);
  spec.overrides = a.overrides;
  spec.out = a.out;
  spec.default_folder = true;
  spec.checkpoint_every = a.checkpoint_every;
  if (!a.quiet)
    spec.on_start = [&](const RunStart& s) {
      std::printf("repose run %s: %s, %d threads, output %s%s\n", a.scenario.c_str(),
                  s.scenario_name.c_str(), a.threads, s.folder.c_str(),
                  s.checkpoint_every
                      ? (", a checkpoint every " + ValueRange::number_text(*s.checkpoint_every) +
                         " s in " + s.staging)
                            .c_str()
                      : "");
    };
  run_printed(a, std::move(spec), run_job);
}

void resume(const RunArgs& a) {
  if (a.out || a.replicates != 1)
    throw InputError(
        "--resume DIR continues the run that was given --out DIR: give neither --out "
        "nor --replicates with it");
  ResumeSpec spec;
  spec.out = *a.resume;
  if (!a.scenario.empty()) spec.scenario = a.scenario;
  spec.overrides = a.overrides;
  spec.checkpoint_every = a.checkpoint_every;
  if (!a.quiet)
    spec.on_start = [&](const RunStart& s) {
      std::printf(
          "repose run --resume %s: %s, %d threads, from t = %.4g s (step %ld) in phase "
          "'%s', checkpoint %s\n",
          spec.out.c_str(), s.scenario_name.c_str(), a.threads, s.resumed_from->time,
          s.resumed_from->steps, s.resumed_from->phase.c_str(), s.checkpoint_file.c_str());
    };
  run_printed(a, std::move(spec), resume_run_job);
}

}  // namespace

void register_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = app.add_subcommand("run", "Run one lifting-cylinder angle-of-repose test");
  c->add_option("scenario", a->scenario,
                "preset name (see `repose presets`) or scenario .toml (with --resume: optional, "
                "checked against the checkpoint's)");
  c->add_option("--set", a->overrides, "override a scenario key, e.g. pairs.pellet-steel.mu_s=0.45")
      ->allow_extra_args(false);  // one key=value per --set; the scenario may follow
  c->add_option("--out", a->out, "output folder (default runs/<name>-<timestamp>)");
  CLI::Option* threads =
      c->add_option("--threads", a->threads, "OpenMP threads of one run")->capture_default_str();
  c->add_option("--replicates", a->replicates,
                "run seeds seed ... seed+N-1 (one thread each) into one folder, with the mean, "
                "standard error and 95 % interval of the angle")
      ->capture_default_str();
  c->add_option("--jobs", a->jobs, "replicates at a time (default: one per core)");
  c->add_flag("--quiet", a->quiet, "no progress display");
  c->add_option("--checkpoint-every", a->checkpoint_every,
                "write the run's whole state every SECONDS of wall time (and on Ctrl-C or "
                "SIGTERM) into its staging folder, so that --resume can continue it");
  c->add_option("--resume", a->resume,
                "continue the run that was given --out DIR from its last checkpoint; it ends as "
                "the uninterrupted run would have, on any --threads");
  c->footer(
      "With --replicates N > 1: each replicate's files under DIR/replicates/<seed>/, and "
      "DIR/result.json with the statistics. Exit code 0 when every replicate succeeded, or "
      "when only some failed (a warning names how many); 3 when all failed (nothing is "
      "written); 2 for bad input.\n");
  c->callback([a, threads]() {
    a->threads_given = threads->count() > 0;
    catch_stop_signals();
    if (a->resume)
      resume(*a);
    else if (a->scenario.empty())
      throw InputError("repose run: give a scenario (a preset or a .toml file), or --resume DIR");
    else if (a->checkpoint_every && a->replicates != 1)
      throw InputError(
          "--checkpoint-every is for one run; replicates resume by rerunning a sweep "
          "(repose sweep)");
    else if (a->replicates != 1)
      run_replicates_command(*a);
    else if (a->jobs)
      throw InputError("--jobs sets how many replicates run at a time: give --replicates N > 1");
    else
      run(*a);
  });
}

}  // namespace repose::cli
