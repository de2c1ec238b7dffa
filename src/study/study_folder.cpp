// A resumable study's folder and its definition file (see study_folder.hpp).
#include "study/study_folder.hpp"

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_file.hpp"

namespace repose {
namespace fs = std::filesystem;

namespace {

// The first field of the definition that the folder's differs in, and within a table (the
// resolved scenario) the first key, with both values: a preset changed under the same name
// then reads as the key that changed, not as a whole scenario that differs.
std::string first_difference(const nlohmann::json& held, const nlohmann::json& definition) {
  if (!held.is_object()) return "its whole content (not a JSON object)";
  for (const auto& [field, value] : definition.items()) {
    if (!held.contains(field)) return "'" + field + "', which the folder's lacks";
    const JsonDifference d = first_json_difference(held.at(field), value);
    if (!d.differ) continue;
    return "'" + field + "'" + (d.key.empty() ? "" : " at key '" + d.key + "'") + ": " + d.first +
           " there, " + d.second + " now";
  }
  for (const auto& [field, value] : held.items())
    if (!definition.contains(field)) return "'" + field + "', which this one lacks";
  return "nothing";  // unreachable: the two differ
}

}  // namespace

StudyFolderClaim claim_study_folder(const std::string& dir, const std::string& definition_file,
                                    const nlohmann::json& definition, const std::string& what,
                                    const std::string& flag,
                                    const std::vector<std::string>& may_grow) {
  StudyFolderClaim claim;
  claim.definition = fs::path(dir) / definition_file;
  if (fs::exists(claim.definition)) {
    nlohmann::json held = read_json(claim.definition.string());
    if (held.is_object() && held.contains("grown_from")) {
      claim.grown_from = held["grown_from"];
      held.erase("grown_from");
    }
    // The fields that may grow, taken as the folder's when they grew; the rest must be equal.
    nlohmann::json grown = held;
    nlohmann::json before = nlohmann::json::object();
    if (held.is_object())
      for (const std::string& f : may_grow)
        if (held.contains(f) && definition.contains(f) && held[f].is_number() &&
            definition[f].is_number() && definition[f].get<double>() > held[f].get<double>()) {
          grown[f] = definition[f];
          claim.grown.push_back(f);
        }
    if (!claim.grown.empty() && grown == definition) {
      for (const std::string& f : may_grow)
        if (held.contains(f)) before[f] = held[f];
      claim.grown_from.push_back(before);
      nlohmann::json written = definition;
      written["grown_from"] = claim.grown_from;
      write_file_atomically(claim.definition.string(), written.dump(2) + "\n");
      return claim;
    }
    claim.grown.clear();
    if (held != definition)
      throw InputError(flag + " " + dir + ": holds a different " + what + " (" + definition_file +
                       " differs in " + first_difference(held, definition) +
                       "); give another folder, or the same command as before to resume");
    return claim;
  }
  // Another shard may have made the folder and be writing its definition right now (the
  // atomic write's temporary file carries the definition file's name).
  if (fs::exists(dir))
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name != "cases" && name.find(definition_file) == std::string::npos)
        throw InputError(flag + " " + dir + ": exists, is not empty and holds no " +
                         definition_file);
    }
  for (fs::path d = fs::path(dir); !d.empty() && !fs::exists(d); d = d.parent_path()) {
    claim.created.push_back(d);
    if (d == d.parent_path()) break;
  }
  fs::create_directories(dir);
  write_file_atomically(claim.definition.string(), definition.dump(2) + "\n");
  claim.wrote_definition = true;
  return claim;
}

void release_study_folder(const StudyFolderClaim& claim) {
  std::error_code ignored;
  if (claim.wrote_definition) fs::remove(claim.definition, ignored);
  for (const fs::path& d : claim.created) fs::remove(d, ignored);  // only removes empty ones
}

}  // namespace repose
