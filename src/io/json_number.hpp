// A double as a JSON number, or null when it is NaN or infinite (JSON spells neither), and
// back.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace repose {

// Says "undefined" explicitly rather than rely on the dumper (which writes NaN as null too,
// but a parser of nlohmann::json values in memory would see a number).
inline nlohmann::json json_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// A JSON value that json_number wrote (or any JSON) back as a double: NaN for null or a
// non-number, for printing.
inline double json_or_nan(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : NAN;
}

}  // namespace repose
