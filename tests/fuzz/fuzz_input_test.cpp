// Hostile variants of every shipped scenario and map (tests/fuzz/hostile_mutator.hpp, a fixed
// seed: the same variants on every run) through the loader in-process, a sample of them through
// the real `vleader validate`, the accepted scenario variants' sample through `vleader plan`, and
// every broken mesh through `vleader import`. What must hold: no crash, no hang, no exception other
// than InputError, exit codes in {0, 1, 2}, and every refusal names the file in a short message.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "hostile_mutator.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;
using fuzz::Rng;
using fuzz::Variant;

constexpr std::uint64_t kSeed = 20240611;
// A message quotes at most one line of the file, cut at 60 characters; the key path and the
// reason come on top (docs/scenario-format.md).
constexpr std::size_t kMaxMessage = 1000;
// One variant through the loader, in CPU seconds of this process (the loader is single-threaded):
// a hang detector that a loaded machine does not trip (wall time did, at 11 s under a load of 12).
constexpr double kMaxValidateSeconds = 10.0;
constexpr int kBinarySeconds = 60;            // one `vleader` run (its timeout)
constexpr std::size_t kValidateThroughBinaryEvery = 25;
constexpr std::size_t kPlans = 12;
// The shipped formations have at most 10 followers: one finding a robot at the start and at the
// goal, one a follower pair.
constexpr std::size_t kMaxProblemsPerRule = 50;

struct Shipped {
  fs::path path;      // in the source tree
  bool map;           // under maps/
  std::size_t count;  // variants
};

// Small files get many variants; the imported maps (hundreds of hulls, seconds to check) and
// the scenarios that include them only a few.
std::vector<Shipped> shippedFiles() {
  std::vector<Shipped> out;
  const fs::path root = fs::path(VLEADER_SCENARIOS_DIR).parent_path();
  for (const char* dir : {"scenarios", "maps"}) {
    for (const auto& e : fs::directory_iterator(root / dir)) {
      if (e.path().extension() != ".yaml") continue;
      const std::string text = readText(e.path());
      const bool map = std::string(dir) == "maps";
      const std::size_t count = text.size() > 100000                       ? 8
                                : text.size() > 10000                      ? 20
                                : text.find("include:") != std::string::npos ? 20
                                                                             : 130;
      out.push_back({e.path(), map, count});
    }
  }
  std::sort(out.begin(), out.end(), [](const Shipped& a, const Shipped& b) { return a.path < b.path; });
  return out;
}

// Global plans are capped at a few iterations so that the sample stays fast: the fuzzing is about
// the input, not the optimiser.
std::string withFewIterations(std::string text) {
  const std::size_t at = text.find("max_iterations:");
  if (at != std::string::npos) {
    text.replace(at, text.find('\n', at) - at, "max_iterations: 5");
  } else if (text.find("\nplanner:\n") != std::string::npos) {
    text.insert(text.find("\nplanner:\n") + 10, "  max_iterations: 5\n");
  }
  return text;
}

struct Written {
  fs::path path;
  std::string what;
  bool map;
};

class FuzzInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratchDir("fuzz");
    fs::create_directories(dir_ / "scenarios");
    fs::create_directories(dir_ / "maps");
    // The scenarios include ../maps/*.yaml: the shipped maps stay next to the variants.
    for (const auto& s : shippedFiles())
      if (s.map) fs::copy_file(s.path, dir_ / "maps" / s.path.filename());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::vector<Written> writeVariants() {
    std::vector<Written> out;
    Rng rng(kSeed);
    for (const auto& s : shippedFiles()) {
      const std::string base = s.map ? readText(s.path) : withFewIterations(readText(s.path));
      for (std::size_t i = 0; i < s.count; ++i) {
        const Variant v = fuzz::mutate(base, rng);
        const fs::path p =
            dir_ / (s.map ? "maps" : "scenarios") / (s.path.stem().string() + "_" + std::to_string(i) + ".yaml");
        writeText(p, v.text);
        out.push_back({p, s.path.filename().string() + ": " + v.what, s.map});
      }
    }
    return out;
  }

  static fs::path dir_;
};
fs::path FuzzInput::dir_;

// Exit 2 must name the file, each problem in a short message: one line, and for a rule of
// planning a second line with its hint (scenario_checks.hpp). A scenario that loads may break
// several rules at once: every one is reported, at most one per follower and rule.
void expectNamedRefusal(const std::string& out, const Written& w) {
  EXPECT_NE(out.find(w.path.string()), std::string::npos) << w.what << "\n" << out.substr(0, kMaxMessage);
  std::size_t problems = 0, at = 0;
  while (at < out.size()) {
    const std::size_t end = std::min(out.find('\n', at), out.size());
    EXPECT_LT(end - at, kMaxMessage) << w.what << "\n" << out.substr(at, kMaxMessage);
    if (out.compare(at, 2, "  ") != 0) ++problems;
    at = end + 1;
  }
  EXPECT_LE(problems, 3 * kMaxProblemsPerRule) << w.what << "\n" << out.substr(0, kMaxMessage);
}

TEST_F(FuzzInput, EveryVariantIsAcceptedOrRefusedByTheLoaderNamingTheFile) {
  const auto variants = writeVariants();
  ASSERT_GE(variants.size(), 1000u);
  std::size_t refused = 0;
  for (const auto& w : variants) {
    // CPU time, not wall time: inside the suite's `ctest -j 2` on a shared machine one variant's
    // wall time reached 13 s, while all 1116 variants take about 12 s of CPU; a hang still shows.
    const std::clock_t t0 = std::clock();
    std::vector<std::string> problems;
    try {
      problems = validateFile(w.path.string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << w.what << ": not an InputError: " << e.what();
      continue;
    }
    const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    EXPECT_LT(s, kMaxValidateSeconds) << w.what;
    if (problems.empty()) continue;
    ++refused;
    std::string all;
    for (const auto& p : problems) {
      EXPECT_NE(p.find(w.path.string()), std::string::npos) << w.what << "\n" << p.substr(0, kMaxMessage);
      all += p + "\n";
    }
    expectNamedRefusal(all, w);
  }
  // Most variants are broken, but some must pass, or the mutator tests nothing past the parser.
  EXPECT_GT(refused, variants.size() / 2);
  EXPECT_LT(refused, variants.size() - 50);
  std::cout << variants.size() << " variants, " << refused << " refused\n";
}

TEST_F(FuzzInput, ASampleThroughTheBinaryEndsInAnExitCodeOfItsOwn) {
  const auto variants = writeVariants();
  std::size_t plans = 0;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const Written& w = variants[i];
    const bool sampled = i % kValidateThroughBinaryEvery == 0;
    const bool plan_candidate = !w.map && plans < kPlans && i % 7 == 0;
    if (!sampled && !plan_candidate) continue;
    const bool accepted = validateFile(w.path.string()).empty();
    if (sampled) {
      std::string out;
      const int rc = runVleader("validate '" + w.path.string() + "'", &out, kBinarySeconds);
      EXPECT_EQ(rc, accepted ? 0 : 2) << w.what << "\n" << out.substr(0, kMaxMessage);
      if (rc == 2) expectNamedRefusal(out, w);
    }
    // Accepted scenario variants, spread over the files (every 7th, up to kPlans).
    if (!accepted || !plan_candidate) continue;
    ++plans;
    std::string out;
    const fs::path result = dir_ / ("plan_" + std::to_string(i));
    const int rc =
        runVleader("plan '" + w.path.string() + "' -o '" + result.string() + "' --no-figures", &out, kBinarySeconds);
    // validate said ok: plan refuses nothing before planning (the same checks, scenario_checks.hpp).
    EXPECT_TRUE(rc == 0 || rc == 1) << w.what << ": exit " << rc << "\n" << out.substr(0, kMaxMessage);
  }
  EXPECT_EQ(plans, kPlans);
}

TEST_F(FuzzInput, EveryBrokenMeshIsRefusedByImportNamingIt) {
  std::size_t meshes = 0;
  for (const auto& e : fs::directory_iterator(fs::path(VLEADER_SHARED_MESHES) / "bad")) {
    ++meshes;
    const fs::path map = dir_ / (e.path().stem().string() + "_map.yaml");
    std::string out;
    const int rc = runVleader("import '" + e.path().string() + "' -o '" + map.string() + "'", &out, kBinarySeconds);
    EXPECT_EQ(rc, 2) << e.path() << "\n" << out;
    EXPECT_NE(out.find(e.path().string()), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(map)) << e.path();
  }
  EXPECT_GE(meshes, 4u);
}

}  // namespace
}  // namespace vleader::test
