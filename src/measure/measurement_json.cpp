// JSON and CSV forms of a PileMeasurement.
#include "measure/measurement_json.hpp"

#include <cstdio>

#include "io/json_number.hpp"

namespace repose {

nlohmann::json measurement_to_json(const PileMeasurement& m, const ProfileOptions& o) {
  nlohmann::json directions = nlohmann::json::object();
  for (const auto& p : m.directions)
    directions[p.name] = p.valid ? json_number(p.angle_deg) : nlohmann::json(nullptr);
  return {
      {"angle",
       {{"mean", json_number(m.angle_mean)},
        {"std", json_number(m.angle_std)},
        {"sem", json_number(m.angle_sem)},
        {"four_directions", json_number(m.four_mean)},
        {"directions", directions},
        {"cone_fit", json_number(m.cone_angle_deg)}}},
      {"pile",
       {{"height", json_number(m.height)},
        {"base_radius", json_number(m.base_radius)},
        {"left_out", m.left_out}}},
      {"method",
       {{"axis_x", o.axis_x},
        {"axis_y", o.axis_y},
        {"base_z", o.base_z},
        {"flank", flank_method_name(o.method)},
        {"toe_height", o.toe_height},
        {"top_margin", o.top_margin},
        {"window_residual", o.window_residual},
        {"slab_half_width", o.slab_half_width},
        {"bin_width", o.bin_width},
        {"band_low", o.band_low},
        {"band_high", o.band_high},
        {"diagonals", o.diagonals},
        {"azimuths", o.azimuths},
        {"bin_phases", o.bin_phases},
        {"direction_offset_deg", o.direction_offset_deg},
        {"min_bins", o.min_bins},
        {"mean_diameter", json_number(m.mean_diameter)}}},
      {"warnings", m.warnings},
  };
}

std::string profile_csv(const PileMeasurement& m) {
  std::string csv = "direction,r,h\n";
  char row[128];
  for (const auto& p : m.directions)
    for (std::size_t i = 0; i < p.r.size(); ++i) {
      std::snprintf(row, sizeof row, "%s,%.9g,%.9g\n", p.name.c_str(), p.r[i], p.h[i]);
      csv += row;
    }
  return csv;
}

}  // namespace repose
