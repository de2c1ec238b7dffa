// Error types: InputError for bad user input (names the key and the allowed range),
// SimulationError for a run that has gone wrong (blow-up, particle lost), Interrupted for a
// run stopped on request (SIGINT, SIGTERM), which is not a failure of the run.
#pragma once

#include <stdexcept>
#include <string>

namespace repose {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace repose
