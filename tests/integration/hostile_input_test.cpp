// Hostile and extreme input through the real binary: never a crash, never a hang, never a
// destroyed file, and exit code 2 only for input that is really bad.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// 50 followers in single file behind the leader: SLSQP's subproblem breaks down on the long
// column and once handed the follower problem a NaN iterate, which ended as "bad input".
TEST(HostileInput, LongSingleFileColumnFliesToAnOutcome) {
  const fs::path dir = scratchDir("column");
  std::string yaml =
      "name: column\nrobot_radius: 0.1\nmin_separation: 0.25\n"
      "start: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [5, 0, 1.5], tolerance: 0.3}\n"
      "simulation: {max_time: 20}\nformation:\n  followers:\n";
  for (int i = 1; i <= 50; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "    - {p: %.1f, q: 0, r: 0}\n", 0.3 * i);
    yaml += line;
  }
  writeText(dir / "column.yaml", yaml);
  std::string out;
  const int rc =
      runVleader("run " + quoted(dir / "column.yaml") + " -o " + quoted(dir / "out") + " --no-figures", &out);
  EXPECT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "metrics.json")) << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "out" / "mrs" / "f50.txt")) << out;
}

// A box centred beyond ~1.3e154 m passed validation and crashed the broad phase of run and plan.
TEST(HostileInput, FarObstacleIsBadInputForEveryCommand) {
  const fs::path dir = scratchDir("far_box");
  writeText(dir / "far.yaml",
            "name: far\nmap:\n  obstacles:\n"
            "    - {type: box, center: [2e154, 0, 1.5], size: [1, 1, 1]}\n"
            "    - {type: box, center: [2.5, 3, 1.5], size: [1, 1, 1]}\n"
            "start: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [5, 0, 1.5], tolerance: 0.3}\n"
            "formation:\n  followers:\n    - {p: 0.5, q: 0.4, r: 0}\n");
  for (const std::string cmd : {"validate", "run", "plan"}) {
    std::string out;
    const std::string target =
        cmd == "validate" ? "" : " -o " + quoted(dir / ("out_" + cmd)) + " --no-figures";
    EXPECT_EQ(runVleader(cmd + " " + quoted(dir / "far.yaml") + target, &out), 2) << cmd << ": " << out;
    EXPECT_NE(out.find("map.obstacles[0].center[0]"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir / ("out_" + cmd))) << cmd;
  }
}

}  // namespace
}  // namespace vleader::test
