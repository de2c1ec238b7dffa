// The files of one run: result.json (stable field names, SI units, angles in degrees) and
// final.csv (id,x,y,z,radius,material,frozen), built from a PileResult.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pile/protocol.hpp"

namespace repose {

nlohmann::json result_to_json(const PileResult& r, int threads);
std::string final_csv(const PileResult& r);

}  // namespace repose
