// `repose study [--out DIR] [--groups G,...] [--mu-s A:B:STEP] [--mu-r A:B:STEP] [--replicates N]
// [--speeds ...] [--seeds N] [--no-speed-study] [--tolerance T] [--verification-replicates N]
// [--set k=v]... [--jobs J]`: the whole study in one folder. The friction sweep of every group
// into DIR/sweeps/<group>/, the lifting-speed study into DIR/speed-study/, the calibration of
// every group from its sweep into DIR/calibration/ and DIR/report.md over all of it. Each part
// is the command of its own name run into its folder, so the same command again resumes
// wherever the study stopped; DIR/study.json refuses another study into DIR.
#include <cstdio>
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
#include "io/json_file.hpp"
#include "io/scenario_toml.hpp"
#include "study/replicates.hpp"
#include "study/speed_study.hpp"
#include "study/study_data.hpp"
#include "study/study_folder.hpp"
#include "study/study_report.hpp"
#include "study/sweep_definition.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

struct StudyArgs {
  std::string out;
  std::vector<std::string> groups;  // default: the seven
  std::string mu_s = study::kSweepMuS, mu_r = study::kSweepMuR;
  int replicates = 3;
  std::string speeds = study::kSpeedStudySpeeds;
  int seeds = 3;
  bool no_speed_study = false;
  std::string tolerance = "1.0", verification_replicates = "10";
  std::vector<std::string> overrides;
  int jobs = 0;
  bool quiet = false;
};

std::vector<std::string> speed_study_overrides(const StudyArgs& a) {
  const std::string pair = varied_pair_prefix(load_scenario(study::kSpeedStudyGroup, {}));
  std::vector<std::string> o = a.overrides;
  o.push_back(pair + ".mu_s=" + std::to_string(study::kSpeedStudyMuS));
  o.push_back(pair + ".mu_r=" + std::to_string(study::kSpeedStudyMuR));
  return o;
}

CalibrateArgs calibrate_args(const StudyArgs& a, const std::string& dir) {
  CalibrateArgs c;
  c.all = true;
  c.groups = a.groups;
  c.from = (fs::path(dir) / "sweeps").string();
  c.tolerance = a.tolerance;
  c.replicates = a.verification_replicates;
  c.jobs = a.jobs;
  c.out = (fs::path(dir) / "calibration").string();
  c.quiet = a.quiet;
  return c;
}

// Every refusal of the parts, before the first run: each group's sweep cases, the speed
// study's plan and the calibration's options (checked as an adaptive plan, which needs no
// sweep on disk).
void check_study(const StudyArgs& a, const std::string& dir) {
  check_jobs(a.jobs);
  // First, as it also refuses a group the study does not have.
  CalibrateArgs c = calibrate_args(a, dir);
  c.from.clear();
  c.budget = "100000";
  c.overrides = a.overrides;
  plan_calibration(c);
  for (const std::string& g : a.groups) {
    const Scenario base = load_scenario(g, a.overrides);
    const std::string pair = varied_pair_prefix(base);
    sweep_cases(base, {parse_sweep_axis(pair + ".mu_s=" + a.mu_s, "--mu-s"),
                       parse_sweep_axis(pair + ".mu_r=" + a.mu_r, "--mu-r")});
    replicate_scenarios(base, a.replicates);
  }
  if (!a.no_speed_study) {
    SpeedStudyOptions o;
    o.speeds = parse_speed_list(a.speeds, "--speeds");
    o.seeds = a.seeds;
    plan_speed_study(load_scenario(study::kSpeedStudyGroup, speed_study_overrides(a)), o,
                     (fs::path(dir) / "speed-study").string());
  }
}

std::string command_line(const StudyArgs& a, const std::string& dir) {
  std::string s = "repose study --out " + dir + " --groups ";
  for (std::size_t k = 0; k < a.groups.size(); ++k) s += (k ? "," : "") + a.groups[k];
  s += " --mu-s " + a.mu_s + " --mu-r " + a.mu_r + " --replicates " + std::to_string(a.replicates);
  if (a.no_speed_study)
    s += " --no-speed-study";
  else
    s += " --speeds " + a.speeds + " --seeds " + std::to_string(a.seeds);
  s += " --tolerance " + a.tolerance + " --verification-replicates " + a.verification_replicates;
  for (const std::string& o : a.overrides) s += " --set " + o;
  return s;
}

void run_study_command(StudyArgs a) {
  if (a.groups.empty())
    for (const study::Group& g : study::groups()) a.groups.push_back(g.name);
  const std::string dir =
      output_folder_path(a.out.empty() ? default_output_folder("study") : a.out, "--out").string();
  check_study(a, dir);
  nlohmann::json definition = {{"command", "study"},
                               {"groups", a.groups},
                               {"mu_s", a.mu_s},
                               {"mu_r", a.mu_r},
                               {"replicates", a.replicates},
                               {"speed_study", !a.no_speed_study},
                               {"speeds", a.speeds},
                               {"seeds", a.seeds},
                               {"tolerance", a.tolerance},
                               {"verification_replicates", a.verification_replicates},
                               {"set", a.overrides}};
  claim_study_folder(dir, "study.json", definition, "study");
  auto step = [&](const std::string& what) {
    std::printf("\n== repose study: %s\n", what.c_str());
    std::fflush(stdout);
  };
  for (std::size_t k = 0; k < a.groups.size(); ++k) {
    step("sweep " + std::to_string(k + 1) + " of " + std::to_string(a.groups.size()) + ", " +
         a.groups[k]);
    SweepArgs s;
    s.scenario = a.groups[k];
    s.mu_s = a.mu_s;
    s.mu_r = a.mu_r;
    s.replicates = a.replicates;
    s.overrides = a.overrides;
    s.jobs = a.jobs;
    s.out = (fs::path(dir) / "sweeps" / a.groups[k]).string();
    s.quiet = a.quiet;
    run_sweep_command(s);
  }
  if (!a.no_speed_study) {
    step("lifting-speed study");
    SpeedStudyArgs s;
    s.scenario = study::kSpeedStudyGroup;
    s.overrides = speed_study_overrides(a);
    s.speeds = a.speeds;
    s.seeds = a.seeds;
    s.jobs = a.jobs;
    s.out = (fs::path(dir) / "speed-study").string();
    s.quiet = a.quiet;
    run_speed_study_command(s);
  }
  step("calibration of every group from its sweep");
  run_calibrate_command(calibrate_args(a, dir));

  StudyReportInput report;
  report.dir = dir;
  report.groups = a.groups;
  report.calibration = read_json((fs::path(dir) / "calibration" / "calibration.json").string());
  report.speed_study = !a.no_speed_study;
  report.command = command_line(a, dir);
  write_study_report(report);
  std::printf("\nwrote %s/report.md\n", dir.c_str());
}

}  // namespace

void register_study(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* c = app.add_subcommand(
      "study",
      "The whole study: every group's friction sweep, the lifting-speed study and the "
      "calibration, into one folder");
  c->add_option("--out", a->out, "folder (default runs/study-<time>); a rerun resumes");
  c->add_option("--groups", a->groups, "only these groups, e.g. P-P,P-Steel (default: all seven)")
      ->delimiter(',');
  c->add_option("--mu-s", a->mu_s, "FROM:TO:STEP of the varied pair's mu_s")->capture_default_str();
  c->add_option("--mu-r", a->mu_r, "FROM:TO:STEP of its mu_r")->capture_default_str();
  c->add_option("--replicates", a->replicates, "seeds per sweep case")->capture_default_str();
  c->add_option("--speeds", a->speeds, "the lifting-speed study's speeds, m/s")
      ->capture_default_str();
  c->add_option("--seeds", a->seeds, "seeds per speed")->capture_default_str();
  c->add_flag("--no-speed-study", a->no_speed_study, "leave out the lifting-speed study");
  c->add_option("--tolerance", a->tolerance, "degrees, > 0")->capture_default_str();
  c->add_option("--verification-replicates", a->verification_replicates,
                "fresh replicates of each group's verification, in [2, 1000]")
      ->capture_default_str();
  c->add_option("--set", a->overrides, "override a scenario key in every run");
  c->add_option("--jobs", a->jobs, "runs at a time (0: one per core)")->capture_default_str();
  c->add_flag("--quiet", a->quiet, "no progress lines");
  c->footer(
      "The sweeps go to DIR/sweeps/<group>/, the lifting-speed study to DIR/speed-study/, the "
      "calibration to DIR/calibration/ and the report to DIR/report.md. The same command again "
      "resumes; another study into DIR is refused. Exit 2 for bad input (nothing runs), 3 when "
      "every run of a part failed.\n");
  c->callback([a]() { run_resumable_by_rerun([&] { run_study_command(*a); }); });
}

}  // namespace repose::cli
