// Slab profiles in four (or eight) directions, a straight line over the height band of each,
// and the surface cone fit; see physics.md 7.1 and 7.2.
#include "measure/profile_angle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "dem/errors.hpp"
#include "numerics/line_fit.hpp"
#include "numerics/mean_std.hpp"

namespace repose {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double degrees(double radians) {
  return radians * 180.0 / 3.14159265358979323846;
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

struct Direction {
  const char* name;
  double ux, uy;  // horizontal unit vector
};

std::vector<Direction> directions_to_measure(bool diagonals) {
  std::vector<Direction> dirs{{"+x", 1, 0}, {"-x", -1, 0}, {"+y", 0, 1}, {"-y", 0, -1}};
  if (diagonals) {
    const double c = std::sqrt(0.5);
    dirs.insert(dirs.end(), {{"+x+y", c, c}, {"-x+y", -c, c}, {"-x-y", -c, -c}, {"+x-y", c, -c}});
  }
  return dirs;
}

void check_options(const ProfileOptions& o) {
  auto refuse = [](const std::string& what) { throw InputError("profile option " + what); };
  if (!std::isfinite(o.axis_x) || !std::isfinite(o.axis_y)) refuse("axis_x/axis_y must be finite");
  if (!std::isfinite(o.base_z)) refuse("base_z must be finite");
  if (!(o.slab_half_width > 0) || !std::isfinite(o.slab_half_width))
    refuse(fmt("slab_half_width = %g must be in (0, inf) (units of d)", o.slab_half_width));
  if (!(o.bin_width > 0) || !std::isfinite(o.bin_width))
    refuse(fmt("bin_width = %g must be in (0, inf) (units of d)", o.bin_width));
  if (!(o.band_low >= 0 && o.band_low < o.band_high && o.band_high <= 1))
    refuse(fmt("band_low, band_high = %g, %g must satisfy 0 <= low < high <= 1 (fractions of H)",
               o.band_low, o.band_high));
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

// Least-squares h = intercept + slope * r over the points whose h lies in [lo, hi].
LineFit fit_line_in_band(const std::vector<double>& r, const std::vector<double>& h, double lo,
                         double hi) {
  std::vector<double> band_r, band_h;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (h[i] < lo || h[i] > hi) continue;
    band_r.push_back(r[i]);
    band_h.push_back(h[i]);
  }
  return fit_line(band_r, band_h);
}

DirectionProfile profile_along(const Direction& dir, const PileSample& s, const ProfileOptions& o,
                               double d) {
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
    keep_highest(bins[static_cast<long>(std::floor(r / bin))],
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

void fit_flank(DirectionProfile& p, const ProfileOptions& o, double H,
               std::vector<std::string>& warnings) {
  const LineFit f = fit_line_in_band(p.r, p.h, o.band_low * H, o.band_high * H);
  p.bins_used = f.count;
  p.valid = f.valid && f.count >= o.min_bins;
  if (!p.valid) {
    warnings.push_back("direction " + p.name + ": " + std::to_string(f.count) +
                       " bin(s) in the height band " + fmt("%gH..%gH", o.band_low, o.band_high) +
                       ", need " + std::to_string(o.min_bins) + "; left out of the mean");
    p.slope = p.intercept = p.angle_deg = kNaN;
    return;
  }
  p.slope = f.slope;
  p.intercept = f.intercept;
  p.angle_deg = degrees(std::atan(std::fabs(f.slope)));
  if (f.slope > 0)
    warnings.push_back("direction " + p.name +
                       ": the flank rises away from the axis (slope > 0); is the axis right?");
}

// physics.md 7.2 with the apex fixed on the axis: the highest particle of each d x d cell is
// a surface particle, and h = h0 - tan(alpha) * rho is a straight line in rho.
double cone_fit_angle(const PileSample& s, const ProfileOptions& o, double d, double H,
                      std::vector<std::string>& warnings) {
  std::map<std::pair<long, long>, SurfacePoint> cells;
  for (std::size_t i = 0; i < s.centre.size(); ++i) {
    const double dx = s.centre[i].x - o.axis_x, dy = s.centre[i].y - o.axis_y;
    const std::pair<long, long> cell{static_cast<long>(std::floor(dx / d)),
                                     static_cast<long>(std::floor(dy / d))};
    keep_highest(cells[cell], s.centre[i].z + s.radius[i] - o.base_z, std::hypot(dx, dy));
  }
  std::vector<double> rho, h;
  for (const auto& [cell, top] : cells) {
    rho.push_back(top.r);
    h.push_back(top.h);
  }
  const LineFit f = fit_line_in_band(rho, h, o.band_low * H, o.band_high * H);
  if (!f.valid || f.count < o.min_bins) {
    warnings.push_back("cone fit: " + std::to_string(f.count) +
                       " surface cell(s) in the height band, need " + std::to_string(o.min_bins));
    return kNaN;
  }
  return degrees(std::atan(std::fabs(f.slope)));
}

}  // namespace

PileMeasurement measure_pile(const PileSample& s, const ProfileOptions& o) {
  check_options(o);
  check_sample(s);
  PileMeasurement m;
  double top = -std::numeric_limits<double>::infinity(), diameter_sum = 0;
  for (std::size_t i = 0; i < s.centre.size(); ++i) {
    top = std::max(top, s.centre[i].z + s.radius[i]);
    diameter_sum += 2 * s.radius[i];
  }
  m.mean_diameter = diameter_sum / static_cast<double>(s.centre.size());
  m.height = top - o.base_z;
  if (!(m.height > 0))
    throw InputError(
        fmt("pile height H = %g m is not positive: the highest particle top (z+R = "
            "%g m) is not above base_z = %g m",
            m.height, top, o.base_z));

  for (const auto& dir : directions_to_measure(o.diagonals)) {
    m.directions.push_back(profile_along(dir, s, o, m.mean_diameter));
    fit_flank(m.directions.back(), o, m.height, m.warnings);
  }

  // Diagonals are only extra diagnostics unless asked for: the study's method is four sides.
  const std::size_t averaged = o.diagonals ? m.directions.size() : 4;
  std::vector<double> angles;
  double toe_sum = 0;
  int toes = 0;
  for (std::size_t k = 0; k < averaged; ++k) {
    const DirectionProfile& p = m.directions[k];
    if (!p.valid) continue;
    angles.push_back(p.angle_deg);
    if (p.slope < 0) {
      toe_sum += -p.intercept / p.slope;
      ++toes;
    }
  }
  const MeanStd a = mean_std(angles);
  const int n = a.count;
  m.angle_mean = a.mean;
  m.angle_std = a.std;
  m.base_radius = toes > 0 ? toe_sum / toes : kNaN;
  if (n == 0) m.warnings.push_back("no valid direction: the angle of repose is undefined");
  if (n == 1) m.warnings.push_back("only one valid direction: no standard deviation");

  m.cone_angle_deg = cone_fit_angle(s, o, m.mean_diameter, m.height, m.warnings);
  return m;
}

}  // namespace repose
