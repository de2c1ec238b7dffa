// From a particle table to the input of the measurement: the pile particles, the top of the
// base and the pile axis, for callers (the CLI) that are not told them.
#pragma once

#include "io/particle_table_reader.hpp"
#include "measure/pile_sample.hpp"

namespace repose {

struct AxisXY {
  double x = 0.0, y = 0.0;  // m
};

// All particles, or only the moving ones when exclude_frozen (frozen ones are the base).
PileSample pile_particles(const ParticleTable& table, bool exclude_frozen);

// The top of the base: the highest frozen particle top (z+R) when the table has frozen
// particles, else the lowest particle bottom (z-R). Throws InputError for an empty table.
double auto_base_z(const ParticleTable& table);

// The centroid (mean x, mean y) of the pile particles, used as the axis when none is given.
// Throws InputError for an empty sample.
AxisXY centroid_xy(const PileSample& sample);

}  // namespace repose
