// The image measurement as JSON (photo.json, and the `image` object of a run's result.json)
// and its outlines as CSV. Lengths in millimetres, angles in degrees, undefined values null.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "measure/image/image_summary.hpp"
#include "measure/image/pile_image.hpp"

namespace repose {

// One view: {"file", "angle": {"left", "right", "mean", "gaussian": {...}, "line": {...}},
// "gaussian": {"a", "b", "c", "d", "se_a", ..., "rms"}, "mm_per_px", "image": {"width",
// "height"}, "base_row", "tilt_deg", "base_origin", "threshold", "pile", ...}.
nlohmann::json view_to_json(const PileImageMeasurement& m, const std::string& file);

// photo.json: the averaged result at the top level (angle, gaussian), the first view's
// mm_per_px, image and base_row, and every view under "views".
nlohmann::json photo_to_json(const std::vector<PileImageMeasurement>& views,
                             const std::vector<std::string>& files);

// "view,x_mm,h_mm,bell_mm" with one row per outline point of every view.
std::string contour_csv(const std::vector<PileImageMeasurement>& views,
                        const std::vector<std::string>& names);

// The bell parameters as JSON (used in both files).
nlohmann::json bell_to_json(const BellFit& f);
nlohmann::json angles_to_json(const FlankAngles& a);

}  // namespace repose
