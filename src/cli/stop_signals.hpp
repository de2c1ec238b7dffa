// Ctrl-C (SIGINT) and SIGTERM, which a cluster's scheduler sends before it kills a job, as a
// request to stop cleanly: the commands that simulate catch them, every running simulation
// stops after its current batch of steps (writing its checkpoint if it keeps one), and the
// command says where it stopped and exits 128 + the signal (130, 143). A second signal
// ends the program at once, as without the handler.
#pragma once

#include <functional>
#include <string>

#include "pile/stop_token.hpp"

namespace repose::cli {

// Installs the handlers for the rest of the process.
void catch_stop_signals();

// The command's stop token: the handlers request it; every job the command runs reads it.
const StopToken& cli_stop_token();

// Runs a command that fills its folder run by run (a sweep, a study) with the handlers
// installed; a stop is reported with what was kept and how to go on (with
// runs_keep_checkpoints, the stopped runs keep theirs and continue from them).
void run_resumable_by_rerun(const std::function<void()>& command,
                            bool runs_keep_checkpoints = false);

}  // namespace repose::cli
