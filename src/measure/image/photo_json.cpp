// JSON and CSV of image measurements (see photo_json.hpp).
#include "measure/image/photo_json.hpp"

#include "io/json_number.hpp"
#include "io/number_text.hpp"

namespace repose {
namespace {

const char* kWhy =
    "line: straight lines over the height band, the flank slope that the profile method and a "
    "protractor on a lab pile measure; gaussian: slope of the fitted bell at its inflection "
    "points, atan(a / (c sqrt(e))), the contour-comparison figure";

nlohmann::json angle_block(const FlankAngles& headline, const FlankAngles& line,
                           const FlankAngles& gaussian) {
  return {{"left", json_number(headline.left)},
          {"right", json_number(headline.right)},
          {"mean", json_number(headline.mean)},
          {"method", kHeadlineMethod},
          {"why", kWhy},
          {"line", angles_to_json(line)},
          {"gaussian", angles_to_json(gaussian)}};
}

}  // namespace

nlohmann::json angles_to_json(const FlankAngles& a) {
  return {{"left", json_number(a.left)},
          {"right", json_number(a.right)},
          {"mean", json_number(a.mean)}};
}

nlohmann::json bell_to_json(const BellFit& f) {
  return {
      {"a", json_number(f.a)},        {"b", json_number(f.b)},       {"c", json_number(f.c)},
      {"d", json_number(f.d)},        {"se_a", json_number(f.se_a)}, {"se_b", json_number(f.se_b)},
      {"se_c", json_number(f.se_c)},  {"se_d", json_number(f.se_d)}, {"rms", json_number(f.rms)},
      {"with_offset", f.with_offset}, {"converged", f.converged}};
}

nlohmann::json view_to_json(const PileImageMeasurement& m, const std::string& file) {
  return {
      {"file", file},
      {"angle", angle_block(m.line.angles, m.line.angles, m.gaussian)},
      {"gaussian", bell_to_json(m.bell)},
      {"line_fit",
       {{"flank", flank_method_name(m.flank.method)},
        {"band_low", m.flank.band_low},
        {"band_high", m.flank.band_high},
        {"toe_height_mm", m.flank.rule.toe_height},
        {"window_residual_mm", m.flank.rule.window_residual},
        {"left", {{"slope", json_number(m.line.left.slope)}, {"points", m.line.left.points}}},
        {"right", {{"slope", json_number(m.line.right.slope)}, {"points", m.line.right.points}}}}},
      {"mm_per_px", m.mm_per_px},
      {"image", {{"width", m.width}, {"height", m.height}}},
      {"base_row", m.base_row},
      {"base_origin", m.base_origin},
      {"tilt_deg", m.tilt_deg},
      {"filled_corners", m.filled_corners},
      {"threshold", m.threshold},
      {"pile", m.pile_dark ? "dark" : "light"},
      {"pile_height_mm", m.pile_height_mm},
      {"pile_width_mm", m.pile_width_mm},
      {"outline_points", m.contour.size()},
      {"warnings", m.warnings}};
}

nlohmann::json photo_to_json(const std::vector<PileImageMeasurement>& views,
                             const std::vector<std::string>& files) {
  const ImageSummary s = summarize_views(views);
  nlohmann::json j = view_to_json(views.front(), files.front());
  j.erase("file");
  j["angle"] = angle_block(s.headline, s.line, s.gaussian);
  j["angle"]["std"] = json_number(s.std_deg);
  j["gaussian"] = bell_to_json(s.bell);
  j["length_unit"] = "mm";
  j["views"] = nlohmann::json::array();
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < views.size(); ++k) {
    j["views"].push_back(view_to_json(views[k], files[k]));
    warnings.insert(warnings.end(), views[k].warnings.begin(), views[k].warnings.end());
  }
  j["warnings"] = warnings;
  return j;
}

std::string contour_csv(const std::vector<PileImageMeasurement>& views,
                        const std::vector<std::string>& names) {
  std::string out = "view,x_mm,h_mm,bell_mm\n";
  for (std::size_t k = 0; k < views.size(); ++k)
    for (const auto& p : views[k].contour) {
      out += names[k];
      for (double v : {p.x_mm, p.h_mm, bell_height(views[k].bell, p.x_mm)}) {
        out += ',';
        append_number(out, v);
      }
      out += '\n';
    }
  return out;
}

}  // namespace repose
