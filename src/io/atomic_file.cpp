// Temporary-file-then-rename writing, with a temporary no other process can pre-create.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace repose {
namespace {

// Twelve random letters and digits: with O_EXCL a name that exists (pre-created by another
// process, or a symbolic link planted there) is never opened, only skipped.
std::string random_suffix() {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 rng{std::random_device{}()};
  std::uniform_int_distribution<int> pick(0, sizeof kChars - 2);
  std::string s(12, ' ');
  for (char& ch : s) ch = kChars[pick(rng)];
  return s;
}

// Creates a fresh file beside the target, mode 0666 less the umask (applied by open itself,
// as for any file a program creates), and returns its descriptor and name.
int create_temporary(const std::string& path, std::string& tmp) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    tmp = path + ".tmp." + random_suffix();
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST) break;
  }
  throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
}

bool write_all(int fd, const std::string& contents) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  std::string tmp;
  const int fd = create_temporary(path, tmp);
  const bool written = write_all(fd, contents);
  const int saved = errno;
  if (::close(fd) != 0 || !written) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + tmp +
                             "': " + std::strerror(written ? errno : saved) + " (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}

}  // namespace repose
