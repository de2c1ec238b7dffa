// `repose run <preset|file.toml> [--set k=v]... [--out DIR] [--threads N] [--quiet]`:
// one lifting-cylinder test, end to end; with `--replicates N [--jobs J]` the same test with N
// seeds (cli/run_replicates.cpp). Files are written into a staging folder that is renamed to
// DIR at the end (StagedFolder), so a failed run never leaves a half-written result.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_args.hpp"
#include "cli/staged_folder.hpp"
#include "dem/errors.hpp"
#include "io/run_folder.hpp"
#include "io/scenario_toml.hpp"
#include "io/vtk_writer.hpp"
#include "pile/protocol.hpp"

namespace repose::cli {
namespace {

void print_progress(const ProgressInfo& p, bool tty) {
  std::printf(
      "%s%-7s t = %6.3f s  phase %5.2f / %.2f s  moving %5d  max speed %.2e m/s  "
      "%.0f steps/s  ETA <= %.0f s%s",
      tty ? "\r" : "", p.phase.c_str(), p.time, p.phase_time, p.phase_limit, p.moving, p.max_speed,
      p.steps_per_second, p.eta_seconds, tty ? "   " : "\n");
  std::fflush(stdout);
}

void run(const RunArgs& a) {
  const Scenario s = load_scenario(a.scenario, a.overrides);
  StagedFolder folder(a.out.value_or(default_output_folder(s.name)), "--out");
  const std::string& out = folder.final_path();
  const std::string& staging = folder.path();

  const bool tty = !a.quiet && isatty(fileno(stdout));
  RunOptions o;
  o.threads = a.threads;
  o.progress_interval = tty ? 0.02 : 0.25;
  if (!a.quiet) o.progress = [tty](const ProgressInfo& p) { print_progress(p, tty); };
  int frame = 0;
  auto particles = std::make_shared<PvdSeries>(staging, "particles");
  auto walls = std::make_shared<PvdSeries>(staging, "walls");
  if (s.output.vtk)
    o.frame = [&](const World& w, const std::string&) {
      write_frame(w, staging, frame++, *particles, *walls);
    };
  if (!a.quiet)
    std::printf("repose run %s: %s, %d threads, output %s\n", a.scenario.c_str(), s.name.c_str(),
                a.threads, out.c_str());

  PileResult r;
  try {
    r = simulate_pile(s, o);
  } catch (...) {
    if (tty) std::printf("\n");
    throw;  // the staging folder goes with `folder`
  }
  if (tty) std::printf("\n");
  std::vector<std::string> image_warnings;
  const nlohmann::json result = write_run_folder(r, a.threads, staging, image_warnings);
  folder.commit();

  const PileMeasurement& m = r.measurement;
  std::printf("angle of repose (profile method, %s):", s.name.c_str());
  for (const auto& d : m.directions)
    std::printf("  %s %.2f", d.name.c_str(), d.valid ? d.angle_deg : NAN);
  std::printf(
      "\n  mean %.2f +- %.2f deg (standard error over the %zu directions, std %.2f; four "
      "directions %.2f; cone fit %.2f)\n  pile height %.4f m (settled fill %.4f m), base "
      "radius %.4f m\n  %d particles (+%d base), %ld steps, %.2f s simulated, %.1f s wall, "
      "%.3g particle-steps/s\n",
      m.angle_mean, m.angle_sem, m.directions.size(), m.angle_std, m.four_mean, m.cone_angle_deg,
      m.height, r.settled_height, m.base_radius, r.particles, r.base_particles, r.steps,
      r.simulated_seconds, r.wall_seconds, r.particle_steps_per_second);
  if (result["image"].contains("angle"))
    std::printf("  image (silhouettes): line fit %.2f deg, bell inflection %.2f deg\n",
                result["image"]["angle"]["mean"].is_number()
                    ? result["image"]["angle"]["mean"].get<double>()
                    : NAN,
                result["image"]["angle"]["gaussian"]["mean"].is_number()
                    ? result["image"]["angle"]["gaussian"]["mean"].get<double>()
                    : NAN);
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  for (const auto& w : image_warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("wrote %s/result.json\n", out.c_str());
}

}  // namespace

void register_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* c = app.add_subcommand("run", "Run one lifting-cylinder angle-of-repose test");
  c->add_option("scenario", a->scenario, "preset name (see `repose presets`) or scenario .toml")
      ->required();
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
  c->footer(
      "With --replicates N > 1: each replicate's files under DIR/replicates/<seed>/, and "
      "DIR/result.json with the statistics. Exit code 0 when every replicate succeeded, or "
      "when only some failed (a warning names how many); 3 when all failed (nothing is "
      "written); 2 for bad input.\n");
  c->callback([a, threads]() {
    a->threads_given = threads->count() > 0;
    if (a->replicates != 1)
      run_replicates_command(*a);
    else if (a->jobs)
      throw InputError("--jobs sets how many replicates run at a time: give --replicates N > 1");
    else
      run(*a);
  });
}

}  // namespace repose::cli
