// Many independent pile tests at once: each run single-threaded on its own std::thread (a
// sweep scales better over runs than one run over cores), results in task order whatever
// order they finish in, so a study is as reproducible as its runs. The base of sweeps,
// speed studies and calibrations.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pile/protocol.hpp"

namespace repose {

struct RunOutcome {
  PileResult result;
  bool ok = false;
  std::string error;  // what stopped the run when !ok (a blow-up; input is checked up front)
};

// Runs every scenario with up to `jobs` at a time (0: one per hardware thread). on_done is
// called (serialised, from the worker that finished) with the task index and its outcome.
// On a stop request (stop_request.hpp) the running runs stop, no new one starts, and it
// throws Interrupted once the finished ones have been reported.
std::vector<RunOutcome> run_in_parallel(
    const std::vector<Scenario>& scenarios, int jobs,
    const std::function<void(std::size_t, const RunOutcome&)>& on_done = {});

}  // namespace repose
