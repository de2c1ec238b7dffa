// Four silhouettes of a pile, measured (see run_silhouettes.hpp).
#include "measure/image/run_silhouettes.hpp"

#include <cmath>

#include "io/json_number.hpp"
#include "measure/image/photo_json.hpp"

namespace repose {

std::vector<SilhouetteView> measure_silhouettes(const PileSample& all,
                                                const SilhouetteSetOptions& o) {
  // As the profile method, without the particles far outside the pile.
  const PileSample pile = without_strays(all, o.axis_x, o.axis_y);
  const double d_mm = mean_diameter(pile, 1e3);
  FlankSettings flank;
  flank.method = o.method;
  flank.rule = {o.toe_height * d_mm, o.top_margin * d_mm, o.window_residual * d_mm, 3};
  flank.band_low = o.band_low;
  flank.band_high = o.band_high;
  std::vector<SilhouetteView> out;
  for (const char* view : {"+x", "-x", "+y", "-y"}) {
    SilhouetteOptions so;
    so.view = view;
    so.axis_x = o.axis_x;
    so.axis_y = o.axis_y;
    so.base_z = o.base_z;
    so.mm_per_px = o.mm_per_px;
    SilhouetteView v;
    v.silhouette = render_silhouette(pile, so);
    PileImageOptions po;
    po.mm_per_px = v.silhouette.mm_per_px;
    po.base_row = v.silhouette.base_row;
    po.polarity = PilePolarity::dark;
    po.threshold = 64;  // between the pile (0) and both the plate (128) and background (255)
    po.flank = flank;
    v.measurement = measure_pile_image(v.silhouette.image, po, std::string("silhouette ") + view);
    out.push_back(std::move(v));
  }
  return out;
}

SilhouetteSetOptions silhouette_options_for(const ProfileOptions& profile) {
  SilhouetteSetOptions o;
  o.axis_x = profile.axis_x;
  o.axis_y = profile.axis_y;
  o.base_z = profile.base_z;
  o.method = profile.method;
  o.toe_height = profile.toe_height;
  o.top_margin = profile.top_margin;
  o.window_residual = profile.window_residual;
  o.band_low = profile.band_low;
  o.band_high = profile.band_high;
  return o;
}

ImageSummary summarize_silhouettes(const std::vector<SilhouetteView>& views) {
  std::vector<PileImageMeasurement> ms;
  for (const auto& v : views) ms.push_back(v.measurement);
  return summarize_views(ms);
}

double headline_silhouette_angle(const std::vector<SilhouetteView>& views) {
  return views.empty() ? std::nan("") : summarize_silhouettes(views).headline.mean;
}

nlohmann::json silhouettes_to_json(const std::vector<SilhouetteView>& views) {
  const ImageSummary s = summarize_silhouettes(views);
  nlohmann::json directions = nlohmann::json::object(), bells = nlohmann::json::object();
  std::vector<std::string> warnings;
  for (const auto& v : views) {
    const PileImageMeasurement& m = v.measurement;
    directions[v.silhouette.view] = {
        {"left", json_number(m.line.angles.left)}, {"right", json_number(m.line.angles.right)},
        {"mean", json_number(m.line.angles.mean)}, {"left_dir", v.silhouette.left_dir},
        {"right_dir", v.silhouette.right_dir},     {"gaussian_angle", json_number(m.gaussian.mean)},
        {"pile_height_mm", m.pile_height_mm}};
    BellFit b = m.bell;
    b.b -= v.silhouette.origin_px * v.silhouette.mm_per_px;  // from the axis, not the edge
    bells[v.silhouette.view] = bell_to_json(b);
    warnings.insert(warnings.end(), m.warnings.begin(), m.warnings.end());
  }
  return {{"angle",
           {{"left", json_number(s.headline.left)},
            {"right", json_number(s.headline.right)},
            {"mean", json_number(s.headline.mean)},
            {"std", json_number(s.std_deg)},
            {"method", kHeadlineMethod},
            {"line", angles_to_json(s.line)},
            {"gaussian", angles_to_json(s.gaussian)}}},
          {"directions", directions},
          {"gaussian", bells},
          {"mm_per_px", views.empty() ? 0.0 : views.front().silhouette.mm_per_px},
          {"length_unit", "mm"},
          {"warnings", warnings}};
}

}  // namespace repose
