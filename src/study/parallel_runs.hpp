// Many independent pile tests at once: each run single-threaded on its own std::thread (a
// sweep scales better over runs than one run over cores), results in task order whatever
// order they finish in, so a study is as reproducible as its runs. The base of sweeps,
// speed studies and calibrations.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pile/protocol.hpp"
#include "pile/stop_token.hpp"

namespace repose {

struct RunOutcome {
  PileResult result;
  bool ok = false;
  std::string error;     // what stopped the run when !ok (a blow-up; input is checked up front)
  bool resumed = false;  // continued from its checkpoint (RunCheckpointPaths)
};

// Checkpoints of the runs: run k keeps its state in paths[k] every interval_seconds of wall
// time and on a stop, continues from it when the file is there (and of this build and
// scenario; else it starts afresh), and removes it once its outcome is reported.
struct RunCheckpointPaths {
  std::vector<std::string> paths;
  double interval_seconds = 0;
};

// The runs at a time that `jobs` asks for: itself, or for 0 one per hardware thread. The
// only place where the machine decides; it sets how many runs share the cores, never which
// runs are made.
int parallel_runs(int jobs);

// Runs every scenario with up to parallel_runs(jobs) at a time. on_done is called
// (serialised, from the worker that finished) with the task index and its outcome. On a
// request of `stop` the running runs stop, no new one starts, and it throws Interrupted once
// the finished ones have been reported.
std::vector<RunOutcome> run_in_parallel(
    const std::vector<Scenario>& scenarios, int jobs,
    const std::function<void(std::size_t, const RunOutcome&)>& on_done = {},
    const RunCheckpointPaths* checkpoints = nullptr, const StopToken* stop = nullptr);

}  // namespace repose
