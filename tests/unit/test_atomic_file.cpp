// Atomic writes: the file appears whole with mode 0666 less the umask, no temporary is left
// behind (also when the rename fails), and a file or link planted where a temporary might go is
// never written through.
#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace repose {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/repose-atomic-XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    dir = name;
  }
  void TearDown() override { fs::remove_all(dir); }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
  }
  fs::path dir;
};

TEST_F(AtomicFile, WritesTheWholeTextAndLeavesNoTemporary) {
  const fs::path target = dir / "result.json";
  write_file_atomically(target.string(), "first\n");
  write_file_atomically(target.string(), "second, longer\n");
  EXPECT_EQ(read_text(target), "second, longer\n");
  EXPECT_EQ(entries(), 1);  // only result.json
}

TEST_F(AtomicFile, ModeIsReadWriteLessTheUmask) {
  for (const mode_t mask : {mode_t{022}, mode_t{077}, mode_t{002}}) {
    const mode_t old = ::umask(mask);
    std::string name = "f";  // appended: GCC 12 misreads "f" + text (-Wrestrict)
    name += std::to_string(mask);
    const fs::path target = dir / name;
    write_file_atomically(target.string(), "x");
    ::umask(old);
    struct stat st {};
    ASSERT_EQ(::stat(target.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0666 & ~mask) << "umask " << mask;
  }
}

// The temporary's name of a predictable scheme (the path, ".tmp.", the process id), planted
// beforehand as a link to another file: the write must not follow it.
TEST_F(AtomicFile, NeverWritesThroughAPlantedLink) {
  const fs::path victim = dir / "victim";
  { std::ofstream(victim) << "keep me"; }
  const fs::path target = dir / "out.csv";
  const fs::path planted = target.string() + ".tmp." + std::to_string(::getpid());
  fs::create_symlink(victim, planted);
  write_file_atomically(target.string(), "new contents");
  EXPECT_EQ(read_text(victim), "keep me");
  EXPECT_EQ(read_text(target), "new contents");
  EXPECT_FALSE(fs::is_symlink(target));
  EXPECT_TRUE(fs::is_symlink(planted));  // left alone
}

// A target that cannot be replaced (a folder): the error names it and the temporary is gone.
TEST_F(AtomicFile, FailedRenameThrowsAndLeavesNoTemporary) {
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");
  try {
    write_file_atomically(target.string(), "x");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot rename"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 1);  // only the folder
}

}  // namespace
}  // namespace repose
