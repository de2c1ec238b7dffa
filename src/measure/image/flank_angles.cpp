// Flank angles of a contour (see flank_angles.hpp).
#include "measure/image/flank_angles.hpp"

#include <cmath>
#include <limits>

#include "numerics/line_fit.hpp"

namespace repose {
namespace {

constexpr double kDeg = 180.0 / M_PI;

FlankLine fit_flank(const std::vector<double>& x, const std::vector<double>& h, bool left,
                    double apex_x, double lo, double hi) {
  std::vector<double> side_x, side_h;
  FlankLine f;
  f.x_min = std::numeric_limits<double>::infinity();
  f.x_max = -f.x_min;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if ((left ? x[i] >= apex_x : x[i] <= apex_x) || h[i] < lo || h[i] > hi) continue;
    side_x.push_back(x[i]);
    side_h.push_back(h[i]);
    f.x_min = std::min(f.x_min, x[i]);
    f.x_max = std::max(f.x_max, x[i]);
  }
  const LineFit line = fit_line(side_x, side_h);
  f.points = line.count;
  f.valid = line.valid && line.count >= 3;
  f.angle_deg = std::numeric_limits<double>::quiet_NaN();
  if (!f.valid) return f;
  f.slope = line.slope;
  f.intercept = line.intercept;
  f.angle_deg = std::atan(std::abs(f.slope)) * kDeg;
  return f;
}

double mean_of_valid(double l, double r) {
  if (std::isfinite(l) && std::isfinite(r)) return 0.5 * (l + r);
  return std::isfinite(l) ? l : r;
}

}  // namespace

FlankAngles bell_angles(const BellFit& f) {
  // h'(b +- c) = -+ a / (c sqrt(e)): the steepest point of the bell on either side.
  const double t = std::atan(f.a / (f.c * std::sqrt(std::exp(1.0)))) * kDeg;
  return {t, t, t};
}

LineAngles line_angles(const std::vector<double>& x, const std::vector<double>& h, double band_low,
                       double band_high) {
  LineAngles out;
  double sum_apex = 0;
  int at_apex = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (h[i] > out.height) {
      out.height = h[i];
      sum_apex = 0;
      at_apex = 0;
    }
    if (h[i] == out.height) {
      sum_apex += x[i];
      ++at_apex;
    }
  }
  out.apex_x = at_apex > 0 ? sum_apex / at_apex : 0.0;
  const double lo = band_low * out.height, hi = band_high * out.height;
  out.left = fit_flank(x, h, true, out.apex_x, lo, hi);
  out.right = fit_flank(x, h, false, out.apex_x, lo, hi);
  out.angles = {out.left.angle_deg, out.right.angle_deg,
                mean_of_valid(out.left.angle_deg, out.right.angle_deg)};
  return out;
}

}  // namespace repose
