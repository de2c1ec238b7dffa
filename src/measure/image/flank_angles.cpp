// Flank angles of a contour (see flank_angles.hpp).
#include "measure/image/flank_angles.hpp"

#include <cmath>
#include <limits>

namespace repose {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// One side of the outline as a flank seen from the apex (r = |x - apex_x|), fitted there and
// turned back into a line in x.
FlankLine fit_side(const std::vector<double>& x, const std::vector<double>& h, bool left,
                   double apex_x, double H, const FlankSettings& flank) {
  std::vector<double> r, side_h;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (left ? x[i] >= apex_x : x[i] <= apex_x) continue;
    r.push_back(left ? apex_x - x[i] : x[i] - apex_x);
    side_h.push_back(h[i]);
  }
  const FlankFit fit = fit_flank(r, side_h, H, flank);
  FlankLine f;
  f.points = fit.points;
  f.valid = fit.valid;
  f.angle_deg = std::numeric_limits<double>::quiet_NaN();
  if (!f.valid) return f;
  const double sign = left ? -1.0 : 1.0;  // r = sign * (x - apex_x)
  f.slope = sign * fit.slope;
  f.intercept = fit.intercept - f.slope * apex_x;
  f.x_min = left ? apex_x - fit.r_max : apex_x + fit.r_min;
  f.x_max = left ? apex_x - fit.r_min : apex_x + fit.r_max;
  f.angle_deg = fit.angle_deg;
  return f;
}

double mean_of_valid(double l, double r) {
  if (std::isfinite(l) && std::isfinite(r)) return 0.5 * (l + r);
  return std::isfinite(l) ? l : r;
}

}  // namespace

double bell_inflection_angle_deg(double a, double c) {
  return std::atan(a / (c * std::sqrt(std::exp(1.0)))) * kDeg;
}

FlankAngles bell_angles(const BellFit& f) {
  // The steepest point of the bell on either side.
  const double t = bell_inflection_angle_deg(f.a, f.c);
  return {t, t, t};
}

LineAngles line_angles(const std::vector<double>& x, const std::vector<double>& h,
                       const FlankSettings& flank) {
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
  out.left = fit_side(x, h, true, out.apex_x, out.height, flank);
  out.right = fit_side(x, h, false, out.apex_x, out.height, flank);
  out.angles = {out.left.angle_deg, out.right.angle_deg,
                mean_of_valid(out.left.angle_deg, out.right.angle_deg)};
  return out;
}

}  // namespace repose
