// An output folder written whole or not at all: files go into a fresh hidden sibling
// `.NAME.partial-XXXXXX`, which commit() renames to NAME; if commit() is never reached (an
// error), the staging folder is removed, unless keep() says it holds a checkpoint to resume
// from. Nothing the command did not create is ever removed: the staging name is made unique
// by mkdtemp, which never reuses an existing entry, and a resumed run adopts the staging
// folder its checkpoint is in.
#pragma once

#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/errors.hpp"

namespace repose {

// The default output folder of a command: runs/<name>-<local time as YYYYmmdd-HHMMSS>.
inline std::string default_output_folder(const std::string& name) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + name + "-" + stamp;
}

// `out` as an output folder's path: trailing separators stripped and lexically normalised.
// Throws InputError naming `flag` for paths that cannot be a folder of the command's own
// (empty, `.`, `..`, the root); nothing is created.
inline std::filesystem::path output_folder_path(const std::string& out, const std::string& flag) {
  namespace fs = std::filesystem;
  fs::path p = fs::path(out).lexically_normal();
  // lexically_normal keeps one trailing separator ("a/b/" -> "a/b/"): drop it.
  while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
  const std::string name = p.filename().string();
  if (out.empty() || name.empty() || name == "." || name == "..")
    throw InputError(flag + " '" + out +
                     "': not a new folder name (give a folder to create, e.g. --out results/run1)");
  return p;
}

// `out` as a new output folder (see output_folder_path). Throws InputError naming `flag` also
// for an existing entry that is not an empty folder; nothing is created.
inline std::filesystem::path checked_output_folder(const std::string& out,
                                                   const std::string& flag) {
  namespace fs = std::filesystem;
  const fs::path p = output_folder_path(out, flag);
  if (fs::exists(p) && !(fs::is_directory(p) && fs::is_empty(p)))
    throw InputError("output folder '" + p.string() + "' exists and is not empty; choose another " +
                     flag);
  return p;
}

// `out` as an output file (written by write_file_atomically): refused at once, before a long
// command, when it names a folder (empty, ending in a separator, `.`, `..` or an existing
// folder) rather than after the work is done.
inline void check_output_file(const std::string& out, const std::string& flag) {
  namespace fs = std::filesystem;
  const fs::path p(out);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == ".." || fs::is_directory(p))
    throw InputError(flag + " '" + out + "': a file name is needed, not a folder (e.g. " + flag +
                     " results/bench.json)");
}

class StagedFolder {
 public:
  // Throws InputError (see checked_output_folder) before creating anything.
  StagedFolder(const std::string& out, const std::string& flag)
      : out_(checked_output_folder(out, flag).string()) {
    namespace fs = std::filesystem;
    const fs::path parent = fs::path(out_).parent_path();
    create_parents(parent.empty() ? fs::path(".") : parent);
    std::string hidden = ".";  // appended piece by piece: GCC 12 misreads "." + name (-Wrestrict)
    hidden.append(fs::path(out_).filename().string()).append(".partial-");
    staging_ = make_unique_folder(parent / hidden);
  }
  // Continues in an existing staging folder of `out` (a resumed run's).
  struct Adopt {};
  StagedFolder(Adopt, const std::string& out, const std::string& staging)
      : out_(out), staging_(staging) {}
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  ~StagedFolder() {
    if (committed_ || kept_) return;
    std::error_code ignored;
    std::filesystem::remove_all(staging_, ignored);  // ours: made by make_unique_folder
    // Parent folders this command created, innermost first, only while still empty.
    for (const auto& d : created_parents_) std::filesystem::remove(d, ignored);
  }
  const std::string& path() const { return staging_; }
  const std::string& final_path() const { return out_; }
  std::string file(const std::string& name) const { return staging_ + "/" + name; }
  // Leaves the staging folder in place if commit() is not reached (it holds a checkpoint).
  void keep() { kept_ = true; }
  // rename(2) replaces an empty folder and fails on a non-empty one, so a folder that
  // someone filled meanwhile is never clobbered; the results are then kept where they are.
  void commit() {
    std::error_code ec;
    std::filesystem::rename(staging_, out_, ec);
    if (ec) {
      committed_ = true;  // keep the results: the user can move them by hand
      throw std::runtime_error("cannot rename '" + staging_ + "' to '" + out_ + "': " +
                               ec.message() + "; the results are kept in '" + staging_ + "'");
    }
    committed_ = true;
  }

 private:
  void create_parents(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::vector<fs::path> missing;
    for (fs::path d = dir; !d.empty() && !fs::exists(d); d = d.parent_path()) {
      missing.push_back(d);
      if (d == d.parent_path()) break;
    }
    fs::create_directories(dir);
    created_parents_ = missing;  // innermost first
  }

  // mkdtemp(3): prefix + six random characters; an existing entry of that name makes it try
  // another, never reuse it. It creates the folder with mode 0700; the results folder gets
  // the usual mode (0777 less the umask), as mkdir would give it.
  static std::string make_unique_folder(const std::filesystem::path& prefix) {
    std::string name = prefix.string() + "XXXXXX";
    if (::mkdtemp(name.data()) == nullptr)
      throw std::runtime_error("cannot create a staging folder '" + name +
                               "': " + std::strerror(errno));
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(name.c_str(), 0777 & ~mask);
    return name;
  }

  std::string out_, staging_;
  std::vector<std::filesystem::path> created_parents_;
  bool committed_ = false, kept_ = false;
};

// The staging folders `.NAME.partial-*` beside `out` that hold `file`, newest first.
inline std::vector<std::string> staging_folders_with(const std::string& out,
                                                     const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p = output_folder_path(out, "--resume");
  const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = "." + p.filename().string() + ".partial-";
  std::vector<std::pair<fs::file_time_type, std::string>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !e.is_directory()) continue;
    const fs::path f = e.path() / file;
    if (fs::is_regular_file(f)) found.emplace_back(fs::last_write_time(f), e.path().string());
  }
  std::sort(found.begin(), found.end(), std::greater<>());
  std::vector<std::string> folders;
  for (auto& [time, path] : found) folders.push_back(std::move(path));
  return folders;
}

}  // namespace repose
