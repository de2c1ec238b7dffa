// The resumable sweep runner and its tables (see sweep_runner.hpp).
#include "study/sweep_runner.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/json_file.hpp"
#include "io/number_text.hpp"
#include "io/run_folder.hpp"
#include "study/job_figures.hpp"
#include "study/parallel_runs.hpp"
#include "study/replicates.hpp"

namespace repose {
namespace fs = std::filesystem;
namespace {

// The case's varied values, each followed by a comma: the first columns of both tables.
std::string case_columns(const SweepCase& c) {
  std::string row;
  for (const auto& [key, v] : c.values) {
    append_number(row, v);
    row += ',';
  }
  return row;
}

void add(std::string& row, double v) {
  row += ',';
  if (std::isfinite(v)) append_number(row, v);
}

std::string csv_text(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return text;
}

}  // namespace

bool job_finished(const SweepJob& j) {
  return fs::exists(fs::path(j.folder) / "result.json");
}

std::string sweep_job_folder(const std::string& dir, const SweepCase& c, std::uint64_t seed) {
  return (fs::path(dir) / "cases" / c.id / std::to_string(seed)).string();
}

std::vector<SweepJob> sweep_jobs(const std::string& dir, const std::vector<SweepCase>& cases,
                                 int replicates, std::uint64_t first_seed) {
  std::vector<SweepJob> jobs;
  for (std::size_t c = 0; c < cases.size(); ++c)
    for (int r = 0; r < replicates; ++r) {
      const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(r);
      jobs.push_back({c, seed, sweep_job_folder(dir, cases[c], seed)});
    }
  return jobs;
}

std::string job_checkpoint_path(const SweepJob& j) {
  return j.folder + ".checkpoint";
}

SweepRunSummary run_sweep(const std::vector<SweepCase>& cases, const std::vector<SweepJob>& jobs,
                          int parallel, const std::function<void(const SweepProgress&)>& progress,
                          double checkpoint_seconds, const StopToken* stop) {
  SweepRunSummary summary;
  summary.jobs = static_cast<int>(jobs.size());
  summary.job_errors.assign(jobs.size(), "");
  std::vector<std::size_t> todo;
  std::vector<Scenario> scenarios;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (job_finished(jobs[k])) {
      ++summary.skipped;
      continue;
    }
    Scenario s = cases[jobs[k].case_index].scenario;
    s.seed = jobs[k].seed;
    todo.push_back(k);
    scenarios.push_back(std::move(s));
  }
  const auto start = std::chrono::steady_clock::now();
  SweepProgress p;
  p.left = static_cast<int>(todo.size());
  auto on_done = [&](std::size_t t, const RunOutcome& o) {
    const SweepJob& job = jobs[todo[t]];
    std::string error = o.ok ? "" : o.error;
    if (o.ok) {
      // Written beside (<seed>.partial), then renamed: a <seed> folder is always complete.
      fs::path staging = fs::path(job.folder);
      staging.replace_filename(std::to_string(job.seed) + ".partial");
      try {
        fs::remove_all(staging);
        fs::create_directories(staging);
        std::vector<std::string> image_warnings;
        write_run_folder(o.result, 1, staging.string(), image_warnings);
        fs::rename(staging, job.folder);
      } catch (const std::exception& e) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        error = std::string("writing the results: ") + e.what();
      }
    }
    summary.job_errors[todo[t]] = error;
    ++p.done;
    --p.left;
    if (!error.empty()) ++p.failed;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.running = std::min(p.left, parallel_runs(parallel));
    p.eta_seconds = p.done > 0 ? elapsed / p.done * p.left : 0;
    p.job = &job;
    p.error = error;
    p.resumed = o.resumed;
    if (progress) progress(p);
  };
  RunCheckpointPaths checkpoints;
  checkpoints.interval_seconds = checkpoint_seconds;
  for (std::size_t k : todo) checkpoints.paths.push_back(job_checkpoint_path(jobs[k]));
  run_in_parallel(scenarios, parallel, on_done, checkpoint_seconds > 0 ? &checkpoints : nullptr,
                  stop);
  summary.ran = static_cast<int>(todo.size());
  summary.failed = p.failed;
  return summary;
}

std::vector<AngleStatistic> write_sweep_tables(const std::string& dir,
                                               const std::vector<SweepCase>& cases,
                                               const std::vector<SweepJob>& jobs,
                                               const std::vector<std::string>& job_errors) {
  std::vector<AngleStatistic> statistics;
  std::string header;
  for (const auto& [key, v] : cases.front().values) header += key + ",";
  std::string rows = header +
                     "seed,status,angle,+x,-x,+y,-y,image_angle,bell_a_mm,bell_c_mm,height,"
                     "base_radius,wall_seconds,error\n";
  std::string means = header + "n,mean,sem,seed_std,ci95_low,ci95_high,image_mean\n";
  std::vector<std::vector<double>> angles(cases.size()), images(cases.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const SweepJob& job = jobs[k];
    std::string row = case_columns(cases[job.case_index]) + std::to_string(job.seed);
    const JobFigures f = read_job_figures(job.folder);
    if (f.finished) {
      row += ",ok";
      add(row, f.angle);
      for (double d : f.directions) add(row, d);
      add(row, f.image_angle);
      add(row, f.bell_a);
      add(row, f.bell_c);
      add(row, f.height);
      add(row, f.base_radius);
      add(row, f.wall_seconds);
      row += ",";
      angles[job.case_index].push_back(f.angle);
      images[job.case_index].push_back(f.image_angle);
    } else {
      const std::string& e = k < job_errors.size() ? job_errors[k] : std::string();
      row += e.empty() ? ",missing" : ",failed";
      row.append(12, ',');  // the eleven figures empty, then the error
      row += csv_text(e);
    }
    rows += row + "\n";
  }
  for (std::size_t c = 0; c < cases.size(); ++c) {
    std::string row = case_columns(cases[c]);
    const AngleStatistic a = angle_statistic(angles[c]);
    statistics.push_back(a);
    const AngleStatistic im = angle_statistic(images[c]);
    row += std::to_string(a.n);
    for (double v : {a.mean, a.sem, a.seed_std, a.ci95_low, a.ci95_high, im.mean}) add(row, v);
    means += row + "\n";
  }
  write_file_atomically((fs::path(dir) / "sweep.csv").string(), rows);
  write_file_atomically((fs::path(dir) / "sweep-mean.csv").string(), means);
  return statistics;
}

}  // namespace repose
