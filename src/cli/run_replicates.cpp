// `repose run SCENARIO --replicates N [--jobs J]`: the replicates job (jobs/replicates_job.hpp)
// with a line per finished replicate and the statistics at the end.
#include <cstdio>
#include <string>

#include "cli/run_args.hpp"
#include "cli/stop_signals.hpp"
#include "dem/errors.hpp"
#include "io/option_text.hpp"
#include "io/scenario_toml.hpp"
#include "jobs/replicates_job.hpp"

namespace repose::cli {
namespace {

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
  ReplicatesSpec spec;
  spec.scenario = load_scenario(a.scenario, a.overrides);
  spec.count = a.replicates;
  spec.jobs = a.jobs.value_or(0);
  spec.out = a.out;
  spec.default_folder = true;
  spec.stop = &cli_stop_token();
  const Scenario& s = spec.scenario;
  if (!a.quiet) {
    spec.on_start = [&](const std::string& folder) {
      std::printf("repose run %s: %s, %d replicates (seeds %llu to %llu), output %s\n",
                  a.scenario.c_str(), s.name.c_str(), a.replicates,
                  static_cast<unsigned long long>(s.seed),
                  static_cast<unsigned long long>(s.seed + a.replicates - 1), folder.c_str());
    };
    spec.progress = [](const Progress& p) {
      std::printf("  [%d/%d] %s\n", p.done, p.total, p.message.c_str());
      std::fflush(stdout);
    };
  }
  const ReplicatesJobResult r = replicates_job(spec);
  std::printf("angle of repose over %d replicates (%s):\n", a.replicates, s.name.c_str());
  print_statistic("profile method", r.statistics.angle);
  print_statistic("silhouettes", r.statistics.image_angle);
  if (r.failed) std::printf("warning: %d replicates failed (see result.json)\n", r.failed);
  std::printf("wrote %s/result.json and replicates/<seed>/\n", r.folder.c_str());
}

}  // namespace repose::cli
