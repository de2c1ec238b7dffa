// The image measurement of a simulated pile: its silhouettes seen from +x, -x, +y and -y,
// each measured by the same pipeline as a lab photo (scale and base row taken from the
// render), plus their JSON for a run's result.json.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "measure/image/image_summary.hpp"
#include "measure/image/pile_image.hpp"
#include "measure/image/silhouette_render.hpp"
#include "measure/profile_angle.hpp"

namespace repose {

struct SilhouetteView {
  Silhouette silhouette;
  PileImageMeasurement measurement;
};

struct SilhouetteSetOptions {
  double axis_x = 0, axis_y = 0;  // m
  double base_z = 0;              // m
  double mm_per_px = 0;           // 0: d/20
  // The flank lines: the profile method's rule, its lengths in mean sphere diameters.
  FlankMethod method = FlankMethod::ruler;
  double toe_height = kToeHeightD, top_margin = kTopMarginD, window_residual = kWindowResidualD;
  double band_low = 0.2, band_high = 0.8;
};

// The silhouettes of the pile the profile method measured with these options: the same axis,
// base and height band (the render's own default scale).
SilhouetteSetOptions silhouette_options_for(const ProfileOptions& profile);

// The pile without its stray particles (as measure_pile). Throws InputError for an empty
// sample or a pile the pipeline cannot measure.
std::vector<SilhouetteView> measure_silhouettes(const PileSample& pile,
                                                const SilhouetteSetOptions& options);

// The four views averaged (the `angle` of the JSON below). Throws InputError for no views.
ImageSummary summarize_silhouettes(const std::vector<SilhouetteView>& views);
// The headline angle of a run's silhouettes (degrees): NaN without views, or when no view had
// a valid one. What a study records per run beside the profile angle.
double headline_silhouette_angle(const std::vector<SilhouetteView>& views);

// {"angle": {...averaged, as in photo.json}, "directions": {"+x": {"left", "right", "mean",
// "left_dir", "right_dir", "gaussian_angle"}, ...}, "gaussian": {"+x": {"a", "b", "c", "d",
// "se_a", ..., "rms"}, ...}, "mm_per_px", "length_unit": "mm"}; b is measured from the axis.
nlohmann::json silhouettes_to_json(const std::vector<SilhouetteView>& views);

}  // namespace repose
