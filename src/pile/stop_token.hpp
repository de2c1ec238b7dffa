// A request to stop the simulations of one call: the caller owns a StopToken and hands it to
// the runs (RunOptions::stop, run_in_parallel, the jobs of src/jobs/), which read it after each
// batch of steps; a run then writes its checkpoint if it keeps one and throws Interrupted, so
// that the caller can clean up and say where it stopped instead of leaving half-written
// files. The command line requests it from its SIGINT/SIGTERM handler, the Python module on
// KeyboardInterrupt or when a progress callback asks to stop.
#pragma once

#include <atomic>
#include <string>

namespace repose {

// What stopped a call that no signal stopped: its own caller (a progress callback).
constexpr int kStopByCaller = -1;

class StopToken {
 public:
  // Async-signal-safe (a lock-free atomic store); the first request is the one reported.
  void request(int signal) noexcept {
    int none = 0;
    signal_.compare_exchange_strong(none, signal);
  }
  // The signal of the first request, 0 when there is none.
  int requested() const noexcept { return signal_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int> signal_{0};
  static_assert(std::atomic<int>::is_always_lock_free, "requested from a signal handler");
};

// The token's request, 0 for no token.
inline int stop_requested(const StopToken* token) noexcept {
  return token ? token->requested() : 0;
}

// "SIGINT", "SIGTERM", "signal N", or "its caller" (kStopByCaller), for messages.
std::string signal_name(int signal);

}  // namespace repose
