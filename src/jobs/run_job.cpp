// One test as a job, fresh or resumed (see run_job.hpp).
#include "jobs/run_job.hpp"

#include <cmath>
#include <filesystem>
#include <memory>

#include "dem/errors.hpp"
#include "dem/value_range.hpp"
#include "io/checkpoint_file.hpp"
#include "io/json_file.hpp"
#include "io/run_folder.hpp"
#include "io/staged_folder.hpp"
#include "io/vtk_writer.hpp"

namespace repose {
namespace {
namespace fs = std::filesystem;

void check_interval(const std::optional<double>& seconds) {
  if (seconds && !(*seconds > 0 && std::isfinite(*seconds)))
    throw InputError("--checkpoint-every " + ValueRange::number_text(*seconds) +
                     ": out of range; allowed (0, inf) wall seconds");
}

RunOptions options_of(const ProgressCallback& progress, double interval, int threads,
                      const StopToken* stop) {
  RunOptions o;
  o.threads = threads;
  o.stop = stop;
  o.progress_interval = interval;
  if (progress)
    o.progress = [progress](const ProgressInfo& p) {
      Progress q;
      q.job = "run";
      q.phase = p.phase;
      q.time = p.time;
      q.phase_time = p.phase_time;
      q.phase_limit = p.phase_limit;
      q.moving = p.moving;
      q.max_speed = p.max_speed;
      q.steps_per_second = p.steps_per_second;
      q.eta_seconds = p.eta_seconds;
      progress(q);
    };
  return o;
}

RunJobResult finished(PileResult&& pile, int threads, const std::string* dir) {
  RunJobResult out;
  std::vector<std::string> image_warnings;
  out.result = dir ? write_run_folder(pile, threads, *dir, image_warnings)
                   : run_result_json(pile, threads, image_warnings);
  out.warnings = pile.warnings;
  out.warnings.insert(out.warnings.end(), image_warnings.begin(), image_warnings.end());
  out.pile = std::move(pile);
  return out;
}

// The run into `folder`, fresh or resumed (`resume`: the checkpoint it continues from).
RunJobResult run_into(const Scenario& s, RunOptions o, StagedFolder& folder,
                      std::optional<CheckpointSchedule> checkpoints, const CheckpointFile* resume) {
  const std::string& out = folder.final_path();
  const std::string& staging = folder.path();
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
    if (!checkpoints)
      throw Interrupted(e.signal(), std::string(e.what()) +
                                        "; nothing is kept (with --checkpoint-every SECONDS a "
                                        "run can be resumed)");
    folder.keep();
    throw Interrupted(e.signal(), std::string(e.what()) + "; the checkpoint is kept in '" +
                                      staging + "': continue with `repose run --resume " + out +
                                      "`");
  } catch (const StateError& e) {
    folder.keep();  // the checkpoint stays for the build that wrote it
    throw InputError("the checkpoint in '" + staging + "' does not fit its scenario (" + e.what() +
                     ")");
  }
  RunJobResult result = finished(std::move(r), o.threads, &staging);
  fs::remove(folder.file(kRunCheckpointName));  // the results replace it
  folder.commit();
  result.folder = out;
  return result;
}

}  // namespace

RunJobResult run_job(const RunSpec& spec) {
  check_interval(spec.checkpoint_every);
  const Scenario s = parse_scenario(spec.scenario.text, spec.scenario.source, spec.overrides);
  RunOptions o = options_of(spec.progress, spec.progress_interval, spec.threads, spec.stop);
  if (!spec.out && !spec.default_folder) {
    if (spec.checkpoint_every)
      throw InputError(
          "--checkpoint-every: a run keeps its checkpoint in its folder; give it --out DIR");
    if (spec.on_start) spec.on_start({s.name, "", "", std::nullopt, std::nullopt, ""});
    try {
      return finished(simulate_pile(s, o), spec.threads, nullptr);
    } catch (const Interrupted& e) {
      throw Interrupted(e.signal(), std::string(e.what()) + "; nothing was written");
    }
  }
  StagedFolder folder(spec.out.value_or(default_output_folder(s.name)), "--out");
  std::optional<CheckpointSchedule> checkpoints;
  if (spec.checkpoint_every) {
    CheckpointFile file;
    file.build = build_id();
    file.scenario_text = spec.scenario.text;
    file.scenario_source = spec.scenario.source;
    file.overrides = spec.overrides;
    file.scenario_json = scenario_to_json(s).dump();
    file.interval_seconds = *spec.checkpoint_every;
    checkpoints.emplace(std::move(file), folder.file(kRunCheckpointName));
  }
  if (spec.on_start)
    spec.on_start(
        {s.name, folder.final_path(), folder.path(), spec.checkpoint_every, std::nullopt, ""});
  return run_into(s, std::move(o), folder, std::move(checkpoints), nullptr);
}

RunJobResult resume_run_job(const ResumeSpec& spec) {
  const std::string& out = spec.out;
  check_interval(spec.checkpoint_every);
  const fs::path dir = output_folder_path(out, "--resume");
  if (fs::exists(dir / "result.json"))
    throw InputError("--resume " + out + ": the run is complete (" +
                     (dir / "result.json").string() + " exists); nothing to resume");
  const std::vector<std::string> staging = staging_folders_with(out, kRunCheckpointName);
  if (staging.empty())
    throw InputError("--resume " + out + ": no checkpoint of that run (no staging folder ." +
                     dir.filename().string() + ".partial-* with " + kRunCheckpointName +
                     " beside '" + out +
                     "'); only a run given --checkpoint-every SECONDS can be resumed");
  const std::string path =
      (fs::path(staging.front()) / kRunCheckpointName).lexically_normal().string();
  const CheckpointFile file = read_checkpoint_file(path);
  if (file.build != build_id())
    throw InputError("the checkpoint '" + path + "' was written by another build of repose (" +
                     file.build + ", this one is " + build_id() +
                     "); its numbers would not continue to the last bit: resume it with the "
                     "build that wrote it, or run the scenario again from the start");
  const Scenario s = parse_scenario(file.scenario_text, file.scenario_source, file.overrides);
  const nlohmann::json saved = nlohmann::json::parse(file.scenario_json);
  if (spec.scenario) {  // given again: it must be the checkpoint's
    const nlohmann::json given = scenario_to_json(load_scenario(*spec.scenario, spec.overrides));
    if (given != saved)
      throw InputError("the checkpoint '" + path + "' is of another scenario: the one given (" +
                       *spec.scenario + " with its --set options) differs from the checkpoint's (" +
                       file.scenario_source + ") at key '" +
                       first_json_difference(saved, given).key +
                       "'; give --resume DIR alone to continue the checkpoint's");
  } else if (!spec.overrides.empty()) {
    throw InputError(
        "--set with --resume: the scenario is the checkpoint's; give it again with "
        "its --set options only to check that it is the same");
  }
  StagedFolder folder(StagedFolder::Adopt{}, dir.string(),
                      fs::path(staging.front()).lexically_normal().string());
  CheckpointFile next = file;
  if (spec.checkpoint_every) next.interval_seconds = *spec.checkpoint_every;
  next.state.clear();
  std::optional<CheckpointSchedule> checkpoints;
  checkpoints.emplace(std::move(next), path);
  if (spec.on_start)
    spec.on_start({s.name, dir.string(), folder.path(), checkpoints->file().interval_seconds,
                   checkpoint_place(file.state), path});
  return run_into(s, options_of(spec.progress, spec.progress_interval, spec.threads, spec.stop),
                  folder, std::move(checkpoints), &file);
}

}  // namespace repose
