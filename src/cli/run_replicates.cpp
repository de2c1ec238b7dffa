// `repose run SCENARIO --replicates N [--jobs J]`: the test with seeds seed ... seed+N-1 as
// one-thread jobs filling the cores, each replicate's files under DIR/replicates/<seed>/, and
// DIR/result.json with the angle's statistics over the replicates.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "cli/arg_parsing.hpp"
#include "cli/run_args.hpp"
#include "cli/staged_folder.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_number.hpp"
#include "io/run_folder.hpp"
#include "io/scenario_toml.hpp"
#include "study/replicates.hpp"

namespace repose::cli {
namespace {

nlohmann::json statistic_json(const AngleStatistic& a) {
  nlohmann::json values = nlohmann::json::array();
  for (double v : a.values) values.push_back(json_number(v));
  return {{"mean", json_number(a.mean)},
          {"sem", json_number(a.sem)},
          {"seed_std", json_number(a.seed_std)},
          {"n", a.n},
          {"ci95", {json_number(a.ci95_low), json_number(a.ci95_high)}},
          {"values", values}};
}

std::string folder_of(std::uint64_t seed) {
  return "replicates/" + std::to_string(seed);
}

void print_statistic(const char* what, const AngleStatistic& a) {
  if (a.n >= 2)
    std::printf(
        "  %s: mean %.2f deg, 95 %% interval [%.2f, %.2f] (sem %.2f, seed std %.2f, n %d)\n", what,
        a.mean, a.ci95_low, a.ci95_high, a.sem, a.seed_std, a.n);
  else
    std::printf("  %s: %.2f deg from %d replicate(s): no interval without two\n", what, a.mean,
                a.n);
}

}  // namespace

void run_replicates_command(const RunArgs& a) {
  if (a.threads_given)
    throw InputError(
        "--threads sets the threads of one run; replicates run one thread each, --jobs at a "
        "time");
  const int jobs = a.jobs.value_or(0);
  check_jobs(jobs);
  const Scenario s = load_scenario(a.scenario, a.overrides);
  replicate_scenarios(s, a.replicates);  // refuses a bad count before any folder is made
  StagedFolder folder(a.out.value_or(default_output_folder(s.name)), "--out");
  const std::string& out = folder.final_path();
  if (!a.quiet)
    std::printf("repose run %s: %s, %d replicates (seeds %llu to %llu), output %s\n",
                a.scenario.c_str(), s.name.c_str(), a.replicates,
                static_cast<unsigned long long>(s.seed),
                static_cast<unsigned long long>(s.seed + a.replicates - 1), out.c_str());

  // Each replicate's files are written as it finishes (the calls are serialised). A write
  // that fails (a full disk, say) must not escape the worker thread: it is kept, the other
  // replicates finish, and it is thrown here afterwards (the staging folder then goes).
  namespace fs = std::filesystem;
  int finished = 0;
  std::exception_ptr write_error;
  std::vector<std::vector<std::string>> image_warnings(a.replicates);
  auto on_done = [&](std::size_t k, const RunOutcome& o) {
    ++finished;
    const std::uint64_t seed = s.seed + k;
    if (!o.ok) {
      if (!a.quiet)
        std::printf("  [%d/%d] seed %llu: failed: %s\n", finished, a.replicates,
                    static_cast<unsigned long long>(seed), o.error.c_str());
      std::fflush(stdout);
      return;
    }
    if (write_error) return;
    nlohmann::json result;
    try {
      const fs::path dir = fs::path(folder.path()) / folder_of(seed);
      fs::create_directories(dir);
      result = write_run_folder(o.result, 1, dir.string(), image_warnings[k]);
    } catch (...) {
      write_error = std::current_exception();
      return;
    }
    if (a.quiet) return;
    const auto& image = result["image"];
    const bool has_image = image.contains("angle") && image["angle"]["mean"].is_number();
    std::printf("  [%d/%d] seed %llu: %.2f deg (silhouettes %.2f deg), %.1f s\n", finished,
                a.replicates, static_cast<unsigned long long>(seed),
                o.result.measurement.angle_mean,
                has_image ? image["angle"]["mean"].get<double>() : NAN, o.result.wall_seconds);
    std::fflush(stdout);
  };
  const ReplicatesResult r = run_replicates(s, a.replicates, jobs, on_done);
  if (write_error) std::rethrow_exception(write_error);

  int failed = 0;
  for (const auto& run : r.runs) failed += !run.ok;
  if (failed == a.replicates)
    throw SimulationError("all " + std::to_string(failed) +
                          " replicates failed, no results written; the first (seed " +
                          std::to_string(r.runs.front().seed) + "): " + r.runs.front().error);

  nlohmann::json j;
  j["scenario"] = scenario_to_json(s);
  j["angle"] = statistic_json(r.angle);
  j["angle"]["method"] = "profile, mean over the directions of each replicate";
  j["image"]["angle"] = statistic_json(r.image_angle);
  j["image"]["angle"]["method"] = "silhouettes' line fit, mean over the views of each replicate";
  j["jobs"] = jobs;
  j["warnings"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const ReplicateRun& run = r.runs[k];
    nlohmann::json row = {{"seed", run.seed}, {"ok", run.ok}};
    if (run.ok) {
      row["angle"] = json_number(run.angle);
      row["image_angle"] = json_number(run.image_angle);
      row["wall_seconds"] = run.wall_seconds;
      row["folder"] = folder_of(run.seed);
    } else {
      row["error"] = run.error;
      j["warnings"].push_back("replicate seed " + std::to_string(run.seed) +
                              " failed: " + run.error);
    }
    j["replicates"].push_back(row);
  }
  write_file_atomically(folder.file("result.json"), j.dump(2) + "\n");
  folder.commit();

  std::printf("angle of repose over %d replicates (%s):\n", a.replicates, s.name.c_str());
  print_statistic("profile method", r.angle);
  print_statistic("silhouettes", r.image_angle);
  if (failed) std::printf("warning: %d replicates failed (see result.json)\n", failed);
  std::printf("wrote %s/result.json and replicates/<seed>/\n", out.c_str());
}

}  // namespace repose::cli
