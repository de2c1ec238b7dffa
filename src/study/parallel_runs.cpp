// A small work queue of pile tests over std::threads (see parallel_runs.hpp).
#include "study/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "dem/errors.hpp"
#include "pile/stop_request.hpp"

namespace repose {

std::vector<RunOutcome> run_in_parallel(
    const std::vector<Scenario>& scenarios, int jobs,
    const std::function<void(std::size_t, const RunOutcome&)>& on_done) {
  for (const Scenario& s : scenarios) validate_scenario(s);  // bad input fails before any run
  std::vector<RunOutcome> out(scenarios.size());
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min<int>(jobs, std::max<std::size_t>(1, scenarios.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<int> finished{0};
  std::mutex report;
  auto worker = [&] {
    for (std::size_t k = next++; k < scenarios.size() && !stop_requested(); k = next++) {
      RunOutcome& o = out[k];
      try {
        RunOptions ro;
        ro.threads = 1;
        o.result = simulate_pile(scenarios[k], ro);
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
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (const int signal = stop_requested())
    throw Interrupted(signal, "stopped by " + signal_name(signal) + " after " +
                                  std::to_string(finished.load()) + " of " +
                                  std::to_string(scenarios.size()) + " runs");
  return out;
}

}  // namespace repose
