// The phase loop of the protocol: runs the world until a phase's end condition, its rest
// criterion (translational motion only) or its maximum time, with progress reports and VTK
// frames on the way, and reports each phase (steps, seconds, at rest or not) into the result.
#pragma once

#include <functional>
#include <string>

#include "dem/world.hpp"
#include "pile/protocol.hpp"

namespace repose {

class PhaseRunner {
 public:
  PhaseRunner(const Scenario& s, const RunOptions& o, World& w, PileResult& r)
      : s_(s), o_(o), w_(w), r_(r) {}

  double base_z = 0.0;  // heights for the potential energy are measured from here

  // Runs until `done` (asked every check interval) or the limit; on the rest criterion when
  // `use_rest` is set. Returns the report of the phase, which is also added to the result.
  PhaseReport phase(
      const std::string& name, double limit, bool use_rest,
      const std::function<bool()>& done = [] { return false; });

  // A warning in the result when a phase that should end on rest reached its maximum time
  // (`key` names the scenario key that sets it).
  void warn_if_not_at_rest(const PhaseReport& rep, const char* key);

 private:
  const Scenario& s_;
  const RunOptions& o_;
  World& w_;
  PileResult& r_;
  double next_frame_ = 0.0;
};

}  // namespace repose
