// Lab photos from files: read each picture, turn the scale the user gave (mm per pixel, or a
// known width between two x-positions) into mm per pixel, and measure every view.
#pragma once

#include <string>
#include <vector>

#include "measure/image/pile_image.hpp"
#include "measure/image/raster_image.hpp"

namespace repose {

struct PhotoScale {
  double mm_per_px = 0;     // > 0: given directly
  double ref_width_mm = 0;  // > 0: this many mm lie between ref_x1 and ref_x2 (image columns)
  double ref_x1 = 0, ref_x2 = 0;
};

struct PhotoSet {
  std::vector<std::string> files;
  std::vector<RasterImage> images;
  std::vector<PileImageMeasurement> views;
};

// Throws InputError naming the file and the option for an unreadable or non-image file, no
// pile, a missing, contradictory or senseless scale (reference x-positions outside the
// picture or closer than 2 px, a scale outside [0.001, 50] mm/px).
PhotoSet measure_photo_files(const std::vector<std::string>& files, const PhotoScale& scale,
                             const PileImageOptions& options);

}  // namespace repose
