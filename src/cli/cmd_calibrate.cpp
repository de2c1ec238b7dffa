// `repose calibrate GROUP_OR_SCENARIO [--target A] [--tolerance T] [--from SWEEP_DIR | --budget
// N] [--lab photo.json | --lab IMG... --mm-per-px S] [--replicates N] [--out DIR]`, `repose
// calibrate --all [--from STUDY_SWEEPS]`, and `repose calibrate --report DIR`: the (mu_s, mu_r)
// of the varied pair that reproduce the lab angle, from a sweep or by the adaptive design,
// verified with fresh replicates, into DIR/calibration.json, report.md and the surface plot.
// The folder resumes like a sweep's: its runs stay, the same command again finishes it.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/arg_parsing.hpp"
#include "cli/calibrate_options.hpp"
#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_file.hpp"
#include "study/calibration_report.hpp"
#include "study/group_calibration.hpp"
#include "study/study_folder.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

void print_group(const GroupCalibration& g) {
  const nlohmann::json& j = g.json;
  std::printf("%s: target %.2f +- %.2f deg", j["group"].get<std::string>().c_str(),
              j["target"]["angle"].get<double>(), j["target"]["tolerance"].get<double>());
  if (!j["chosen"].is_object()) {
    std::printf(": no candidate passes the rules\n");
    return;
  }
  std::printf(", chosen mu_s %.3f mu_r %.3f", j["chosen"]["mu_s"].get<double>(),
              j["chosen"]["mu_r"].get<double>());
  const nlohmann::json& v = j["verification"];
  if (v.is_object() && v["mean"].is_number())
    std::printf(", verified %.2f deg [%.2f, %.2f] (n %d, %s)", v["mean"].get<double>(),
                v["ci95"][0].is_number() ? v["ci95"][0].get<double>() : NAN,
                v["ci95"][1].is_number() ? v["ci95"][1].get<double>() : NAN, v["n"].get<int>(),
                v["within_tolerance"].get<bool>() ? "within the tolerance" : "NOT within");
  std::printf("; %d simulations; region %zu of %zu grid points\n", j["simulations"].get<int>(),
              j["region"].size(), j["surface"]["mu_s"].size() * j["surface"]["mu_r"].size());
  for (const auto& w : j["warnings"]) std::printf("  warning: %s\n", w.get<std::string>().c_str());
}

void write_group_files(const GroupCalibration& g) {
  write_file_atomically((fs::path(g.request.dir) / "calibration.json").string(),
                        g.json.dump(2) + "\n");
  for (const PlotOutcome& p :
       write_calibration_report(g.request.dir, g.json, g.request.dir + "/calibration.json"))
    if (!p.rendered) std::printf("warning: %s\n", p.message.c_str());
}

// --report DIR: the report again from calibration.json, no run.
void report_command(const std::string& dir) {
  const std::string file = (fs::path(dir) / "calibration.json").string();
  if (!fs::exists(file))
    throw InputError("--report " + dir + ": no calibration.json (not a calibration folder)");
  const nlohmann::json j = read_json(file);
  if (j.contains("groups")) {
    for (const auto& g : j["groups"]) {
      const std::string sub = (fs::path(dir) / g.value("group", std::string("?"))).string();
      fs::create_directories(sub);
      write_calibration_report(sub, g, file);
    }
    write_calibration_table(dir, j, file);
  } else {
    for (const PlotOutcome& p : write_calibration_report(dir, j, file))
      if (!p.rendered) std::printf("warning: %s\n", p.message.c_str());
  }
  std::printf("wrote %s/report.md\n", dir.c_str());
}

}  // namespace

void run_calibrate_command(const CalibrateArgs& a) {
  if (!a.report.empty()) return report_command(a.report);
  const auto start = std::chrono::steady_clock::now();
  CalibrationPlan plan = plan_calibration(a);  // every refusal happens here, before any run
  const StudyFolderClaim claim =
      claim_study_folder(plan.out, "calibrate.json", plan.definition, "calibration");
  if (!a.quiet)
    std::printf("repose calibrate: %zu group%s into %s\n", plan.requests.size(),
                plan.requests.size() == 1 ? "" : "s", plan.out.c_str());
  const std::vector<GroupCalibration> groups =
      calibrate_groups(plan.requests, [&](const std::string& line) {
        if (a.quiet) return;
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
      });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const GroupCalibration& g : groups) {
    fs::create_directories(g.request.dir);
    write_group_files(g);
  }
  if (a.all) {
    const nlohmann::json all = groups_json(groups, wall);
    write_file_atomically((fs::path(plan.out) / "calibration.json").string(), all.dump(2) + "\n");
    write_calibration_table(plan.out, all, plan.out + "/calibration.json");
  }
  for (const GroupCalibration& g : groups) print_group(g);
  std::printf("wrote %s/calibration.json and report.md (%.0f s)\n", plan.out.c_str(), wall);
  (void)claim;
}

void register_calibrate(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* c = app.add_subcommand(
      "calibrate", "Find the (mu_s, mu_r) of the varied pair that reproduce a lab angle");
  add_calibrate_options(c, *a);
  c->callback([a]() { run_resumable_by_rerun([&] { run_calibrate_command(*a); }); });
}

}  // namespace repose::cli
