// The base line of a side view: the top edge of the base plate, found as a fitted straight
// line (so a camera tilted by a degree is levelled, not mistaken for an asymmetric pile), and
// the levelled frame in which heights are measured perpendicular to it.
#pragma once

#include <optional>

#include <opencv2/core.hpp>

#include "measure/image/filled_corners.hpp"

namespace repose {

// y = row0 + slope * x in continuous image coordinates (pixel centres at i + 0.5, y down).
struct BaseLine {
  double row0 = 0.0;
  double slope = 0.0;
  bool from_plate = false;   // found as the plate's edge (else given, or the blob's bottom)
  double residual_px = 0.0;  // RMS distance of the edge points from the fitted line
  double y_at(double x) const { return row0 + slope * x; }
};

// The plate's top edge seen in the margin strips left and right of the pile, where only the
// background and the plate are in view: each strip is split by its own Otsu threshold, the
// edge found per column to a fraction of a pixel, and one line fitted through both strips
// (outliers beyond 3 px dropped once). Empty when the strips show no plate (no clear second
// grey level at the bottom of both strips) or the points do not lie on a line. Filled corners
// are left out: a column's bottom is its lowest pixel inside the picture.
std::optional<BaseLine> find_plate_line(const cv::Mat& gray, const FilledCorners& corners = {});

// Coordinates along the base line (s) and perpendicular above it (h), in pixels.
struct LevelFrame {
  explicit LevelFrame(const BaseLine& line);
  double s(double x, double y) const;
  double h(double x, double y) const;
  cv::Point2d to_image(double s, double h) const;
  double tilt_deg() const;

 private:
  double y0_, ux_, uy_;  // origin (0, y0) and unit vector along the line
};

}  // namespace repose
