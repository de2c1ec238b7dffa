// A JSON file read whole, with messages that name the file: what the commands that read
// their own outputs back (compare, sweep) share.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace repose {

// Throws InputError "PATH: cannot be read" or "PATH: not valid JSON (...)".
nlohmann::json read_json(const std::string& path);

}  // namespace repose
