// An output folder written whole or not at all: files go into DIR.partial, which is renamed
// to DIR by commit(); if commit() is never reached (an error), the staging folder is removed.
#pragma once

#include <filesystem>
#include <string>

#include "dem/errors.hpp"

namespace repose::cli {

class StagedFolder {
 public:
  // Throws InputError if `out` exists and is not an empty folder (`flag` names the option).
  StagedFolder(const std::string& out, const std::string& flag)
      : out_(out), staging_(out + ".partial") {
    namespace fs = std::filesystem;
    if (fs::exists(out_) && !(fs::is_directory(out_) && fs::is_empty(out_)))
      throw InputError("output folder '" + out_ + "' exists and is not empty; choose another " +
                       flag);
    fs::remove_all(staging_);  // a leftover of an interrupted command of ours
    fs::create_directories(staging_);
  }
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  ~StagedFolder() {
    std::error_code ignored;
    if (!committed_) std::filesystem::remove_all(staging_, ignored);
  }
  const std::string& path() const { return staging_; }
  std::string file(const std::string& name) const { return staging_ + "/" + name; }
  void commit() {
    namespace fs = std::filesystem;
    if (fs::exists(out_)) fs::remove(out_);  // an empty folder given by the user
    fs::rename(staging_, out_);
    committed_ = true;
  }

 private:
  std::string out_, staging_;
  bool committed_ = false;
};

}  // namespace repose::cli
