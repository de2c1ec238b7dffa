// Several side views of one pile (the four sides of a lab pile, or the four silhouettes of a
// simulated one) as one result: angles and bell parameters averaged over the views.
#pragma once

#include <vector>

#include "measure/image/pile_image.hpp"

namespace repose {

// Which angle is the headline: the straight-line fit over the height band. It is the
// quantity the profile method and a protractor on a lab pile measure (the flank slope), and it
// does not depend on how well a bell describes a cone-shaped heap; the bell's inflection slope
// is reported beside it for the contour comparison.
inline constexpr const char* kHeadlineMethod = "line";

struct ImageSummary {
  FlankAngles line, gaussian;  // degrees, means over the views' valid values (NaN if none)
  FlankAngles headline;        // = line
  double std_deg = 0;          // sample std. dev. of the views' headline means (NaN if < 2)
  BellFit bell;                // a, b, c, d averaged; se combined as sqrt(sum se^2) / n
  int views = 0;
};

// Throws InputError for an empty list.
ImageSummary summarize_views(const std::vector<PileImageMeasurement>& views);

}  // namespace repose
