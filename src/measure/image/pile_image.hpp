// The whole image measurement of one side view: grey -> filled corners -> base line ->
// binarize -> blob -> upper outline in mm -> Gaussian bell fit -> flank angles. The same call
// serves a lab photo and a rendered silhouette. Plain data in, plain data out.
#pragma once

#include <string>
#include <vector>

#include "measure/image/base_line.hpp"
#include "measure/image/bell_fit.hpp"
#include "measure/image/binarize.hpp"
#include "measure/image/contour.hpp"
#include "measure/image/flank_angles.hpp"
#include "measure/image/raster_image.hpp"

namespace repose {

inline constexpr double kMinMmPerPx = 1e-3, kMaxMmPerPx = 50.0;  // the allowed scales

struct PileImageOptions {
  double mm_per_px = 0.0;   // scale, required: > 0
  double base_row = -1.0;   // continuous row of the base top; < 0: found (plate edge or blob)
  double threshold = -1.0;  // grey level 0..255; < 0: Otsu
  PilePolarity polarity = PilePolarity::automatic;
  bool fit_offset = false;  // fit h = a exp(...) + d rather than d = 0
  // The flank lines (flank_rule.hpp, lengths in mm). A photo's grain size is not known, so
  // the default is the height band; a run's silhouettes use the ruler rule.
  FlankSettings flank{FlankMethod::band, {}, 0.2, 0.8};
};

struct PileImageMeasurement {
  int width = 0, height = 0;
  double mm_per_px = 0;
  BaseLine base;            // the base line used, in image pixels
  std::string base_origin;  // "plate edge", "given" or "blob bottom"
  double base_row = 0;      // the base line's row at the image's centre column
  double tilt_deg = 0;      // the base line's slope, as an angle (positive: right side lower)
  int filled_corners = 0;   // corners filled flat by an editor, left out (filled_corners.hpp)
  double threshold = 0;
  bool pile_dark = true;
  std::vector<ContourPoint> contour;
  BellFit bell;          // mm
  FlankAngles gaussian;  // degrees
  LineAngles line;       // degrees and mm
  double pile_height_mm = 0;
  double pile_width_mm = 0;  // span of the outline along the base
  FlankSettings flank;
  std::vector<std::string> warnings;
};

// Throws InputError (with `label`, e.g. the file name, in the message) for a bad scale or
// threshold, a picture too small, no pile standing on the base line, or a pile touching the
// picture's left or right edge (or a filled corner).
PileImageMeasurement measure_pile_image(const RasterImage& image, const PileImageOptions& options,
                                        const std::string& label = "image");

}  // namespace repose
