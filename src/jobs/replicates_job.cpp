// Replicates as a job (see replicates_job.hpp).
#include "jobs/replicates_job.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_number.hpp"
#include "io/option_text.hpp"
#include "io/run_folder.hpp"
#include "io/scenario_toml.hpp"
#include "io/staged_folder.hpp"

namespace repose {
namespace fs = std::filesystem;

std::string replicate_folder(std::uint64_t seed) {
  return "replicates/" + std::to_string(seed);
}

nlohmann::json angle_statistic_json(const AngleStatistic& a) {
  nlohmann::json values = nlohmann::json::array();
  for (double v : a.values) values.push_back(json_number(v));
  return {{"mean", json_number(a.mean)},
          {"sem", json_number(a.sem)},
          {"seed_std", json_number(a.seed_std)},
          {"n", a.n},
          {"ci95", {json_number(a.ci95_low), json_number(a.ci95_high)}},
          {"values", values}};
}

ReplicatesJobResult replicates_job(const ReplicatesSpec& spec) {
  check_jobs(spec.jobs);
  const Scenario& s = spec.scenario;
  const int n = spec.count;
  replicate_scenarios(s, n);  // refuses a bad count before any folder is made
  std::optional<StagedFolder> folder;
  if (spec.out || spec.default_folder)
    folder.emplace(spec.out.value_or(default_output_folder(s.name)), "--out");
  if (spec.on_start) spec.on_start(folder ? folder->final_path() : "");

  // Each replicate's files are written as it finishes (the calls are serialised). A write
  // that fails (a full disk, say) must not escape the worker thread: it is kept, the other
  // replicates finish, and it is thrown here afterwards (the staging folder then goes).
  ReplicatesJobResult out;
  std::vector<nlohmann::json> results(n);
  std::exception_ptr write_error;
  Progress p;
  p.job = "replicates";
  p.total = n;
  auto on_done = [&](std::size_t k, const RunOutcome& o) {
    ++p.done;
    const std::uint64_t seed = s.seed + k;
    char line[256];
    if (!o.ok) {
      ++p.failed;
      p.message = "seed " + std::to_string(seed) + ": failed: " + o.error;
    } else {
      if (write_error) return;
      std::vector<std::string> image_warnings;
      try {
        if (folder) {
          const fs::path dir = fs::path(folder->path()) / replicate_folder(seed);
          fs::create_directories(dir);
          results[k] = write_run_folder(o.result, 1, dir.string(), image_warnings);
        } else {
          results[k] = run_result_json(o.result, 1, image_warnings);
        }
      } catch (...) {
        write_error = std::current_exception();
        return;
      }
      const double image = json_or_nan(
          results[k]["image"].value("angle", nlohmann::json()).value("mean", nlohmann::json()));
      std::snprintf(line, sizeof line, "seed %llu: %.2f deg (silhouettes %.2f deg), %.1f s",
                    static_cast<unsigned long long>(seed), o.result.measurement.angle_mean, image,
                    o.result.wall_seconds);
      p.message = line;
    }
    if (spec.progress) spec.progress(p);
  };
  try {
    out.statistics = run_replicates(s, n, spec.jobs, on_done, &out.outcomes, spec.stop);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), std::string(e.what()) +
                                      "; nothing is kept: the replicates are written together "
                                      "(repose sweep keeps each finished run)");
  }
  if (write_error) std::rethrow_exception(write_error);
  const ReplicatesResult& r = out.statistics;
  for (const auto& run : r.runs) out.failed += !run.ok;
  if (out.failed == n)
    throw SimulationError("all " + std::to_string(out.failed) +
                          " replicates failed, no results written; the first (seed " +
                          std::to_string(r.runs.front().seed) + "): " + r.runs.front().error);

  nlohmann::json& j = out.result;
  j["scenario"] = scenario_to_json(s);
  j["angle"] = angle_statistic_json(r.angle);
  j["angle"]["method"] = "profile, mean over the directions of each replicate";
  j["image"]["angle"] = angle_statistic_json(r.image_angle);
  j["image"]["angle"]["method"] = "silhouettes' line fit, mean over the views of each replicate";
  j["jobs"] = spec.jobs;
  j["warnings"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const ReplicateRun& run = r.runs[k];
    nlohmann::json row = {{"seed", run.seed}, {"ok", run.ok}};
    if (run.ok) {
      row["angle"] = json_number(run.angle);
      row["image_angle"] = json_number(run.image_angle);
      row["wall_seconds"] = run.wall_seconds;
      row["folder"] = replicate_folder(run.seed);
    } else {
      row["error"] = run.error;
      j["warnings"].push_back("replicate seed " + std::to_string(run.seed) +
                              " failed: " + run.error);
    }
    j["replicates"].push_back(row);
  }
  if (folder) {
    write_file_atomically(folder->file("result.json"), j.dump(2) + "\n");
    folder->commit();
    out.folder = folder->final_path();
  }
  return out;
}

}  // namespace repose
