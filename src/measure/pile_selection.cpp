// Pile particles, base top and axis from a particle table.
#include "measure/pile_selection.hpp"

#include <algorithm>
#include <limits>

#include "dem/errors.hpp"

namespace repose {

PileSample pile_particles(const ParticleTable& table, bool exclude_frozen) {
  PileSample s;
  for (std::size_t i = 0; i < table.centre.size(); ++i) {
    if (exclude_frozen && table.frozen[i] != 0) continue;
    s.centre.push_back(table.centre[i]);
    s.radius.push_back(table.radius[i]);
  }
  return s;
}

double auto_base_z(const ParticleTable& table) {
  if (table.centre.empty()) throw InputError("no particles: cannot find the top of the base");
  const bool has_frozen =
      std::any_of(table.frozen.begin(), table.frozen.end(), [](int f) { return f != 0; });
  double base = has_frozen ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < table.centre.size(); ++i) {
    if (has_frozen && table.frozen[i] != 0)
      base = std::max(base, table.centre[i].z + table.radius[i]);
    if (!has_frozen) base = std::min(base, table.centre[i].z - table.radius[i]);
  }
  return base;
}

AxisXY centroid_xy(const PileSample& sample) {
  if (sample.centre.empty()) throw InputError("no pile particles: cannot place the pile axis");
  AxisXY c;
  for (const auto& p : sample.centre) {
    c.x += p.x;
    c.y += p.y;
  }
  c.x /= static_cast<double>(sample.centre.size());
  c.y /= static_cast<double>(sample.centre.size());
  return c;
}

}  // namespace repose
