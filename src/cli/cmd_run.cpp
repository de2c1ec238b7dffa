// `repose run <preset|file.toml> [--set k=v]... [--out DIR] [--threads N] [--quiet]`:
// one lifting-cylinder test, end to end. Files are written into a staging folder that is
// renamed to DIR at the end (StagedFolder), so a failed run never leaves a half-written result.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/result_files.hpp"
#include "io/run_image_files.hpp"
#include "io/scenario_toml.hpp"
#include "io/vtk_writer.hpp"
#include "measure/measurement_json.hpp"
#include "pile/protocol.hpp"

namespace repose::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::optional<std::string> out;  // unset: the default; --out "" is refused, not the default
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
};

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
  nlohmann::json result = result_to_json(r, a.threads);
  std::vector<std::string> image_warnings;
  result["image"] = write_run_images(r, staging, image_warnings);  // the silhouettes
  for (const auto& w : image_warnings) result["warnings"].push_back(w);
  write_file_atomically(staging + "/result.json", result.dump(2) + "\n");
  write_file_atomically(staging + "/profile.csv", profile_csv(r.measurement));
  write_file_atomically(staging + "/final.csv", final_csv(r));
  folder.commit();

  const PileMeasurement& m = r.measurement;
  std::printf("angle of repose (profile method, %s):", s.name.c_str());
  for (const auto& d : m.directions)
    std::printf("  %s %.2f", d.name.c_str(), d.valid ? d.angle_deg : NAN);
  std::printf(
      "\n  mean %.2f +- %.2f deg (cone fit %.2f deg), pile height %.4f m, base radius "
      "%.4f m\n  %d particles (+%d base), %ld steps, %.2f s simulated, %.1f s wall, "
      "%.3g particle-steps/s\n",
      m.angle_mean, m.angle_std, m.cone_angle_deg, m.height, m.base_radius, r.particles,
      r.base_particles, r.steps, r.simulated_seconds, r.wall_seconds, r.particle_steps_per_second);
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
  c->add_option("--threads", a->threads, "OpenMP threads")->capture_default_str();
  c->add_flag("--quiet", a->quiet, "no progress display");
  c->callback([a]() { run(*a); });
}

}  // namespace repose::cli
