// Slab profiles in eight (or four) directions, the flank line of each, and the whole-surface
// fit (see profile_angle.hpp).
#include "measure/profile_angle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "dem/errors.hpp"
#include "numerics/mean_std.hpp"

namespace repose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

struct Direction {
  std::string name;
  double ux, uy;  // horizontal unit vector
};

// +x, -x, +y, -y, then the diagonals, then (azimuths > 8) the directions between them,
// named by their angle from +x in degrees.
std::vector<Direction> directions_to_measure(bool diagonals, int azimuths, double offset_deg) {
  std::vector<Direction> dirs{{"+x", 1, 0}, {"-x", -1, 0}, {"+y", 0, 1}, {"-y", 0, -1}};
  if (diagonals) {
    const double c = std::sqrt(0.5);
    dirs.insert(dirs.end(), {{"+x+y", c, c}, {"-x+y", -c, c}, {"-x-y", -c, -c}, {"+x-y", c, -c}});
    for (int k = 0; k < azimuths && azimuths > 8; ++k) {
      if (k % (azimuths / 8) == 0) continue;  // one of the eight
      const double a = 2 * M_PI * k / azimuths;
      char name[32];
      std::snprintf(name, sizeof name, "%.4g", 360.0 * k / azimuths);
      dirs.push_back({name, std::cos(a), std::sin(a)});
    }
  }
  if (offset_deg != 0.0) {
    const double c = std::cos(offset_deg * M_PI / 180), s = std::sin(offset_deg * M_PI / 180);
    for (Direction& d : dirs) d = {d.name, c * d.ux - s * d.uy, s * d.ux + c * d.uy};
  }
  return dirs;
}

void check_options(const ProfileOptions& o) {
  auto refuse = [](const std::string& what) { throw InputError("profile option " + what); };
  if (!std::isfinite(o.axis_x) || !std::isfinite(o.axis_y)) refuse("axis_x/axis_y must be finite");
  if (!std::isfinite(o.base_z)) refuse("base_z must be finite");
  if (!std::isfinite(o.direction_offset_deg)) refuse("direction_offset_deg must be finite");
  if (!(o.slab_half_width > 0) || !std::isfinite(o.slab_half_width))
    refuse(fmt("slab_half_width = %g must be in (0, inf) (units of d)", o.slab_half_width));
  if (!(o.bin_width >= kMinBinWidthD && o.bin_width <= kMaxBinWidthD))
    refuse(fmt("bin_width = %g must be in [%g, %g] (units of d)", o.bin_width, kMinBinWidthD,
               kMaxBinWidthD));
  if (!(o.toe_height >= 0) || !std::isfinite(o.toe_height))
    refuse(fmt("toe_height = %g must be in [0, inf) (units of d)", o.toe_height));
  if (!(o.top_margin >= 0) || !std::isfinite(o.top_margin))
    refuse(fmt("top_margin = %g must be in [0, inf) (units of d)", o.top_margin));
  if (!(o.window_residual > 0) || !std::isfinite(o.window_residual))
    refuse(fmt("window_residual = %g must be in (0, inf) (units of d)", o.window_residual));
  if (!(o.band_low >= 0 && o.band_low < o.band_high && o.band_high <= 1))
    refuse(fmt("band_low, band_high = %g, %g must satisfy 0 <= low < high <= 1 (fractions of H)",
               o.band_low, o.band_high));
  if (!(o.azimuths >= 8 && o.azimuths % 8 == 0 && o.azimuths <= 720))
    refuse(fmt("azimuths = %g must be a multiple of 8 in [8, 720]", o.azimuths));
  if (o.bin_phases < 1 || o.bin_phases > 16)
    refuse(fmt("bin_phases = %g must be in [1, 16]", o.bin_phases));
  if (o.min_bins < 2)
    refuse(fmt("min_bins = %g must be at least 2 (a line needs two)", o.min_bins));
}

void check_sample(const PileSample& s) {
  if (s.centre.size() != s.radius.size())
    throw InputError("pile sample has " + std::to_string(s.centre.size()) + " centres but " +
                     std::to_string(s.radius.size()) + " radii");
  if (s.centre.empty())
    throw InputError("pile sample is empty: no pile particles to measure (all excluded as base?)");
  for (std::size_t i = 0; i < s.centre.size(); ++i) {
    if (!is_finite(s.centre[i]))
      throw InputError("pile particle " + std::to_string(i) + " has a non-finite centre");
    if (!(s.radius[i] > 0) || !std::isfinite(s.radius[i]))
      throw InputError("pile particle " + std::to_string(i) + fmt(" has radius %g m", s.radius[i]) +
                       ", must be in (0, inf)");
  }
}

// The top of the highest particle found in one bin or cell, and where it stands.
struct SurfacePoint {
  double h = -std::numeric_limits<double>::infinity();  // m above base_z
  double r = 0.0;                                       // m from the axis
};

void keep_highest(SurfacePoint& p, double h, double r) {
  if (h > p.h) p = {h, r};
}

FlankSettings flank_settings(const ProfileOptions& o, double d) {
  FlankSettings f;
  f.method = o.method;
  f.rule = {o.toe_height * d, o.top_margin * d, o.window_residual * d, o.min_bins};
  f.band_low = o.band_low;
  f.band_high = o.band_high;
  return f;
}

DirectionProfile profile_along(const Direction& dir, const PileSample& s, const ProfileOptions& o,
                               double d, double phase = 0.0) {
  const double half_width = o.slab_half_width * d, bin = o.bin_width * d;
  std::map<long, SurfacePoint> bins;  // ordered by bin index, so r comes out increasing
  for (std::size_t i = 0; i < s.centre.size(); ++i) {
    const double dx = s.centre[i].x - o.axis_x, dy = s.centre[i].y - o.axis_y;
    const double along = dx * dir.ux + dy * dir.uy;
    const double across = std::fabs(dx * dir.uy - dy * dir.ux);
    if (along <= 0 || across >= half_width) continue;
    // The true distance from the axis, not the projection on the direction: on a cone every
    // particle of the slab then lies on the same line h(r), wherever it sits across the slab.
    const double r = std::hypot(dx, dy);
    keep_highest(bins[static_cast<long>(std::floor(r / bin - phase))],
                 s.centre[i].z + s.radius[i] - o.base_z, r);
  }
  DirectionProfile p;
  p.name = dir.name;
  for (const auto& [index, top] : bins) {
    p.r.push_back(top.r);
    p.h.push_back(top.h);
  }
  return p;
}

void fit_direction(DirectionProfile& p, const FlankSettings& settings, double H,
                   std::vector<std::string>& warnings) {
  const FlankFit f = fit_flank(p.r, p.h, H, settings);
  p.bins_used = f.points;
  p.valid = f.valid;
  if (!p.valid) {
    warnings.push_back("direction " + p.name + ": " + f.why_invalid + ", need " +
                       std::to_string(settings.rule.min_points) + "; left out of the mean");
    p.slope = p.intercept = p.angle_deg = kNaN;
    return;
  }
  p.slope = f.slope;
  p.intercept = f.intercept;
  p.angle_deg = f.angle_deg;
  p.r_min = f.r_min;
  p.r_max = f.r_max;
  if (f.slope > 0)
    warnings.push_back("direction " + p.name +
                       ": the flank rises away from the axis (slope > 0); is the axis right?");
}

// The whole surface with the apex fixed on the axis: the highest particle of each d x d cell
// is a surface particle, and its height against rho is the flank of every azimuth at once.
double surface_fit_angle(const PileSample& s, const ProfileOptions& o, double d, double H,
                         const FlankSettings& settings, std::vector<std::string>& warnings) {
  std::map<std::pair<long, long>, SurfacePoint> cells;
  // The grid turns with the directions.
  const double c = std::cos(o.direction_offset_deg * M_PI / 180),
               sn = std::sin(o.direction_offset_deg * M_PI / 180);
  for (std::size_t i = 0; i < s.centre.size(); ++i) {
    const double dx = s.centre[i].x - o.axis_x, dy = s.centre[i].y - o.axis_y;
    const std::pair<long, long> cell{static_cast<long>(std::floor((c * dx + sn * dy) / d)),
                                     static_cast<long>(std::floor((c * dy - sn * dx) / d))};
    keep_highest(cells[cell], s.centre[i].z + s.radius[i] - o.base_z, std::hypot(dx, dy));
  }
  std::vector<double> rho, h;
  for (const auto& [cell, top] : cells) {
    rho.push_back(top.r);
    h.push_back(top.h);
  }
  const FlankFit f = fit_flank(rho, h, H, settings);
  if (!f.valid) {
    warnings.push_back("surface fit: " + f.why_invalid + " (surface cells), need " +
                       std::to_string(o.min_bins));
    return kNaN;
  }
  return f.angle_deg;
}

PileMeasurement measure_particles(const PileSample& s, const ProfileOptions& o) {
  PileMeasurement m;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.centre.size(); ++i)
    top = std::max(top, s.centre[i].z + s.radius[i]);
  m.mean_diameter = mean_diameter(s);
  m.height = top - o.base_z;
  if (!(m.height > 0))
    throw InputError(
        fmt("pile height H = %g m is not positive: the highest particle top (z+R = "
            "%g m) is not above base_z = %g m",
            m.height, top, o.base_z));

  const FlankSettings settings = flank_settings(o, m.mean_diameter);
  int unnamed = 0, unnamed_invalid = 0;
  for (const auto& dir : directions_to_measure(o.diagonals, o.azimuths, o.direction_offset_deg)) {
    m.directions.push_back(profile_along(dir, s, o, m.mean_diameter));
    DirectionProfile& p = m.directions.back();
    // The named directions warn one by one, the others in one line below.
    std::vector<std::string> quiet;
    const bool named = m.directions.size() <= kNamedDirections;
    fit_direction(p, settings, m.height, named ? m.warnings : quiet);
    if (!named) {
      ++unnamed;
      unnamed_invalid += !p.valid;
    }
    if (!p.valid || o.bin_phases <= 1) continue;
    double sum = p.angle_deg;
    int fits = 1;
    for (int k = 1; k < o.bin_phases; ++k) {
      DirectionProfile shifted =
          profile_along(dir, s, o, m.mean_diameter, static_cast<double>(k) / o.bin_phases);
      std::vector<std::string> ignored;  // the phase-0 fit speaks for the direction
      fit_direction(shifted, settings, m.height, ignored);
      if (!shifted.valid) continue;
      sum += shifted.angle_deg;
      ++fits;
    }
    p.angle_deg = sum / fits;
  }

  if (unnamed_invalid > 0)
    m.warnings.push_back(std::to_string(unnamed_invalid) + " of the " + std::to_string(unnamed) +
                         " directions between the named ones had too few bins; left out of "
                         "the mean");
  std::vector<double> angles, named, four;
  double toe_sum = 0;
  int toes = 0;
  for (std::size_t k = 0; k < m.directions.size(); ++k) {
    const DirectionProfile& p = m.directions[k];
    if (!p.valid) continue;
    angles.push_back(p.angle_deg);
    if (k < kNamedDirections) named.push_back(p.angle_deg);
    if (k < 4) four.push_back(p.angle_deg);
    if (p.slope < 0) {
      toe_sum += -p.intercept / p.slope;
      ++toes;
    }
  }
  const MeanStd a = mean_std(angles), spread = mean_std(named);
  const int n = a.count;
  m.angle_mean = a.mean;
  m.angle_std = spread.std;
  m.angle_sem =
      spread.count >= 2 ? spread.std / std::sqrt(static_cast<double>(spread.count)) : kNaN;
  m.four_mean = mean_std(four).mean;
  m.base_radius = toes > 0 ? toe_sum / toes : kNaN;
  if (n == 0) m.warnings.push_back("no valid direction: the angle of repose is undefined");
  if (n == 1) m.warnings.push_back("only one valid direction: no standard deviation");

  m.cone_angle_deg = surface_fit_angle(s, o, m.mean_diameter, m.height, settings, m.warnings);
  return m;
}

}  // namespace

std::vector<std::size_t> stray_particles(const PileSample& s, double axis_x, double axis_y) {
  const std::size_t n = s.centre.size();
  if (n < 2) return {};
  std::vector<std::pair<double, std::size_t>> by_r(n);
  for (std::size_t i = 0; i < n; ++i)
    by_r[i] = {std::hypot(s.centre[i].x - axis_x, s.centre[i].y - axis_y), i};
  std::sort(by_r.begin(), by_r.end());
  const double gap = kStrayGapD * mean_diameter(s);
  const auto most = static_cast<std::size_t>(kMaxStrayFraction * static_cast<double>(n));
  // The first wide empty ring with few enough particles outside it.
  for (std::size_t k = n - std::min(most, n - 1); k < n; ++k)
    if (by_r[k].first - by_r[k - 1].first > gap) {
      std::vector<std::size_t> out;
      for (std::size_t j = k; j < n; ++j) out.push_back(by_r[j].second);
      return out;
    }
  return {};
}

namespace {

// The sample without the particles `stray` indexes.
PileSample without(const PileSample& s, const std::vector<std::size_t>& stray) {
  if (stray.empty()) return s;
  std::vector<bool> out(s.centre.size(), false);
  for (std::size_t i : stray) out[i] = true;
  PileSample pile;
  for (std::size_t i = 0; i < s.centre.size(); ++i)
    if (!out[i]) {
      pile.centre.push_back(s.centre[i]);
      pile.radius.push_back(s.radius[i]);
    }
  return pile;
}

}  // namespace

PileSample without_strays(const PileSample& s, double axis_x, double axis_y) {
  return without(s, stray_particles(s, axis_x, axis_y));
}

PileMeasurement measure_pile(const PileSample& s, const ProfileOptions& o) {
  check_options(o);
  check_sample(s);
  const std::vector<std::size_t> stray = stray_particles(s, o.axis_x, o.axis_y);
  if (stray.empty()) return measure_particles(s, o);
  const PileSample pile = without(s, stray);
  auto r_of = [&](const Vec3& c) { return std::hypot(c.x - o.axis_x, c.y - o.axis_y); };
  double nearest = INFINITY, reach = 0;
  for (std::size_t i : stray) nearest = std::min(nearest, r_of(s.centre[i]));
  for (const Vec3& c : pile.centre) reach = std::max(reach, r_of(c));
  PileMeasurement m = measure_particles(pile, o);
  m.left_out = static_cast<int>(stray.size());
  char line[320];
  std::snprintf(line, sizeof line,
                "%d particle%s far outside the pile left out of the measurement: the nearest "
                "%g m from the axis, beyond an empty ring of more than %g mean diameters "
                "around the pile's %g m",
                m.left_out, m.left_out == 1 ? "" : "s", nearest, kStrayGapD, reach);
  m.warnings.insert(m.warnings.begin(), line);
  return m;
}

}  // namespace repose
