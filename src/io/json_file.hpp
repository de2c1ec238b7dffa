// A JSON file read whole, with messages that name the file, and where two JSON documents
// differ: what the commands that read their own outputs back (compare, sweep, a resumed run)
// share.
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

// Where two JSON documents first differ (keys in sorted order): the path of the key within
// tables, dotted, with [i] for an element of two lists of one length that is itself a table
// ("contact.rolling", "[0].sample.count"; "" for the documents themselves, or two lists of
// numbers that differ), and the value there in each as JSON text shortened to 60 characters
// ("absent" where one has none). `differ` is false when they are equal.
struct JsonDifference {
  bool differ = false;
  std::string key, first, second;
};
JsonDifference first_json_difference(const nlohmann::json& first, const nlohmann::json& second);

}  // namespace repose
