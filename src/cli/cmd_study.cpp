// `repose study [--out DIR] [--groups G,...] [--mu-s A:B:STEP] [--mu-r A:B:STEP] [--replicates N]
// [--speeds ...] [--seeds N] [--no-speed-study] [--tolerance T] [--verification-replicates N]
// [--set k=v]... [--jobs J]`: the whole study in one folder. The friction sweep of every group
// into DIR/sweeps/<group>/, the lifting-speed study into DIR/speed-study/, the calibration of
// every group from its sweep into DIR/calibration/ and DIR/report.md over all of it. Each part
// is the command of its own name run into its folder, so the same command again resumes
// wherever the study stopped; DIR/study.json refuses another study into DIR. The job is
// jobs/study_job.hpp; this prints its lines and, at the end, each part's summary.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "io/option_text.hpp"
#include "jobs/study_job.hpp"

namespace repose::cli {
namespace {

struct StudyArgs {
  std::string out;
  std::vector<std::string> groups;  // default: the seven
  std::string mu_s = study::kSweepMuS, mu_r = study::kSweepMuR;
  int replicates = 3;
  std::string speeds = study::kSpeedStudySpeeds;
  int seeds = 3;
  bool no_speed_study = false;
  bool consistent = false;
  std::string tolerance = "1.0", verification_replicates = "10";
  std::vector<std::string> overrides;
  int jobs = 0;
  bool quiet = false;
};

void run_study_command(const StudyArgs& a) {
  StudySpec spec;
  if (!a.out.empty()) spec.out = a.out;
  spec.groups = a.groups;
  spec.mu_s = a.mu_s;
  spec.mu_r = a.mu_r;
  spec.replicates = a.replicates;
  spec.speeds = a.speeds;
  spec.seeds = a.seeds;
  spec.speed_study = !a.no_speed_study;
  spec.consistent = a.consistent;
  spec.tolerance = option_number("--tolerance", a.tolerance, "degrees");
  spec.verification_replicates = static_cast<int>(
      option_whole("--verification-replicates", a.verification_replicates, 2, 1000));
  spec.overrides = a.overrides;
  spec.jobs = a.jobs;
  spec.stop = &cli_stop_token();
  spec.progress = [quiet = a.quiet](const Progress& p) {
    if (p.job == "study")
      std::printf("\n== repose study: %s\n", p.message.c_str());
    else if (!quiet)
      std::printf("  %s\n", p.message.c_str());
    std::fflush(stdout);
  };
  const StudyJobResult r = study_job(spec);
  std::printf("\n== repose study: summary\n");
  for (const SweepJobResult& s : r.sweeps) print_sweep_result(s, {});
  if (r.speed_study) print_speed_study_result(*r.speed_study);
  print_calibration_result(r.calibration);
  std::printf("\nwrote %s\n", r.report.c_str());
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
  c->add_flag("--consistent", a->consistent,
              "calibrate one set of pairs with which every group reproduces its lab angle "
              "(calibrate --all --consistent), from the sweeps");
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
