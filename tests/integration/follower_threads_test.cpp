// The followers' problems are solved in parallel (FlightSetup::threads, `vleader run --threads`):
// every follower sees the others' previous plans (Jacobi) and the outcomes are merged in follower
// order, so a flight is the same on one thread as on two, file for file, byte for byte.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "scratch.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

// metrics.json without its wall-clock measures (the `_ms` keys, scalars and objects), as
// scripts/output-digest strips them: what is left is what the flight computed.
std::string withoutTimings(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  bool skip = false;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    const std::string body = first == std::string::npos ? "" : line.substr(first);
    if (skip) {
      if (body == "}" || body == "},") skip = false;
      continue;
    }
    const auto key_end = body.find("_ms\": ");
    if (!body.empty() && body[0] == '"' && key_end != std::string::npos && body.find('"', 1) == key_end + 3) {
      skip = body.back() == '{';
      continue;
    }
    out += line + "\n";
  }
  return out;
}

TEST(FollowerThreads, LargeFormationIsTheSameOnOneAndTwoThreads) {
  const fs::path dir = scratchDir("follower_threads");
  const std::string scenario = std::string(VLEADER_SCENARIOS_DIR) + "/large_formation.yaml";
  for (const char* threads : {"1", "2"}) {
    std::string out;
    ASSERT_EQ(runVleader("run " + scenario + " -o " + (dir / threads).string() + " --no-figures --threads " + threads,
                         &out),
              0)
        << out;
  }
  const fs::path one = dir / "1", two = dir / "2";
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(one)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), one);
    ASSERT_TRUE(fs::exists(two / rel)) << rel;
    if (rel == "metrics.json") {
      const std::string a = readText(one / rel);
      // The stripping must leave the metrics (and take something: the solve times).
      ASSERT_NE(withoutTimings(a).find("\"time_of_flight\""), std::string::npos);
      ASSERT_LT(withoutTimings(a).size(), a.size());
      EXPECT_EQ(withoutTimings(a), withoutTimings(readText(two / rel)));
    } else {
      EXPECT_EQ(readText(one / rel), readText(two / rel)) << rel;
    }
    ++compared;
  }
  // trajectory.csv, scene.json, events.json, objectives.csv, metrics.json and mrs/ of the leader
  // and the 10 followers.
  EXPECT_EQ(compared, 16);
  for (const char* file : {"trajectory.csv", "events.json", "objectives.csv", "metrics.json", "mrs/f10.txt"})
    EXPECT_TRUE(fs::exists(one / file)) << file;
}

}  // namespace
}  // namespace vleader::test
