// readFile refuses at once what is not a readable regular file of bounded size, naming it.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "scratch.hpp"
#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;
using test::scratchDir;

std::string problemOf(const std::string& path, std::size_t max_bytes = kMaxTextInputBytes) {
  try {
    readFile(path, max_bytes);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    return e.problem();
  }
  return "";
}

TEST(ReadFile, ReadsARegularFile) {
  const fs::path dir = scratchDir("regular");
  std::ofstream(dir / "a.txt") << "hello\n";
  EXPECT_EQ(readFile((dir / "a.txt").string()), "hello\n");
}

// A FIFO once blocked `validate` forever: it is refused without waiting for a writer.
TEST(ReadFile, RefusesAFifoWithoutBlocking) {
  const fs::path dir = scratchDir("fifo");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  EXPECT_EQ(problemOf((dir / "pipe").string()), "is a FIFO, not a regular file");
}

// `validate /dev/zero` once read until it had taken 2 GB.
TEST(ReadFile, RefusesDevicesDirectoriesAndMissingFiles) {
  EXPECT_EQ(problemOf("/dev/zero"), "is a character device, not a regular file");
  EXPECT_EQ(problemOf(scratchDir("dir").string()), "is a directory, not a file");
  EXPECT_EQ(problemOf((scratchDir("missing") / "none.yaml").string()), "file not found");
}

TEST(ReadFile, RefusesAFileAboveTheLimit) {
  const fs::path dir = scratchDir("big");
  std::ofstream(dir / "big.txt") << std::string(11, 'x');
  EXPECT_NE(problemOf((dir / "big.txt").string(), 10).find("more than the limit"), std::string::npos);
  EXPECT_EQ(readFile((dir / "big.txt").string(), 11).size(), 11u);
}

}  // namespace
}  // namespace vleader
