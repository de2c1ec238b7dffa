// A small work queue of pile tests over std::threads (see parallel_runs.hpp).
#include "study/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "dem/errors.hpp"
#include "io/checkpoint_file.hpp"
#include "io/scenario_toml.hpp"
#include "pile/stop_token.hpp"

namespace repose {
namespace {

// The scenario as a base's spreading sees it (base_spread_cache.hpp): its friction left out.
std::string base_spread_key(const Scenario& s) {
  if (s.base.kind != "particles") return "";
  Scenario frictionless = s;
  for (PairSpec& p : frictionless.pairs) p.coefficients.mu_s = p.coefficients.mu_r = 0;
  return scenario_to_json(frictionless).dump();
}

// Runs whose scenarios differ only in friction share their bases' spreading.
void share_base_spreads(RunOptions& o, const Scenario& s) {
  o.base_spread_key = base_spread_key(s);
  if (!o.base_spread_key.empty()) o.base_spreads = &shared_base_spreads();
}

// The state in `path` if it is a checkpoint of this build and scenario, else "".
std::string usable_state(const std::string& path, const std::string& scenario_json) {
  if (!std::filesystem::exists(path)) return "";
  try {
    CheckpointFile c = read_checkpoint_file(path);
    if (c.build == build_id() && c.scenario_json == scenario_json) return std::move(c.state);
  } catch (const InputError&) {  // damaged: the run starts afresh and overwrites it
  }
  return "";
}

// One run on one thread that keeps its state in `path` (see RunCheckpointPaths); `resumed`
// says whether it continued from it.
PileResult run_with_checkpoints(const Scenario& s, const std::string& path, double interval,
                                const StopToken* stop, bool& resumed) {
  CheckpointFile file;
  file.build = build_id();
  file.scenario_json = scenario_to_json(s).dump();
  file.interval_seconds = interval;
  const std::string resume = usable_state(path, file.scenario_json);
  CheckpointSchedule checkpoints(std::move(file), path);
  RunOptions o;
  o.stop = stop;
  share_base_spreads(o, s);
  o.checkpoint_due = [&] { return checkpoints.due(); };
  o.write_checkpoint = [&](const std::string& state) { checkpoints.write(state); };
  if (resume.empty()) return simulate_pile(s, o);
  o.resume_state = &resume;
  try {
    resumed = true;
    return simulate_pile(s, o);
  } catch (const StateError&) {  // not this run's after all: from the start
    resumed = false;
    o.resume_state = nullptr;
    return simulate_pile(s, o);
  }
}

}  // namespace

int parallel_runs(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::vector<RunOutcome> run_in_parallel(
    const std::vector<Scenario>& scenarios, int jobs,
    const std::function<void(std::size_t, const RunOutcome&)>& on_done,
    const RunCheckpointPaths* checkpoints, const StopToken* stop) {
  for (const Scenario& s : scenarios) validate_scenario(s);  // bad input fails before any run
  std::vector<RunOutcome> out(scenarios.size());
  jobs = parallel_runs(jobs);
  jobs = std::min<int>(jobs, std::max<std::size_t>(1, scenarios.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<int> finished{0};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t k = next++; k < scenarios.size() && !stop_requested(stop); k = next++) {
      RunOutcome& o = out[k];
      try {
        RunOptions one_thread;
        one_thread.stop = stop;
        share_base_spreads(one_thread, scenarios[k]);
        o.result = checkpoints
                       ? run_with_checkpoints(scenarios[k], checkpoints->paths[k],
                                              checkpoints->interval_seconds, stop, o.resumed)
                       : simulate_pile(scenarios[k], one_thread);
        o.ok = true;
      } catch (const Interrupted&) {
        return;  // not an outcome: the run is neither done nor failed
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      ++finished;
      if (on_done) {
        std::lock_guard<std::mutex> lock(report);
        on_done(k, o);
      }
      if (checkpoints) std::filesystem::remove(checkpoints->paths[k]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (const int signal = stop_requested(stop))
    throw Interrupted(signal, "stopped by " + signal_name(signal) + " after " +
                                  std::to_string(finished.load()) + " of " +
                                  std::to_string(scenarios.size()) + " runs");
  return out;
}

}  // namespace repose
