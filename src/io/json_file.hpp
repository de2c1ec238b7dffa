// A JSON file read whole, with messages that name the file: what the commands that read
// their own outputs back (compare, sweep) share.
#pragma once

#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace repose {

// Throws InputError "PATH: cannot be read" or "PATH: not valid JSON (...)".
nlohmann::json read_json(const std::string& path);

// The number at a path of keys, e.g. {"angle", "mean"} of a result.json; NaN when a key is
// absent or the value is not a number (null: undefined).
double json_number_at(const nlohmann::json& j, std::initializer_list<const char*> path);

}  // namespace repose
