// The phase loop: steps to the next event in one call, checks rest every few milliseconds of
// simulated time, and reports progress and frames.
#include "pile/phase_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <sstream>

#include "dem/errors.hpp"
#include "pile/stop_token.hpp"

namespace repose {
namespace {

using Clock = std::chrono::steady_clock;

// Translational motion of the moving particles: what the rest criterion looks at (a sphere
// spinning in place about the vertical is at rest for this purpose).
struct Motion {
  double max_speed = 0, kinetic = 0, potential = 0;
  int moving = 0;
};

Motion motion(const World& w, double base_z, double rest_speed) {
  const Particles& p = w.particles();
  Motion m;
  const double g = norm(w.settings().gravity);
  for (int i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    const double v2 = norm2(p.velocity[i]);
    m.max_speed = std::max(m.max_speed, v2);
    m.kinetic += 0.5 * p.mass[i] * v2;
    m.potential += p.mass[i] * g * std::max(0.0, p.position[i].z - base_z);
    if (v2 > rest_speed * rest_speed) ++m.moving;
  }
  m.max_speed = std::sqrt(m.max_speed);
  return m;
}

// The phase loop's test of a target time: reached half a step early, so that rounding in
// t += dt cannot push an event one step late.
bool reached(double time, double target, double dt) {
  return time >= target - 0.5 * dt;
}

// Steps from `time` until the first one after which the phase limit or one of the event
// times is reached (as the phase loop judges them). Time advances as World's does
// (t += dt), so the count is exact.
long steps_to_next_event(double time, double dt, double t0, double limit,
                         std::initializer_list<double> events) {
  // Before the world is prepared its step is not known (0): the first step prepares it.
  if (!(dt > 0.0)) return 1;
  constexpr long kMaxSteps = 1L << 20;
  long k = 0;
  bool any = false;
  while (!any && k < kMaxSteps) {
    time += dt;
    ++k;
    any = reached(time - t0, limit, dt);
    for (double e : events) any = any || reached(time, e, dt);
  }
  return k;
}

}  // namespace

PhaseReport PhaseRunner::phase(const std::string& name, double limit, bool use_rest,
                               const std::function<bool()>& done) {
  PhaseReport rep;
  rep.name = name;
  const auto wall0 = Clock::now();
  PhaseClock c;
  if (resume_) {
    c = *resume_;
    resume_.reset();
    next_frame_ = c.next_frame;
  } else {
    c.t0 = w_.time();
    c.steps0 = w_.step_count();
    c.check_every = std::max(w_.dt(), 0.005);
    c.next_check = c.t0 + c.check_every;
  }
  const double wall_before = c.wall_seconds;
  const long steps_here = w_.step_count();  // progress rates count this session's steps only
  auto wall_seconds = [&] {
    return wall_before + std::chrono::duration<double>(Clock::now() - wall0).count();
  };
  double next_progress = w_.time() + o_.progress_interval;
  double next_frame = s_.output.vtk_interval > 0 ? next_frame_ : INFINITY;
  // A batch of at most this many particle-steps: a stop request is seen within about a
  // second on any bed, and batches stay long enough that their fused passes pay.
  constexpr double kBatchParticleSteps = 1 << 22;
  const long max_batch =
      std::max(1L, static_cast<long>(kBatchParticleSteps / std::max(1, w_.particles().size())));
  bool finished = false;
  while (!finished) {
    if (reached(w_.time() - c.t0, limit, w_.dt())) break;
    // The steps up to the next event in one call, which lets the engine fuse them.
    w_.run(std::min(max_batch, steps_to_next_event(w_.time(), w_.dt(), c.t0, limit,
                                                   {next_frame, c.next_check,
                                                    o_.progress ? next_progress : INFINITY})));
    if (reached(w_.time(), next_frame, w_.dt())) {
      if (o_.frame) o_.frame(w_, name);
      next_frame_ = next_frame = next_frame + s_.output.vtk_interval;
    }
    const bool check = reached(w_.time(), c.next_check, w_.dt());
    const bool report = o_.progress && reached(w_.time(), next_progress, w_.dt());
    if (check || report) {
      const Motion m = motion(w_, base_z, s_.protocol.rest_speed);
      if (check) {
        c.next_check += c.check_every;
        if (done()) {
          finished = true;
        } else if (use_rest) {
          const bool rest = m.max_speed < s_.protocol.rest_speed ||
                            m.kinetic < s_.protocol.rest_energy_ratio * m.potential;
          if (!rest) {
            c.rest_since = -1.0;
          } else {
            if (c.rest_since < 0) c.rest_since = w_.time();
            if (reached(w_.time() - c.rest_since, s_.protocol.rest_hold, w_.dt())) {
              finished = true;
              rep.at_rest = true;
            }
          }
        }
      }
      if (report) {
        next_progress += o_.progress_interval;
        ProgressInfo info;
        info.phase = name;
        info.time = w_.time();
        info.phase_time = w_.time() - c.t0;
        info.phase_limit = limit;
        info.moving = m.moving;
        info.max_speed = m.max_speed;
        const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
        const long steps = w_.step_count() - steps_here;
        info.steps_per_second = wall > 0 ? steps / wall : 0.0;
        info.eta_seconds = info.steps_per_second > 0
                               ? (limit - info.phase_time) / w_.dt() / info.steps_per_second
                               : 0.0;
        o_.progress(info);
      }
    }
    if (!finished) {
      c.wall_seconds = wall_seconds();
      checkpoint_or_stop(name, c);
    }
  }
  rep.simulated_seconds = w_.time() - c.t0;
  rep.wall_seconds = wall_seconds();
  rep.steps = w_.step_count() - c.steps0;
  rep.particles = w_.particles().size();
  r_.max_overlap_ratio = std::max(r_.max_overlap_ratio, w_.last_stats().max_overlap_ratio);
  r_.phases.push_back(rep);
  return rep;
}

void PhaseRunner::checkpoint_or_stop(const std::string& phase, const PhaseClock& clock) {
  const int stop = stop_requested(o_.stop);
  if (!stop && !(o_.checkpoint_due && o_.checkpoint_due())) return;
  if (o_.write_checkpoint && snapshot) {
    PhaseClock now = clock;
    now.next_frame = next_frame_;
    o_.write_checkpoint(snapshot(phase, now));
  }
  if (!stop) return;
  std::ostringstream msg;
  msg << "stopped by " << signal_name(stop) << " at t = " << w_.time() << " s (step "
      << w_.step_count() << ") in phase '" << phase << "'";
  throw Interrupted(stop, msg.str());
}

void PhaseRunner::warn_if_not_at_rest(const PhaseReport& rep, const char* key) {
  if (!s_.protocol.rest_detection || rep.at_rest) return;
  const Motion m = motion(w_, base_z, s_.protocol.rest_speed);
  std::ostringstream msg;
  msg << "phase '" << rep.name << "' reached its maximum time (" << rep.simulated_seconds
      << " s, set by " << key << ") before coming to rest: " << m.moving
      << " particles still faster than " << s_.protocol.rest_speed << " m/s (fastest "
      << m.max_speed << " m/s)";
  r_.warnings.push_back(msg.str());
}

}  // namespace repose
