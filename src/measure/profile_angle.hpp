// Angle of repose of a settled pile from its free-surface profile: slab profiles in eight
// (or the study's four) directions, the straight part of each flank found by the flank rule
// (flank_rule.hpp), and a surface fit over the whole pile (apex on the axis) as a
// cross-check. Plain data in, plain data out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "measure/flank_rule.hpp"
#include "measure/pile_sample.hpp"

namespace repose {

// The allowed bin widths, in mean diameters: a narrower bin often holds no surface particle
// of its slab (its top is then a buried particle, and the flank comes out wrong); a wider
// one leaves an ordinary pile too few bins for its flank line.
constexpr double kMinBinWidthD = 0.25;
constexpr double kMaxBinWidthD = 5.0;

struct ProfileOptions {
  double axis_x = 0.0, axis_y = 0.0;  // m, the vertical pile axis
  double base_z = 0.0;                // m, top of the base: heights are measured from it
  double slab_half_width = 1.5;       // in mean diameters d
  double bin_width = 0.5;             // in mean diameters d
  FlankMethod method = FlankMethod::ruler;
  // The ruler rule (flank_rule.hpp), in mean diameters d: toe, top and window.
  double toe_height = kToeHeightD;
  double top_margin = kTopMarginD;
  double window_residual = kWindowResidualD;
  // The band rule: a least-squares line over the heights in [band_low H, band_high H].
  double band_low = 0.2;
  double band_high = 0.8;
  bool diagonals = true;  // false: the study's four directions only
  // The directions evenly spaced around the axis, a multiple of 8: +x, -x, +y, -y first,
  // then the diagonals, then the rest. The headline is their mean: 64 slabs overlap, so that
  // the mean hardly moves when the directions turn or the axis shifts by a fraction of a
  // grain (docs/precision.md). 8: the named directions only. Without diagonals: the four.
  int azimuths = 64;
  // Each direction's flank is fitted this many times, the bins shifted by 1/bin_phases of a
  // bin each time, and its angle is the mean: where a grain falls relative to the bin edges
  // then moves the angle less (a shifted axis moves every grain's r).
  int bin_phases = 8;
  // The directions turned counter-clockwise about the axis by this angle (degrees): a pile's
  // angle should not depend on it, and the checks of the rule's stability turn them.
  double direction_offset_deg = 0.0;
  int min_bins = 3;  // fewer bins in the fit make a direction invalid
};

// The profile seen along one horizontal direction and the straight line fitted to its flank.
struct DirectionProfile {
  std::string name;        // "+x", "-x", "+y", "-y", or "+x+y" etc. for diagonals
  std::vector<double> r;   // m, horizontal distance from the axis of each bin's top particle
  std::vector<double> h;   // m, surface height of each bin above base_z
  double slope = 0.0;      // dh/dr of the flank line
  double intercept = 0.0;  // m, h of that line at r = 0
  double angle_deg = 0.0;  // atan(|slope|)
  double r_min = 0.0, r_max = 0.0;  // m, the span of the bins the line was fitted to
  int bins_used = 0;                // bins in the fit
  bool valid = false;               // enough bins for a line
};

// How many of PileMeasurement::directions are named (+x, -x, +y, -y and the diagonals): they
// come first, and the standard error and the printed table are over them.
inline constexpr std::size_t kNamedDirections = 8;

struct PileMeasurement {
  double angle_mean = 0.0;  // degrees, over the valid directions (NaN if none): the headline
  // degrees, the sample standard deviation over the valid named directions (the eight, or
  // the four: slabs that do not overlap) and this pile's standard error, angle_std / sqrt(n)
  // over them (NaN if fewer than two)
  double angle_std = 0.0;
  double angle_sem = 0.0;
  double four_mean = 0.0;  // degrees, over the valid ones of +x, -x, +y, -y (the study's)
  std::vector<DirectionProfile> directions;
  double height = 0.0;          // m, H: highest particle top above base_z
  double base_radius = 0.0;     // m, mean toe radius (where the fitted lines reach h = 0)
  double cone_angle_deg = 0.0;  // degrees, whole-surface fit, apex on the axis (NaN if no fit)
  double mean_diameter = 0.0;   // m, d
  int left_out = 0;             // particles far outside the pile, not measured (stray_particles)
  std::vector<std::string> warnings;
};

// A particle that rolled away is not pile: beyond the first empty ring more than this many
// mean diameters wide (in the particles' distances from the axis), the particles outside it
// are left out, when they are at most kMaxStrayFraction of all. A pile whose toe thins out
// leaves gaps of a diameter or two; a pile in two heaps is measured whole.
inline constexpr double kStrayGapD = 5.0;
inline constexpr double kMaxStrayFraction = 0.05;

// The indices of the sample's stray particles (about the axis at axis_x, axis_y), in no order.
std::vector<std::size_t> stray_particles(const PileSample& sample, double axis_x, double axis_y);

// The sample without its stray particles (the same sample when it has none).
PileSample without_strays(const PileSample& sample, double axis_x, double axis_y);

// The stray particles are left out (PileMeasurement::left_out, with a warning), the rest
// measured. Throws InputError for an empty sample, bad particle values, bad options, or H <= 0.
PileMeasurement measure_pile(const PileSample& sample, const ProfileOptions& options);

}  // namespace repose
