// The phase loop: steps to the next event in one call, checks rest every few milliseconds of
// simulated time, and reports progress and frames.
#include "pile/phase_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <sstream>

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
  const double t0 = w_.time();
  const long steps0 = w_.step_count();
  const double check_every = std::max(w_.dt(), 0.005);
  double next_check = t0 + check_every, next_progress = t0 + o_.progress_interval;
  double next_frame = s_.output.vtk_interval > 0 ? next_frame_ : INFINITY;
  double rest_since = -1.0;
  bool finished = false;
  while (!finished) {
    if (reached(w_.time() - t0, limit, w_.dt())) break;
    // The steps up to the next event in one call, which lets the engine fuse them.
    w_.run(steps_to_next_event(w_.time(), w_.dt(), t0, limit,
                               {next_frame, next_check, o_.progress ? next_progress : INFINITY}));
    if (reached(w_.time(), next_frame, w_.dt())) {
      if (o_.frame) o_.frame(w_, name);
      next_frame_ = next_frame = next_frame + s_.output.vtk_interval;
    }
    const bool check = reached(w_.time(), next_check, w_.dt());
    const bool report = o_.progress && reached(w_.time(), next_progress, w_.dt());
    if (!check && !report) continue;
    const Motion m = motion(w_, base_z, s_.protocol.rest_speed);
    if (check) {
      next_check += check_every;
      if (done()) {
        finished = true;
      } else if (use_rest) {
        const bool rest = m.max_speed < s_.protocol.rest_speed ||
                          m.kinetic < s_.protocol.rest_energy_ratio * m.potential;
        if (!rest) {
          rest_since = -1.0;
        } else {
          if (rest_since < 0) rest_since = w_.time();
          if (reached(w_.time() - rest_since, s_.protocol.rest_hold, w_.dt())) {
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
      info.phase_time = w_.time() - t0;
      info.phase_limit = limit;
      info.moving = m.moving;
      info.max_speed = m.max_speed;
      const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
      const long steps = w_.step_count() - steps0;
      info.steps_per_second = wall > 0 ? steps / wall : 0.0;
      info.eta_seconds = info.steps_per_second > 0
                             ? (limit - info.phase_time) / w_.dt() / info.steps_per_second
                             : 0.0;
      o_.progress(info);
    }
  }
  rep.simulated_seconds = w_.time() - t0;
  rep.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  rep.steps = w_.step_count() - steps0;
  rep.particles = w_.particles().size();
  r_.max_overlap_ratio = std::max(r_.max_overlap_ratio, w_.last_stats().max_overlap_ratio);
  r_.phases.push_back(rep);
  return rep;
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
