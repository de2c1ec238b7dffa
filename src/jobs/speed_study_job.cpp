// The lifting-speed study as a job (see speed_study_job.hpp).
#include "jobs/speed_study_job.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_number.hpp"
#include "io/number_text.hpp"
#include "io/option_text.hpp"
#include "io/scenario_toml.hpp"
#include "io/staged_folder.hpp"
#include "study/study_folder.hpp"

namespace repose {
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

}  // namespace

SpeedStudyJobResult speed_study_job(const SpeedStudySpec& spec) {
  const Scenario& base = spec.base;
  SpeedStudyOptions o = spec.options;
  o.stop = spec.stop;
  check_jobs(o.jobs);
  SpeedStudyJobResult out;
  out.folder =
      output_folder_path(spec.out.value_or(default_output_folder("speed-" + base.name)), "--out")
          .string();
  const std::string& dir_text = out.folder;
  const SpeedStudyPlan plan = plan_speed_study(base, o, dir_text);  // every case checked
  const StudyFolderClaim claim = claim_study_folder(
      dir_text, "sweep.json", speed_study_definition_json(spec.scenario, spec.overrides, base, o),
      "speed study");
  const std::size_t total = plan.jobs.size();
  const std::size_t already =
      static_cast<std::size_t>(std::count_if(plan.jobs.begin(), plan.jobs.end(), job_finished));
  if (spec.on_start) spec.on_start(dir_text, total, already);
  Progress p;
  p.job = "speed-study";
  p.total = static_cast<int>(total);
  SpeedStudyResult& r = out.result;
  r = run_speed_study(plan, o, [&](const SpeedRun& run, const SweepProgress& s) {
    if (!spec.progress) return;
    p.done = static_cast<int>(already) + s.done;
    p.failed = s.failed;
    p.eta_seconds = s.eta_seconds;
    char line[256];
    if (run.ok)
      std::snprintf(line, sizeof line, "speed %.3f m/s seed %llu: %.2f +- %.2f deg, %.1f s",
                    run.speed, static_cast<unsigned long long>(run.seed), run.angle_mean,
                    run.angle_std, run.wall_seconds);
    else
      std::snprintf(line, sizeof line, "speed %.3f m/s seed %llu: failed: ", run.speed,
                    static_cast<unsigned long long>(run.seed));
    p.message = line + (run.ok ? std::string() : run.error);
    spec.progress(p);
  });
  if (std::none_of(r.runs.begin(), r.runs.end(), [](const SpeedRun& run) { return run.ok; })) {
    release_study_folder(claim);  // nothing to resume from: the folder goes as it came
    throw every_run_failed(r);
  }
  const fs::path dir(dir_text);
  out.options = o;
  out.study = study_json(base, o, r, dir_text);
  write_file_atomically((dir / "speed.csv").string(), runs_csv(r));
  write_file_atomically((dir / "speed-mean.csv").string(), means_csv(r));
  write_file_atomically((dir / "study.json").string(), out.study.dump(2) + "\n");
  // A picture of an earlier call's tables must not outlive a rerun whose gnuplot fails.
  std::error_code ignored;
  for (const char* old : {"speed.png", "speed.svg"}) fs::remove(dir / old, ignored);
  out.plot = render_gnuplot(dir, "speed", plot_script(base.name + ": angle against lift speed", o));
  for (const auto& run : r.runs) out.failed += !run.ok;
  return out;
}

}  // namespace repose
