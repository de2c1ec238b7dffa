// The check picture of an image measurement: the input in colour with the base line, the
// detected outline, the fitted bell and the two flank lines drawn on it, and the angles
// written in a corner, so a user sees at once whether the pipeline found the right pile.
#pragma once

#include "measure/image/pile_image.hpp"
#include "measure/image/raster_image.hpp"

namespace repose {

// Colours: base line cyan, outline red, bell green, flank lines yellow (BGR image out).
RasterImage draw_overlay(const RasterImage& image, const PileImageMeasurement& m);

}  // namespace repose
