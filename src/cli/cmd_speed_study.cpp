// `repose speed-study GROUP --speeds 0.1:0.7:0.1 [--seeds N] [--set k=v]... [--out DIR]
// [--jobs N]`: the lifting-speed study job (jobs/speed_study_job.hpp) with a line per
// finished run and the table of the speeds at the end.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "io/scenario_toml.hpp"
#include "jobs/speed_study_job.hpp"

namespace repose::cli {
namespace {

void print_summary(const SpeedStudyOptions& o, const SpeedStudyResult& r) {
  std::printf(
      "\n  speed (m/s)  runs  mean (deg)  std over seeds  min     max     silhouettes (deg)\n");
  for (const auto& m : r.speeds)
    std::printf("  %10.3f  %4d  %10.2f  %14.2f  %6.2f  %6.2f  %8.2f\n", m.speed, m.runs,
                m.angle_mean, m.angle_std, m.angle_min, m.angle_max, m.image_angle_mean);
  if (std::isfinite(r.spread))
    std::printf(
        "spread (max - min of the means, %.2f-%.2f m/s, %d speeds): %.2f deg (silhouettes %.2f "
        "deg)\n",
        o.band_low, o.band_high, r.speeds_in_band, r.spread, r.image_spread);
  else
    std::printf("spread: none, it needs two speeds in %.2f-%.2f m/s (%d given there)\n", o.band_low,
                o.band_high, r.speeds_in_band);
  if (std::isfinite(r.trend))
    std::printf(
        "trend (least-squares line through the runs, change over %.2f-%.2f m/s): %+.2f +- %.2f "
        "deg (silhouettes %+.2f +- %.2f deg)\n",
        o.band_low, o.band_high, r.trend, r.trend_se, r.image_trend, r.image_trend_se);
  else
    std::printf(
        "trend: none, it needs three runs at two speeds or more in %.2f-%.2f m/s (null in "
        "study.json)\n",
        o.band_low, o.band_high);
}

}  // namespace

void run_speed_study_command(const SpeedStudyArgs& a) {
  SpeedStudySpec spec;
  spec.scenario = a.scenario;
  spec.overrides = a.overrides;
  spec.base = load_scenario(a.scenario, a.overrides);
  spec.options.speeds = parse_speed_list(a.speeds, "--speeds");
  spec.options.seeds = a.seeds;
  spec.options.jobs = a.jobs;
  spec.out = a.out;
  spec.stop = &cli_stop_token();
  spec.on_start = [&](const std::string& folder, std::size_t total, std::size_t already) {
    if (!a.quiet)
      std::printf("repose speed-study %s: %zu speeds x %d seeds = %zu runs, output %s\n",
                  spec.base.name.c_str(), spec.options.speeds.size(), a.seeds, total,
                  folder.c_str());
    if (already > 0)
      std::printf("resuming: %zu of %zu runs already done in %s, %zu to run\n", already, total,
                  folder.c_str(), total - already);
  };
  if (!a.quiet)
    spec.progress = [](const Progress& p) {
      std::printf("  [%d/%d] %s\n", p.done, p.total, p.message.c_str());
      std::fflush(stdout);
    };
  print_speed_study_result(speed_study_job(spec));
}

void print_speed_study_result(const SpeedStudyJobResult& r) {
  print_summary(r.options, r.result);
  if (r.failed)
    std::printf("warning: %d runs failed (see study.json); the same command again retries them\n",
                r.failed);
  if (!r.plot.rendered) std::printf("warning: no plot: %s\n", r.plot.message.c_str());
  std::printf("wrote %s/speed.csv, speed-mean.csv, study.json%s\n", r.folder.c_str(),
              r.plot.rendered ? ", speed.png, speed.svg" : "");
}

void register_speed_study(CLI::App& app) {
  auto a = std::make_shared<SpeedStudyArgs>();
  CLI::App* c = app.add_subcommand(
      "speed-study", "Lifting-speed study: the angle at several lift speeds and seeds");
  c->add_option("scenario", a->scenario, "preset name (see `repose presets`) or scenario .toml")
      ->required();
  c->add_option("--speeds", a->speeds, "START:STOP:STEP or A,B,C in m/s")->capture_default_str();
  c->add_option("--seeds", a->seeds, "seeds per speed (scenario seed, +1, ...)")
      ->capture_default_str();
  c->add_option("--set", a->overrides, "override a scenario key, e.g. pairs.pellet-steel.mu_s=0.55")
      ->allow_extra_args(false);
  c->add_option("--jobs", a->jobs, "runs at a time, one thread each (0: one per core)")
      ->capture_default_str();
  c->add_option("--out", a->out,
                "output folder (default runs/speed-<name>-<timestamp>); a rerun resumes");
  c->add_flag("--quiet", a->quiet, "no line per finished run");
  c->footer(
      "The runs go to DIR/cases/<case>/<seed>/ as they finish: the same command again (same "
      "--out) resumes, running only what is missing; another study into DIR is refused.\n"
      "Exit code 0 when every run succeeded, or when only some failed (a warning names how "
      "many; study.json has their errors); 3 when all runs failed (nothing is written); 2 for "
      "bad input.\n");
  c->callback([a]() { run_resumable_by_rerun([&] { run_speed_study_command(*a); }); });
}

}  // namespace repose::cli
