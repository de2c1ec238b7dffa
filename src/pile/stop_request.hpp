// A request to stop every simulation of the process, set from a signal handler (SIGINT,
// SIGTERM) and read by the phase loop after each batch of steps: a run then writes its
// checkpoint if it keeps one and throws Interrupted, so the command can clean up and say
// where it stopped instead of dying with half-written files.
#pragma once

#include <string>

namespace repose {

// Async-signal-safe: a lock-free atomic store.
void request_stop(int signal) noexcept;
// The signal of the first request, 0 when there is none.
int stop_requested() noexcept;
void clear_stop_request() noexcept;
// "SIGINT", "SIGTERM", or "signal N", for messages.
std::string signal_name(int signal);

}  // namespace repose
