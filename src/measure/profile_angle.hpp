// Angle of repose of a settled pile from its free-surface profile (physics.md 7.1), with the
// cone fit of 7.2 (apex on the axis) as a cross-check. Plain data in, plain data out.
#pragma once

#include <string>
#include <vector>

#include "measure/pile_sample.hpp"

namespace repose {

struct ProfileOptions {
  double axis_x = 0.0, axis_y = 0.0;  // m, the vertical pile axis
  double base_z = 0.0;                // m, top of the base: heights are measured from it
  double slab_half_width = 1.5;       // in mean diameters d
  double bin_width = 1.0;             // in mean diameters d
  double band_low = 0.2;              // fit band, fractions of the pile height H
  double band_high = 0.8;
  bool diagonals = false;  // add the four 45-degree directions (and average over all eight)
  int min_bins = 3;        // fewer bins in the band make a direction invalid
};

// The profile seen along one horizontal direction and the straight line fitted to its flank.
struct DirectionProfile {
  std::string name;        // "+x", "-x", "+y", "-y", or "+x+y" etc. for diagonals
  std::vector<double> r;   // m, horizontal distance from the axis of each bin's top particle
  std::vector<double> h;   // m, surface height of each bin above base_z
  double slope = 0.0;      // dh/dr of the line fitted over the band
  double intercept = 0.0;  // m, h of that line at r = 0
  double angle_deg = 0.0;  // atan(|slope|)
  int bins_used = 0;       // bins inside the height band
  bool valid = false;      // enough bins in the band for a line
};

struct PileMeasurement {
  double angle_mean = 0.0;  // degrees, over the valid directions (NaN if none)
  double angle_std = 0.0;   // degrees, sample standard deviation (NaN if fewer than two)
  std::vector<DirectionProfile> directions;
  double height = 0.0;          // m, H: highest particle top above base_z
  double base_radius = 0.0;     // m, mean toe radius (where the fitted lines reach h = 0)
  double cone_angle_deg = 0.0;  // degrees, cone fit with the apex on the axis (NaN if no fit)
  double mean_diameter = 0.0;   // m, d
  std::vector<std::string> warnings;
};

// Throws InputError for an empty sample, bad particle values, bad options, or H <= 0.
PileMeasurement measure_pile(const PileSample& sample, const ProfileOptions& options);

}  // namespace repose
