// `repose speed-study GROUP --speeds 0.1:0.7:0.1 [--seeds N] [--set k=v]... [--out DIR]
// [--jobs N]`: the lifting-speed study, run as a sweep over protocol.lift_speed and so
// resumable in DIR (the same command again runs only what is missing; another study into the
// same folder is refused, DIR/sweep.json holding the definition). Each run's files land in
// DIR/cases/<case-id>/<seed>/. Prints a table, writes DIR/speed.csv (one row per run),
// DIR/speed-mean.csv (one row per speed), DIR/study.json and the plot speed.png/.svg with its
// gnuplot script.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "cli/staged_folder.hpp"
#include "cli/stop_signals.hpp"
#include "cli/study_commands.hpp"
#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/gnuplot_plot.hpp"
#include "io/json_number.hpp"
#include "io/number_text.hpp"
#include "io/scenario_toml.hpp"
#include "study/speed_study.hpp"
#include "study/study_folder.hpp"

namespace repose::cli {
namespace {
namespace fs = std::filesystem;

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  std::string s;
  append_number(s, v);
  return s;
}

std::string runs_csv(const SpeedStudyResult& r) {
  std::string s = "speed,seed,angle_mean,angle_std,wall_seconds,image_angle_mean\n";
  for (const auto& run : r.runs)
    s += number(run.speed) + "," + std::to_string(run.seed) + "," + number(run.angle_mean) + "," +
         number(run.angle_std) + "," + number(run.wall_seconds) + "," +
         number(run.image_angle_mean) + "\n";
  return s;
}

std::string means_csv(const SpeedStudyResult& r) {
  std::string s = "speed,runs,angle_mean,angle_std,angle_min,angle_max,image_angle_mean\n";
  for (const auto& m : r.speeds)
    s += number(m.speed) + "," + std::to_string(m.runs) + "," + number(m.angle_mean) + "," +
         number(m.angle_std) + "," + number(m.angle_min) + "," + number(m.angle_max) + "," +
         number(m.image_angle_mean) + "\n";
  return s;
}

std::string plot_script(const std::string& title, const SpeedStudyOptions& o) {
  return "# Angle of repose against lift speed: each run (points) and the mean over seeds\n"
         "# (line); the band of the spread shaded. Data: speed.csv, speed-mean.csv.\n"
         "set datafile separator ','\n"
         "set title " +
         gnuplot_quote(title) +
         " noenhanced\n"
         "set xlabel 'lift speed (m/s)'\n"
         "set ylabel 'angle of repose (deg)'\n"
         "set grid\n"
         "set key top right\n"
         "set object 1 rect from first " +
         number(o.band_low) + ", graph 0 to first " + number(o.band_high) +
         ", graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid 1.0 noborder\n"
         "plot 'speed.csv' skip 1 using 1:3 with points pt 7 ps 0.8 lc rgb '#888888' "
         "title 'runs (seeds)', \\\n"
         "     'speed-mean.csv' skip 1 using 1:3:4 with yerrorlines lw 2 pt 5 lc rgb '#1f4e9c' "
         "title 'profile method: mean +- std over seeds', \\\n"
         "     'speed-mean.csv' skip 1 using 1:7 with linespoints lw 2 pt 9 lc rgb '#c0392b' "
         "title 'silhouettes: mean over seeds'\n";
}

// A study without a single result is a failed simulation (exit 3), not a table of NaN.
// Some failed runs only warn: the others still answer the question.
SimulationError every_run_failed(const SpeedStudyResult& r) {
  std::string first;
  if (!r.runs.empty()) {
    char where[96];
    std::snprintf(where, sizeof where, "speed %.3f m/s seed %llu", r.runs.front().speed,
                  static_cast<unsigned long long>(r.runs.front().seed));
    first = std::string("; the first (") + where + "): " + r.runs.front().error;
  }
  return SimulationError("speed-study: all " + std::to_string(r.runs.size()) +
                         " runs failed, no results written" + first);
}

nlohmann::json study_json(const Scenario& base, const SpeedStudyOptions& o,
                          const SpeedStudyResult& r, const std::string& out) {
  nlohmann::json j;
  j["scenario"] = scenario_to_json(base);
  j["seeds"] = o.seeds;
  j["band"] = {o.band_low, o.band_high};
  j["spread"] = json_number(r.spread);
  j["image_spread"] = json_number(r.image_spread);
  j["speeds_in_band"] = r.speeds_in_band;
  j["trend"] = {{"change", json_number(r.trend)}, {"standard_error", json_number(r.trend_se)}};
  j["image_trend"] = {{"change", json_number(r.image_trend)},
                      {"standard_error", json_number(r.image_trend_se)}};
  for (const auto& m : r.speeds)
    j["speeds"].push_back({{"speed", m.speed},
                           {"runs", m.runs},
                           {"angle_mean", json_number(m.angle_mean)},
                           {"angle_std", json_number(m.angle_std)},
                           {"image_angle_mean", json_number(m.image_angle_mean)}});
  for (const auto& run : r.runs) {
    nlohmann::json row = {{"speed", run.speed}, {"seed", run.seed}, {"ok", run.ok}};
    if (run.ok) {
      row["angle_mean"] = json_number(run.angle_mean);
      row["angle_std"] = json_number(run.angle_std);
      row["wall_seconds"] = run.wall_seconds;
      row["warnings"] = run.warnings;
      row["folder"] = fs::path(run.folder).lexically_relative(out).generic_string();
    } else {
      row["error"] = run.error;
    }
    j["runs"].push_back(row);
  }
  return j;
}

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
  const Scenario base = load_scenario(a.scenario, a.overrides);
  SpeedStudyOptions o;
  o.speeds = parse_speed_list(a.speeds, "--speeds");
  o.seeds = a.seeds;
  o.jobs = a.jobs;
  check_jobs(a.jobs);
  const std::string out =
      output_folder_path(a.out.value_or(default_output_folder("speed-" + base.name)), "--out")
          .string();
  const SpeedStudyPlan plan = plan_speed_study(base, o, out);  // every case checked: exit 2
  const StudyFolderClaim claim = claim_study_folder(
      out, "sweep.json", speed_study_definition_json(a.scenario, a.overrides, base, o),
      "speed study");
  const std::size_t total = plan.jobs.size();
  const std::size_t already =
      static_cast<std::size_t>(std::count_if(plan.jobs.begin(), plan.jobs.end(), job_finished));
  if (!a.quiet)
    std::printf("repose speed-study %s: %zu speeds x %d seeds = %zu runs, output %s\n",
                base.name.c_str(), o.speeds.size(), o.seeds, total, out.c_str());
  if (already > 0)
    std::printf("resuming: %zu of %zu runs already done in %s, %zu to run\n", already, total,
                out.c_str(), total - already);
  const SpeedStudyResult r =
      run_speed_study(plan, o, [&](const SpeedRun& run, const SweepProgress& p) {
        if (a.quiet) return;
        const std::size_t finished = already + static_cast<std::size_t>(p.done);
        if (run.ok)
          std::printf("  [%zu/%zu] speed %.3f m/s seed %llu: %.2f +- %.2f deg, %.1f s\n", finished,
                      total, run.speed, static_cast<unsigned long long>(run.seed), run.angle_mean,
                      run.angle_std, run.wall_seconds);
        else
          std::printf("  [%zu/%zu] speed %.3f m/s seed %llu: failed: %s\n", finished, total,
                      run.speed, static_cast<unsigned long long>(run.seed), run.error.c_str());
        std::fflush(stdout);
      });

  if (std::none_of(r.runs.begin(), r.runs.end(), [](const SpeedRun& run) { return run.ok; })) {
    release_study_folder(claim);  // nothing to resume from: the folder goes as it came
    throw every_run_failed(r);
  }

  const fs::path dir(out);
  write_file_atomically((dir / "speed.csv").string(), runs_csv(r));
  write_file_atomically((dir / "speed-mean.csv").string(), means_csv(r));
  write_file_atomically((dir / "study.json").string(), study_json(base, o, r, out).dump(2) + "\n");
  // A picture of an earlier call's tables must not outlive a rerun whose gnuplot fails.
  std::error_code ignored;
  for (const char* old : {"speed.png", "speed.svg"}) fs::remove(dir / old, ignored);
  const PlotOutcome plot =
      render_gnuplot(dir, "speed", plot_script(base.name + ": angle against lift speed", o));

  print_summary(o, r);
  int failed = 0;
  for (const auto& run : r.runs) failed += !run.ok;
  if (failed)
    std::printf("warning: %d runs failed (see study.json); the same command again retries them\n",
                failed);
  if (!plot.rendered) std::printf("warning: no plot: %s\n", plot.message.c_str());
  std::printf("wrote %s/speed.csv, speed-mean.csv, study.json%s\n", out.c_str(),
              plot.rendered ? ", speed.png, speed.svg" : "");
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
