// Error types: InputError for bad user input (names the key and the allowed range),
// SimulationError for a run that has gone wrong (blow-up, particle lost).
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

}  // namespace repose
