// The folder of a resumable study (a sweep, the speed study): a definition file in it says
// what runs there, so that the same command again resumes into the folder and a different
// one is refused rather than mixing two studies' runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose {

// What claim_study_folder made, so that release_study_folder removes only that.
struct StudyFolderClaim {
  std::filesystem::path definition;            // DIR/<definition file>
  bool wrote_definition = false;               // the folder was new to the study
  std::vector<std::filesystem::path> created;  // DIR and the parents it lacked, innermost first
  std::vector<std::string> grown;              // the may_grow fields given larger than held
  // The may_grow fields' values before each time they grew, oldest first (the definition's
  // "grown_from"): a study that replays its course needs them.
  nlohmann::json grown_from = nlohmann::json::array();
};

// DIR/`definition_file` (e.g. "sweep.json"): written when absent, into a new or empty folder
// (or one holding only the study's `cases`, as another shard leaves it); when present it
// must hold `definition`. Throws InputError naming `flag` and DIR for a folder that holds a
// different definition (naming the first field of `definition` that differs, within a table
// such as the resolved scenario its first key, e.g. 'resolved_scenario' at key
// 'contact.rolling', with the folder's value and this one's, and calling the folder's study
// "a different `what`") or that is not empty and holds no definition.
//
// Fields named in `may_grow` (numbers, e.g. a calibration's budget) may be larger than the
// folder's: the definition is then rewritten with them and the study goes on from every run
// it has. A smaller value is refused as any other difference. The definition file keeps the
// values they had before in "grown_from" (left out of every comparison).
StudyFolderClaim claim_study_folder(const std::string& dir, const std::string& definition_file,
                                    const nlohmann::json& definition, const std::string& what,
                                    const std::string& flag = "--out",
                                    const std::vector<std::string>& may_grow = {});

// Undoes a claim whose study wrote nothing else: the definition if the claim wrote it, then
// each folder it created while that folder is empty. Never throws.
void release_study_folder(const StudyFolderClaim& claim);

}  // namespace repose
