// The two flank angles of a pile contour: from the fitted bell (the slope at its inflection
// points, atan(a / (c sqrt(e))), the same on both sides of a symmetric bell) and from straight
// lines fitted to each flank over a band of heights (as the profile method does).
#pragma once

#include <vector>

#include "measure/flank_rule.hpp"
#include "measure/image/bell_fit.hpp"

namespace repose {

struct FlankLine {
  double slope = 0, intercept = 0;  // h = slope * x + intercept (mm)
  double x_min = 0, x_max = 0;      // mm, the span of the points used
  double angle_deg = 0;             // atan(|slope|); NaN when invalid
  int points = 0;
  bool valid = false;
};

struct FlankAngles {
  double left = 0, right = 0, mean = 0;  // degrees (NaN when undefined)
};

struct LineAngles {
  FlankLine left, right;
  FlankAngles angles;
  double height = 0;  // mm, H: the highest contour point
  double apex_x = 0;  // mm, where it is (the flanks are split there)
};

// The slope angle (degrees) of the bell h = a exp(-x^2 / (2 c^2)) at its inflection points
// x = +-c, where h' = -+ a / (c sqrt(e)).
double bell_inflection_angle_deg(double a, double c);

FlankAngles bell_angles(const BellFit& fit);

// The flank lines left and right of the apex by the flank rule or the height band
// (flank_rule.hpp; lengths in mm); a flank with too few points is invalid (NaN).
LineAngles line_angles(const std::vector<double>& x, const std::vector<double>& h,
                       const FlankSettings& flank);

}  // namespace repose
