// The process-wide stop request (see stop_request.hpp).
#include "pile/stop_request.hpp"

#include <atomic>
#include <csignal>

namespace repose {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

}  // namespace

void request_stop(int signal) noexcept {
  int none = 0;
  requested.compare_exchange_strong(none, signal);  // the first signal is the one reported
}

int stop_requested() noexcept {
  return requested.load(std::memory_order_relaxed);
}

void clear_stop_request() noexcept {
  requested.store(0);
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace repose
