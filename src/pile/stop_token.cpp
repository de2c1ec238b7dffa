// Names of the stop requests (see stop_token.hpp).
#include "pile/stop_token.hpp"

#include <csignal>

namespace repose {

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == kStopByCaller) return "its caller";
  return "signal " + std::to_string(signal);
}

}  // namespace repose
