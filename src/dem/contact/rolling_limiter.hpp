// The moment limiter of the constant-torque rolling models (contact.rolling_limiter = "stop",
// physics.md 3.6). A constant torque of size mu_r R* Fn does not shrink as the spin goes to
// zero, so an explicit step overshoots: the spin changes sign every step and the particle
// chatters (and creeps) where it should rest. The limiter treats the rolling resistance as
// the static reaction it stands for: per particle, if the rolling torque that would stop the
// spin within the step, given every other torque on the particle, is within the sum of its
// contacts' caps, the spin is stopped exactly; otherwise the rolling torques act as they are,
// and then they are smaller than what would stop the spin, so they cannot reverse it.
#pragma once

#include "dem/vec3.hpp"

namespace repose {

// The contact torque on a particle after the limiter.
//   torque       the sum of its contacts' torques (tangential and rolling)
//   rolling      the rolling part of that sum
//   capacity     the sum of its contacts' rolling caps
//   spin         its spin when the torque starts to act
//   inv_inertia  1 / I (0 for a frozen particle, which the limiter leaves alone)
//   dt           the time the torque acts for: the closing and the next opening half kick
// The held torque, -I spin / dt, brings the spin to zero at the end of those two half kicks
// (to rounding) whatever the other torques are, since it replaces the rolling sum by the
// reaction that cancels them.
inline Vec3 limit_rolling_torque(const Vec3& torque, const Vec3& rolling, double capacity,
                                 const Vec3& spin, double inv_inertia, double dt) {
  if (inv_inertia == 0.0) return torque;
  const Vec3 held = spin * (-1.0 / (dt * inv_inertia));  // stops the spin within dt
  const Vec3 needed = held - (torque - rolling);         // the rolling torque that would do it
  return norm2(needed) <= capacity * capacity ? held : torque;
}

}  // namespace repose
