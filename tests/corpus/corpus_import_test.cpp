// Every file of Debian's assimp test-model corpus (package assimp-testmodels, optional: the chunks
// are skipped when it is not installed) and every mesh of the repository through the real
// `vleader import`, each under an outside time and memory limit. What must hold for every file:
// no signal, no timeout, no internal error — exit code 0 (a map written), 1 or 2 (refused, the
// message names the file, no map left behind). The corpus is split into kChunks tests so that
// ctest runs them in parallel and each stays short (label `corpus`, docs/import.md "Budgets").

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scratch.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

constexpr int kChunks = 8;
// The budgets the import is given (--time-limit, --memory-limit) are well inside the outside
// limits, so a file that exhausts them must be refused by vleader itself, not killed: the wall
// limit allows for a machine loaded several times over, the address-space limit for the
// libraries mapped at start (about 1 GiB) besides the 2 GiB budget.
constexpr int kTimeLimitCpuSeconds = 2;
constexpr int kMemoryLimitGiB = 2;
constexpr int kWallSeconds = 180;
constexpr long kAddressSpaceKiB = 4L << 20;
// A refusal is one short message: the file's name and the reason (assimp's own text included).
constexpr std::size_t kMaxMessage = 2000;

std::vector<fs::path> filesUnder(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root, ec))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

struct Outcome {
  int rc = -1;  // exit code; -1 when a signal ended it
  std::string output;
};

Outcome import(const fs::path& mesh, const fs::path& map) {
  static int calls = 0;
  const fs::path log = fs::temp_directory_path() /
                       ("vleader_corpus_" + std::to_string(::getpid()) + "_" + std::to_string(calls++) + ".log");
  const std::string cmd = "ulimit -v " + std::to_string(kAddressSpaceKiB) + "; timeout -k 5 " +
                          std::to_string(kWallSeconds) + " '" + std::string(VLEADER_BINARY) + "' -q import '" +
                          mesh.string() + "' -o '" + map.string() + "' --time-limit " +
                          std::to_string(kTimeLimitCpuSeconds) + " --memory-limit " +
                          std::to_string(kMemoryLimitGiB) + " < /dev/null > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.output = readText(log);
  fs::remove(log);
  return o;
}

// The checks of one file; the exit code for the chunk's tally.
int checkOne(const fs::path& mesh, const fs::path& dir) {
  const fs::path map = dir / "map.yaml";
  fs::remove(map);
  const auto t0 = std::chrono::steady_clock::now();
  const Outcome o = import(mesh, map);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string shown = o.output.substr(0, kMaxMessage);
  EXPECT_NE(o.rc, 124) << mesh << ": killed after " << kWallSeconds << " s\n" << shown;
  EXPECT_TRUE(o.rc == 0 || o.rc == 1 || o.rc == 2) << mesh << ": exit " << o.rc << " after " << s << " s\n" << shown;
  if (o.rc == 0) {
    EXPECT_TRUE(fs::is_regular_file(map)) << mesh;
  }
  if (o.rc == 2) {
    EXPECT_NE(o.output.find(mesh.string()), std::string::npos) << mesh << "\n" << shown;
    EXPECT_LT(o.output.size(), kMaxMessage) << mesh << "\n" << shown;
    EXPECT_FALSE(fs::exists(map)) << mesh << ": a map was left behind by a refused import";
  }
  // Nothing but the map itself: no temporary file stays.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path(), map) << mesh << ": stray file " << e.path();
  return o.rc;
}

void checkAll(const std::vector<fs::path>& files, const std::string& name) {
  const fs::path dir = scratchDir("corpus_" + name);
  std::map<int, int> tally;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& f : files) ++tally[checkOne(f, dir)];
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << name << ": " << files.size() << " files in " << s << " s;";
  for (const auto& [rc, n] : tally) std::cout << " exit " << rc << ": " << n << ";";
  std::cout << "\n";
  fs::remove_all(dir);
}

class CorpusImport : public ::testing::TestWithParam<int> {};

TEST_P(CorpusImport, EveryFileEndsInAnExitCodeOfItsOwn) {
  const std::vector<fs::path> all = filesUnder(VLEADER_ASSIMP_MODELS);
  if (all.empty()) GTEST_SKIP() << VLEADER_ASSIMP_MODELS << " not found (Debian package assimp-testmodels)";
  std::vector<fs::path> chunk;
  for (std::size_t i = GetParam(); i < all.size(); i += kChunks) chunk.push_back(all[i]);
  checkAll(chunk, "chunk_" + std::to_string(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Chunk, CorpusImport, ::testing::Range(0, kChunks));

// The repository's own meshes, good and broken, under the same limits: always run.
TEST(CorpusImportOwn, EveryMeshOfTheRepositoryEndsInAnExitCodeOfItsOwn) {
  std::vector<fs::path> files;
  for (const auto& f : filesUnder(VLEADER_SHARED_MESHES))
    if (f.extension() != ".md") files.push_back(f);
  ASSERT_GE(files.size(), 10u);
  checkAll(files, "own");
}

}  // namespace
}  // namespace vleader::test
