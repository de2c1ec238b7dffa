// The pile measurement as JSON (stable field names, degrees and metres) and its profiles as
// CSV, for result files and plots.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "measure/profile_angle.hpp"

namespace repose {

// {"angle": {"mean", "std", "sem", "four_directions", "directions": {"+x": deg, ...},
//  "cone_fit"}, "pile": {"height", "base_radius"}, "method": {"flank", options...,
//  "mean_diameter"}, "warnings": [...]}
// An undefined value (an invalid direction, no cone fit) is null.
nlohmann::json measurement_to_json(const PileMeasurement& m, const ProfileOptions& o);

// "direction,r,h" with one row per bin of every direction (the whole profile, not only the
// bins the flank line was fitted to).
std::string profile_csv(const PileMeasurement& m);

}  // namespace repose
