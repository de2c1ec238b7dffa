// `repose run <preset|file.toml> [--set k=v]... [--out DIR] [--threads N] [--quiet]`:
// one lifting-cylinder test, end to end; with `--replicates N [--jobs J]` the same test with N
// seeds (cli/run_replicates.cpp). Files are written into a staging folder that is renamed to
// DIR at the end (StagedFolder), so a failed run never leaves a half-written result. With
// `--checkpoint-every S` the staging folder also holds the run's last checkpoint, and
// `repose run --resume DIR` continues it there.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/run_args.hpp"
#include "cli/staged_folder.hpp"
#include "cli/stop_signals.hpp"
#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/checkpoint_file.hpp"
#include "io/json_file.hpp"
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

constexpr const char* kCheckpointName = "checkpoint.bin";

// The run itself, fresh or resumed (`resume`: the checkpoint it continues from).
void execute(const RunArgs& a, const Scenario& s, StagedFolder& folder,
             std::optional<CheckpointSchedule> checkpoints, const CheckpointFile* resume) {
  const std::string& out = folder.final_path();
  const std::string& staging = folder.path();
  const bool tty = !a.quiet && isatty(fileno(stdout));
  RunOptions o;
  o.threads = a.threads;
  o.progress_interval = tty ? 0.02 : 0.25;
  if (!a.quiet) o.progress = [tty](const ProgressInfo& p) { print_progress(p, tty); };
  auto particles = std::make_shared<PvdSeries>(staging, "particles");
  auto walls = std::make_shared<PvdSeries>(staging, "walls");
  if (resume) {  // the series as the checkpoint knew them; later frames are written again
    for (const auto& f : resume->particle_frames) particles->add(f.time, f.file, f.part);
    for (const auto& f : resume->wall_frames) walls->add(f.time, f.file, f.part);
    o.resume_state = &resume->state;
  }
  int frame = static_cast<int>(particles->entries().size());
  if (s.output.vtk)
    o.frame = [&](const World& w, const std::string&) {
      write_frame(w, staging, frame++, *particles, *walls);
    };
  if (checkpoints) {
    o.checkpoint_due = [&] { return checkpoints->due(); };
    o.write_checkpoint = [&](const std::string& state) {
      checkpoints->file().particle_frames = particles->entries();
      checkpoints->file().wall_frames = walls->entries();
      checkpoints->write(state);
    };
  }

  PileResult r;
  try {
    r = simulate_pile(s, o);
  } catch (const Interrupted& e) {
    if (tty) std::printf("\n");
    if (!checkpoints)
      throw Interrupted(e.signal(), std::string(e.what()) +
                                        "; nothing is kept (with --checkpoint-every SECONDS a "
                                        "run can be resumed)");
    folder.keep();
    throw Interrupted(e.signal(), std::string(e.what()) + "; the checkpoint is kept in '" +
                                      staging + "': continue with `repose run --resume " + out +
                                      "`");
  } catch (const StateError& e) {
    if (tty) std::printf("\n");
    folder.keep();  // the checkpoint stays for the build that wrote it
    throw InputError("the checkpoint in '" + staging + "' does not fit its scenario (" + e.what() +
                     ")");
  } catch (...) {
    if (tty) std::printf("\n");
    throw;  // the staging folder goes with `folder`
  }
  if (tty) std::printf("\n");
  std::vector<std::string> image_warnings;
  const nlohmann::json result = write_run_folder(r, a.threads, staging, image_warnings);
  std::filesystem::remove(folder.file(kCheckpointName));  // the results replace it
  folder.commit();

  const PileMeasurement& m = r.measurement;
  std::printf("angle of repose (profile method, %s):", s.name.c_str());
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

void check_interval(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds))
    throw InputError("--checkpoint-every " + ValueRange::number_text(seconds) +
                     ": out of range; allowed (0, inf) wall seconds");
}

void run(const RunArgs& a) {
  if (a.checkpoint_every) check_interval(*a.checkpoint_every);
  const ScenarioSource src = read_scenario_source(a.scenario);
  const Scenario s = parse_scenario(src.text, src.source, a.overrides);
  const std::string out = a.out.value_or(default_output_folder(s.name));
  StagedFolder folder(out, "--out");
  std::optional<CheckpointSchedule> checkpoints;
  if (a.checkpoint_every) {
    CheckpointFile file;
    file.build = build_id();
    file.scenario_text = src.text;
    file.scenario_source = src.source;
    file.overrides = a.overrides;
    file.scenario_json = scenario_to_json(s).dump();
    file.interval_seconds = *a.checkpoint_every;
    checkpoints.emplace(std::move(file), folder.file(kCheckpointName));
  }
  if (!a.quiet)
    std::printf("repose run %s: %s, %d threads, output %s%s\n", a.scenario.c_str(), s.name.c_str(),
                a.threads, folder.final_path().c_str(),
                checkpoints
                    ? (", a checkpoint every " + ValueRange::number_text(*a.checkpoint_every) +
                       " s in " + folder.path())
                          .c_str()
                    : "");
  execute(a, s, folder, std::move(checkpoints), nullptr);
}

void resume(const RunArgs& a) {
  namespace fs = std::filesystem;
  const std::string& out = *a.resume;
  if (a.out || a.replicates != 1)
    throw InputError(
        "--resume DIR continues the run that was given --out DIR: give neither --out "
        "nor --replicates with it");
  if (a.checkpoint_every) check_interval(*a.checkpoint_every);
  const fs::path dir = output_folder_path(out, "--resume");
  if (fs::exists(dir / "result.json"))
    throw InputError("--resume " + out + ": the run is complete (" +
                     (dir / "result.json").string() + " exists); nothing to resume");
  const std::vector<std::string> staging = staging_folders_with(out, kCheckpointName);
  if (staging.empty())
    throw InputError("--resume " + out + ": no checkpoint of that run (no staging folder ." +
                     dir.filename().string() + ".partial-* with " + kCheckpointName + " beside '" +
                     out + "'); only a run given --checkpoint-every SECONDS can be resumed");
  const std::string path =
      (fs::path(staging.front()) / kCheckpointName).lexically_normal().string();
  const CheckpointFile file = read_checkpoint_file(path);
  if (file.build != build_id())
    throw InputError("the checkpoint '" + path + "' was written by another build of repose (" +
                     file.build + ", this one is " + build_id() +
                     "); its numbers would not continue to the last bit: resume it with the "
                     "build that wrote it, or run the scenario again from the start");
  const Scenario s = parse_scenario(file.scenario_text, file.scenario_source, file.overrides);
  const nlohmann::json saved = nlohmann::json::parse(file.scenario_json);
  if (!a.scenario.empty()) {  // given again: it must be the checkpoint's
    const nlohmann::json given = scenario_to_json(load_scenario(a.scenario, a.overrides));
    if (given != saved)
      throw InputError("the checkpoint '" + path + "' is of another scenario: the one given (" +
                       a.scenario + " with its --set options) differs from the checkpoint's (" +
                       file.scenario_source + ") at key '" +
                       first_json_difference(saved, given).key +
                       "'; give --resume DIR alone to continue the checkpoint's");
  } else if (!a.overrides.empty()) {
    throw InputError(
        "--set with --resume: the scenario is the checkpoint's; give it again with "
        "its --set options only to check that it is the same");
  }
  StagedFolder folder(StagedFolder::Adopt{}, dir.string(),
                      fs::path(staging.front()).lexically_normal().string());
  CheckpointFile next = file;
  if (a.checkpoint_every) next.interval_seconds = *a.checkpoint_every;
  next.state.clear();
  std::optional<CheckpointSchedule> checkpoints;
  checkpoints.emplace(std::move(next), path);
  const CheckpointPlace at = checkpoint_place(file.state);
  if (!a.quiet)
    std::printf(
        "repose run --resume %s: %s, %d threads, from t = %.4g s (step %ld) in phase "
        "'%s', checkpoint %s\n",
        out.c_str(), s.name.c_str(), a.threads, at.time, at.steps, at.phase.c_str(), path.c_str());
  execute(a, s, folder, std::move(checkpoints), &file);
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
      try {
        run_replicates_command(*a);
      } catch (const Interrupted& e) {
        throw Interrupted(e.signal(), std::string(e.what()) +
                                          "; nothing is kept: the replicates are written "
                                          "together (repose sweep keeps each finished run)");
      }
    else if (a->jobs)
      throw InputError("--jobs sets how many replicates run at a time: give --replicates N > 1");
    else
      run(*a);
  });
}

}  // namespace repose::cli
