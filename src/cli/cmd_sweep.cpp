// `repose sweep SCENARIO --vary KEY=A:B:STEP... [--mu-s A:B:STEP] [--mu-r A:B:STEP]
// [--replicates N] [--set k=v]... [--jobs J] [--out DIR]`: every case of the product as
// one-thread jobs, resumable in DIR (a rerun of the same command runs only what is missing;
// another definition into the same folder is refused), then sweep.csv and sweep-mean.csv.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/scenario_toml.hpp"
#include "study/replicates.hpp"
#include "study/sweep_plots.hpp"
#include "study/sweep_runner.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> vary, overrides;
  std::string mu_s, mu_r;
  int replicates = 1;
  int jobs = 0;
  std::string out;
  bool quiet = false;
};

// The folder's sweep.json: written when new, else it must hold the same definition.
void claim_folder(const std::string& dir, const nlohmann::json& definition) {
  const fs::path file = fs::path(dir) / "sweep.json";
  if (fs::exists(file)) {
    std::ifstream in(file);
    const nlohmann::json held = nlohmann::json::parse(in, nullptr, false);
    if (held != definition)
      throw InputError("--out " + dir + ": holds a different sweep (sweep.json: " + held.dump() +
                       "); give another folder, or the same command as before to resume");
    return;
  }
  if (fs::exists(dir) && !fs::is_empty(dir))
    throw InputError("--out " + dir + ": exists, is not empty and holds no sweep.json");
  fs::create_directories(dir);
  write_file_atomically(file.string(), definition.dump(2) + "\n");
}

void run_sweep_command(const SweepArgs& a) {
  check_jobs(a.jobs);
  const Scenario base = load_scenario(a.scenario, a.overrides);
  std::vector<SweepAxis> axes;
  for (const std::string& v : a.vary) axes.push_back(parse_sweep_axis(v));
  if (!a.mu_s.empty())
    axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_s=" + a.mu_s, "--mu-s"));
  if (!a.mu_r.empty())
    axes.push_back(parse_sweep_axis(varied_pair_prefix(base) + ".mu_r=" + a.mu_r, "--mu-r"));
  const std::vector<SweepCase> cases = sweep_cases(base, axes);
  replicate_scenarios(base, a.replicates);  // refuses a bad count
  const std::string dir = a.out.empty() ? default_output_folder("sweep-" + base.name) : a.out;
  claim_folder(dir, sweep_definition_json(a.scenario, a.overrides, axes, a.replicates, base.seed));

  const std::vector<SweepJob> jobs = sweep_jobs(dir, cases, a.replicates, base.seed);
  if (!a.quiet)
    std::printf("repose sweep %s: %zu cases x %d replicates into %s\n", base.name.c_str(),
                cases.size(), a.replicates, dir.c_str());
  const SweepRunSummary s = run_sweep(cases, jobs, a.jobs, [&](const SweepProgress& p) {
    if (a.quiet) return;
    std::printf("  %s seed %llu: %s  [done %d, running %d, left %d, failed %d, ETA %.0f s]\n",
                cases[p.job->case_index].id.c_str(), static_cast<unsigned long long>(p.job->seed),
                p.error.empty() ? "ok" : ("failed: " + p.error).c_str(), p.done, p.running, p.left,
                p.failed, p.eta_seconds);
    std::fflush(stdout);
  });
  const std::vector<AngleStatistic> statistics = write_sweep_tables(dir, cases, jobs, s.job_errors);
  for (const PlotOutcome& p :
       write_sweep_plots(dir, base.name + ": angle of repose", axes, cases, statistics))
    if (!p.rendered) std::printf("warning: %s\n", p.message.c_str());
  std::printf(
      "sweep: %d jobs, %d already done, %d run, %d failed; wrote %s/sweep.csv and "
      "sweep-mean.csv\n",
      s.jobs, s.skipped, s.ran, s.failed, dir.c_str());
  if (s.failed > 0)
    std::printf("warning: %d jobs failed (sweep.csv has their errors); rerun to retry them\n",
                s.failed);
  if (s.failed > 0 && s.failed == s.jobs) throw SimulationError("every job of the sweep failed");
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* c = app.add_subcommand("sweep", "Run a scenario over ranges of its keys, resumably");
  c->add_option("scenario", a->scenario, "preset name or scenario .toml")->required();
  c->add_option("--vary", a->vary, "KEY=FROM:TO:STEP, a numeric scenario key over a range");
  c->add_option("--mu-s", a->mu_s, "FROM:TO:STEP for mu_s of the varied pair (sample-base)");
  c->add_option("--mu-r", a->mu_r, "FROM:TO:STEP for mu_r of the varied pair");
  c->add_option("--replicates", a->replicates, "seeds per case")->capture_default_str();
  c->add_option("--set", a->overrides, "override a scenario key, e.g. output.vtk=false");
  c->add_option("--jobs", a->jobs, "runs at a time (0: one per core)")->capture_default_str();
  c->add_option("--out", a->out, "folder (default runs/sweep-<name>-<time>); a rerun resumes");
  c->add_flag("--quiet", a->quiet, "no progress lines");
  c->callback([a]() { run_sweep_command(*a); });
}

}  // namespace repose::cli
