// Reading a JSON file (see json_file.hpp).
#include "io/json_file.hpp"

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

}  // namespace repose
