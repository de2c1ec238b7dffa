// A resumable study's folder and its definition file (see study_folder.hpp).
#include "study/study_folder.hpp"

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/json_file.hpp"

namespace repose {
namespace fs = std::filesystem;

StudyFolderClaim claim_study_folder(const std::string& dir, const std::string& definition_file,
                                    const nlohmann::json& definition, const std::string& what,
                                    const std::string& flag) {
  StudyFolderClaim claim;
  claim.definition = fs::path(dir) / definition_file;
  if (fs::exists(claim.definition)) {
    const nlohmann::json held = read_json(claim.definition.string());
    if (held != definition) {
      std::string differs;  // the first field that differs, to say what changed
      for (const auto& [field, value] : definition.items())
        if (!held.is_object() || !held.contains(field) || held[field] != value) {
          differs = field;
          break;
        }
      throw InputError(flag + " " + dir + ": holds a different " + what + " (" + definition_file +
                       " differs in '" + differs +
                       "'); give another folder, or the same command as before to resume");
    }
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
