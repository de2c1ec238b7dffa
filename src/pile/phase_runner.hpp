// The phase loop of the protocol: runs the world until a phase's end condition, its rest
// criterion (translational motion only) or its maximum time, with progress reports and VTK
// frames on the way, and reports each phase (steps, seconds, at rest or not) into the result.
// Between batches of steps it writes checkpoints when they are due and stops the run when a
// stop is requested (RunOptions::stop); a resumed phase continues from its saved clock.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "dem/world.hpp"
#include "pile/protocol.hpp"

namespace repose {

// What the phase loop carries from one batch of steps to the next: a checkpoint holds it, and
// a resumed phase starts from it as if it had never stopped.
struct PhaseClock {
  double t0 = 0;  // simulated time at the start of the phase
  long steps0 = 0;
  double check_every = 0, next_check = 0;  // rest and end checks
  double rest_since = -1;                  // time the rest criterion has held since (-1: not)
  double next_frame = 0;                   // time of the next VTK frame (of the whole run)
  double wall_seconds = 0;                 // of this phase before the batch
};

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

  // Called at a step boundary inside a phase when a checkpoint is due or a stop is requested:
  // the whole run's state, with the phase's name and clock, for RunOptions::write_checkpoint.
  std::function<std::string(const std::string& phase, const PhaseClock&)> snapshot;
  // The next phase() continues from `clock` (a resumed run) instead of starting afresh.
  void resume_next_phase(const PhaseClock& clock) { resume_ = clock; }
  double next_frame() const { return next_frame_; }

  // A warning in the result when a phase that should end on rest reached its maximum time
  // (`key` names the scenario key that sets it).
  void warn_if_not_at_rest(const PhaseReport& rep, const char* key);

 private:
  const Scenario& s_;
  const RunOptions& o_;
  World& w_;
  PileResult& r_;
  double next_frame_ = 0.0;
  std::optional<PhaseClock> resume_;
  // Writes a checkpoint when one is due or a stop is requested; throws Interrupted on a stop.
  void checkpoint_or_stop(const std::string& phase, const PhaseClock& clock);
};

}  // namespace repose
