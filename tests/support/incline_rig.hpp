// A pellet at its static overlap on a steel plane, with gravity tilted down a slope: the rig
// of the rolling verification tests (physics.md Tests 6-9 and the moment limiter).
#pragma once

#include <cmath>

#include "dem/contact/effective_properties.hpp"
#include "study/study_data.hpp"
#include "support/rigs.hpp"

namespace repose::testing {

inline constexpr double kInclineG = 9.81, kInclineRadius = 0.005;

// The static overlap of the pellet on the steel plane tilted by theta.
inline double incline_overlap(double theta) {
  const Material pellet = study::pellet(), steel = study::steel();
  const double R = kInclineRadius, m = 4.0 / 3.0 * M_PI * R * R * R * pellet.density;
  const double F = m * kInclineG * std::cos(theta);
  return std::pow(3 * F / (4 * effective_youngs(pellet, steel) * std::sqrt(R)), 2.0 / 3);
}

// The pellet rests on the plane z = 0, gravity tilted by theta about y so that "downhill" is
// +x; pellet-steel has mu_s and mu_r. Returns the world, not yet stepped.
inline World incline(double theta, double mu_s, double mu_r, RollingModel rolling, Vec3 v0 = {},
                     Vec3 w0 = {}, RollingLimiter limiter = RollingLimiter::none) {
  const double R = kInclineRadius;
  const Material pellet = study::pellet(), steel = study::steel();
  MaterialTable t = table_with(pellet, steel, study::find_pair("pellet", "pellet")->coefficients,
                               {0.62, mu_s, mu_r});
  WorldSettings s = quiet_settings(1e-5, rolling);
  s.contact.rolling_limiter = limiter;
  s.gravity = {kInclineG * std::sin(theta), 0.0, -kInclineG * std::cos(theta)};
  World w(std::move(t), s);
  w.add_wall(make_plane_wall("plane", 1, {0, 0, 0}, {0, 0, 1}));
  w.particles().add({0, 0, R - incline_overlap(theta)}, R, pellet.density, 0, false, v0, w0);
  return w;
}

// Velocity along x of the centre at time t (runs the world forward to t).
inline double vx_at(World& w, double t) {
  while (w.time() < t - 0.5 * w.dt()) w.step();
  return w.particles().velocity[0].x;
}

}  // namespace repose::testing
