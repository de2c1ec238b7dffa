// Lifting-speed study: its sweep jobs, the runs read back from their folders and the
// summary (see speed_study.hpp).
#include "study/speed_study.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>
#include <utility>

#include "dem/errors.hpp"
#include "io/json_file.hpp"
#include "io/option_text.hpp"
#include "io/scenario_toml.hpp"
#include "numerics/line_fit.hpp"
#include "numerics/mean_std.hpp"
#include "study/job_figures.hpp"

namespace repose {
namespace fs = std::filesystem;

namespace {

double parse_speed(const std::string& text, const std::string& flag) {
  const std::optional<double> read = read_number(text);
  const double v = read.value_or(0);
  if (!read || v <= 0)
    throw InputError(flag + ": '" + text +
                     "' is not a speed; expected START:STOP:STEP or A,B,C with speeds in "
                     "(0, inf) m/s");
  return v;
}

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, c)) out.push_back(item);
  if (!s.empty() && s.back() == c) out.push_back("");
  return out;
}

// Least-squares line y = a + b x: the change b * (x1 - x0) over [x0, x1] and its standard
// error; NaN for fewer than 3 points or a single x.
std::pair<double, double> band_change(const std::vector<double>& x, const std::vector<double>& y,
                                      double x0, double x1) {
  const LineFit f = fit_line(x, y);
  if (!f.valid || f.count < 3) return {NAN, NAN};
  return {f.slope * (x1 - x0), f.slope_se * (x1 - x0)};
}

}  // namespace

std::vector<double> parse_speed_list(const std::string& text, const std::string& flag) {
  std::vector<double> speeds;
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    if (parts.size() != 3)
      throw InputError(flag + ": '" + text + "' must be START:STOP:STEP, e.g. 0.1:0.7:0.1");
    const double a = parse_speed(parts[0], flag), b = parse_speed(parts[1], flag);
    const double step = parse_speed(parts[2], flag);
    if (b < a) throw InputError(flag + ": STOP " + parts[1] + " is below START " + parts[0]);
    const double n = std::floor((b - a) / step + 1e-9);
    if (n > 999) throw InputError(flag + ": more than 1000 speeds; allowed [1, 1000]");
    // Multiples of the step, rounded to 1e-9 m/s, so 0.1:0.7:0.1 gives exactly 0.3, 0.7.
    for (int k = 0; k <= static_cast<int>(n); ++k)
      speeds.push_back(std::round((a + k * step) * 1e9) / 1e9);
  } else {
    for (const auto& p : split(text, ',')) speeds.push_back(parse_speed(p, flag));
    if (speeds.size() > 1000) throw InputError(flag + ": more than 1000 speeds; allowed [1, 1000]");
  }
  if (speeds.empty()) throw InputError(flag + ": no speed given");
  return speeds;
}

SpeedStudyPlan plan_speed_study(const Scenario& base, const SpeedStudyOptions& o,
                                const std::string& dir) {
  if (o.seeds < 1 || o.seeds > 1000)
    throw InputError("--seeds = " + std::to_string(o.seeds) +
                     " is out of range; allowed [1, 1000]");
  SpeedStudyPlan plan;
  plan.cases = sweep_cases_of_values(base, "protocol.lift_speed", o.speeds, "--speeds");
  plan.jobs = sweep_jobs(dir, plan.cases, o.seeds, base.seed);
  return plan;
}

nlohmann::json speed_study_definition_json(const std::string& scenario_source,
                                           const std::vector<std::string>& overrides,
                                           const Scenario& base, const SpeedStudyOptions& o) {
  nlohmann::json j;
  j["command"] = "speed-study";  // never equal to a `repose sweep` definition
  j["scenario"] = scenario_source;
  j["set"] = overrides;
  // A preset or file changed under the same name is another study.
  j["resolved_scenario"] = scenario_to_json(base);
  j["speeds"] = o.speeds;
  j["seeds"] = o.seeds;
  j["first_seed"] = base.seed;
  return j;
}

SpeedRun speed_run_of_job(const SweepJob& job, double speed, const std::string& error) {
  SpeedRun run;
  run.speed = speed;
  run.seed = job.seed;
  run.folder = job.folder;
  run.angle_mean = run.angle_std = NAN;
  const JobFigures f = read_job_figures(job.folder);
  if (!f.finished) {
    run.error = error.empty() ? "not run" : error;
    return run;
  }
  run.ok = true;
  run.angle_mean = f.angle;
  run.angle_std = f.angle_std;
  run.image_angle_mean = f.image_angle;  // NaN without silhouettes
  run.wall_seconds = std::isfinite(f.wall_seconds) ? f.wall_seconds : 0;
  run.warnings = f.warnings;
  return run;
}

SpeedStudyResult summarise_speed_runs(std::vector<SpeedRun> runs, const SpeedStudyOptions& o) {
  SpeedStudyResult r;
  r.runs = std::move(runs);
  for (double v : o.speeds) {
    SpeedMean m;
    m.speed = v;
    std::vector<double> a, image;
    for (const auto& run : r.runs) {
      if (run.speed != v || !run.ok) continue;
      if (std::isfinite(run.angle_mean)) a.push_back(run.angle_mean);
      image.push_back(run.image_angle_mean);  // mean_std leaves the NaN of a run out
    }
    m.image_angle_mean = mean_std(image).mean;
    m.runs = static_cast<int>(a.size());
    const MeanStd over_seeds = mean_std(a);
    m.angle_mean = over_seeds.mean;
    m.angle_std = over_seeds.std;
    m.angle_min = a.empty() ? NAN : *std::min_element(a.begin(), a.end());
    m.angle_max = a.empty() ? NAN : *std::max_element(a.begin(), a.end());
    r.speeds.push_back(m);
  }
  double lo = INFINITY, hi = -INFINITY, ilo = INFINITY, ihi = -INFINITY;
  int image_in_band = 0;
  for (const auto& m : r.speeds) {
    if (m.speed < o.band_low - 1e-9 || m.speed > o.band_high + 1e-9) continue;
    if (m.runs > 0) {
      lo = std::min(lo, m.angle_mean);
      hi = std::max(hi, m.angle_mean);
      ++r.speeds_in_band;
    }
    if (std::isfinite(m.image_angle_mean)) {
      ilo = std::min(ilo, m.image_angle_mean);
      ihi = std::max(ihi, m.image_angle_mean);
      ++image_in_band;
    }
  }
  r.spread = r.speeds_in_band >= 2 ? hi - lo : NAN;
  r.image_spread = image_in_band >= 2 ? ihi - ilo : NAN;
  std::vector<double> x, y, ix, iy;
  for (const auto& run : r.runs) {
    if (!run.ok || run.speed < o.band_low - 1e-9 || run.speed > o.band_high + 1e-9) continue;
    if (std::isfinite(run.angle_mean)) x.push_back(run.speed), y.push_back(run.angle_mean);
    if (std::isfinite(run.image_angle_mean))
      ix.push_back(run.speed), iy.push_back(run.image_angle_mean);
  }
  std::tie(r.trend, r.trend_se) = band_change(x, y, o.band_low, o.band_high);
  std::tie(r.image_trend, r.image_trend_se) = band_change(ix, iy, o.band_low, o.band_high);
  return r;
}

SpeedStudyResult run_speed_study(
    const SpeedStudyPlan& plan, const SpeedStudyOptions& o,
    const std::function<void(const SpeedRun&, const SweepProgress&)>& on_run,
    SweepRunSummary* summary) {
  auto speed_of = [&](const SweepJob& job) { return plan.cases[job.case_index].values[0].second; };
  auto report = [&](const SweepProgress& p) {
    if (on_run) on_run(speed_run_of_job(*p.job, speed_of(*p.job), p.error), p);
  };
  const SweepRunSummary s = run_sweep(plan.cases, plan.jobs, o.jobs, report, 0, o.stop);
  // Every run from its folder, the ones of earlier calls too: a resumed study's tables are
  // those of one uninterrupted study.
  std::vector<SpeedRun> runs;
  for (std::size_t k = 0; k < plan.jobs.size(); ++k)
    runs.push_back(speed_run_of_job(plan.jobs[k], speed_of(plan.jobs[k]), s.job_errors[k]));
  if (summary) *summary = s;
  return summarise_speed_runs(std::move(runs), o);
}

}  // namespace repose
