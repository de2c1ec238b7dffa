// The side view of a simulated pile as a camera far away would see it: an orthographic
// projection along a horizontal direction, every sphere a filled disc, black pile on a white
// background above a grey base plate. The render knows its own scale and base row, so the
// image pipeline needs neither guessed.
#pragma once

#include <string>

#include "measure/image/raster_image.hpp"
#include "measure/pile_sample.hpp"

namespace repose {

struct SilhouetteOptions {
  std::string view = "+x";            // the camera's side of the pile: +x, -x, +y or -y
  double axis_x = 0.0, axis_y = 0.0;  // m, the pile axis: the image's horizontal origin
  double base_z = 0.0;                // m, top of the base: the base row of the image
  double mm_per_px = 0.0;             // scale; 0 picks d/20 (d the mean sphere diameter)
  int margin_px = 40;                 // background around the pile on the left, right, top
  int plate_px = 24;                  // rows of base plate drawn under the base row
};

struct Silhouette {
  RasterImage image;      // grey: pile 0, background 255, plate 128
  double mm_per_px = 0;   // the scale used
  double base_row = 0;    // continuous image row (pixel centres at i + 0.5) of the base top
  double origin_px = 0;   // image column (continuous) of the pile axis
  std::string view;       // as asked
  std::string right_dir;  // the world direction the image's right-hand side points to
  std::string left_dir;   // and its left-hand side
};

// Throws InputError for an empty sample, an unknown view or a scale that gives an image
// larger than 20000 px on a side.
Silhouette render_silhouette(const PileSample& sample, const SilhouetteOptions& options);

}  // namespace repose
