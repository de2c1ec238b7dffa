// The SIGINT/SIGTERM handlers (see stop_signals.hpp).
#include "cli/stop_signals.hpp"

#include <csignal>

#include "dem/errors.hpp"

namespace repose::cli {
namespace {

StopToken token;  // the process's one command

void on_stop_signal(int signal) {
  if (token.requested() != 0) {  // the second: stop now, the default way
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  token.request(signal);
}

}  // namespace

const StopToken& cli_stop_token() {
  return token;
}

void catch_stop_signals() {
  struct sigaction sa = {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write in progress is not cut short by the first signal
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void run_resumable_by_rerun(const std::function<void()>& command, bool runs_keep_checkpoints) {
  catch_stop_signals();
  try {
    command();
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), std::string(e.what()) + "; the finished runs are kept (" +
                                      (runs_keep_checkpoints
                                           ? "the stopped ones keep a checkpoint, <seed>.checkpoint"
                                           : "the stopped ones left no files") +
                                      "): the same command again continues with the rest");
  }
}

}  // namespace repose::cli
