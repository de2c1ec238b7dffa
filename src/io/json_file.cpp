// Reading a JSON file (see json_file.hpp).
#include "io/json_file.hpp"

#include <cmath>
#include <fstream>

#include "dem/errors.hpp"

namespace repose {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read (no such file?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
}

double json_number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  for (const char* k : path) {
    if (!at->is_object() || !at->contains(k)) return NAN;
    at = &(*at)[k];
  }
  return at->is_number() ? at->get<double>() : NAN;
}

}  // namespace repose
