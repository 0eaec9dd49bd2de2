// Hostile and extreme input through the real binary: never a crash, never a hang, never a
// destroyed file, and exit code 2 only for input that is really bad.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

const std::string kMesh = quoted(fs::path(VLEADER_SHARED_MESHES) / "box_1x2x3.stl");

// The followers come last, so that a test may append more.
const char* kSmallScenario =
    "name: small\nstart: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [3, 0, 1.5], tolerance: 0.3}\n"
    "simulation: {max_time: 30}\nformation:\n  followers:\n    - {p: 0.5, q: 0.4, r: 0}\n";

bool isCharacterDevice(const fs::path& p) { return fs::status(p).type() == fs::file_type::character; }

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

// validate blocked forever on a FIFO (as the scenario or as a map include) and read /dev/zero
// until it had taken 2 GB; every input that is not a regular file of bounded size is refused at once.
TEST(HostileInput, SpecialAndHugeInputFilesAreRefusedAtOnce) {
  const fs::path dir = scratchDir("special_in");
  ASSERT_EQ(::mkfifo((dir / "pipe.yaml").c_str(), 0600), 0);
  writeText(
      dir / "includes_pipe.yaml",
      "name: inc\nmap: {include: pipe.yaml}\nstart: {position: [0, 0, 1]}\ngoal: {position: [3, 0, 1]}\n"
      "formation: {followers: [{p: 0.5, q: 0}]}\n");
  fs::resize_file((writeText(dir / "huge.yaml", ""), dir / "huge.yaml"), (std::uintmax_t(64) << 20) + 1);
  for (const fs::path& in :
       {dir / "pipe.yaml", dir / "includes_pipe.yaml", fs::path("/dev/zero"), dir, dir / "huge.yaml"}) {
    std::string out;
    EXPECT_EQ(runVleader("validate " + quoted(in), &out), 2) << in << ": " << out;
    EXPECT_NE(out.find(in.filename() == "includes_pipe.yaml" ? "pipe.yaml" : in.string()), std::string::npos)
        << out;
    EXPECT_LT(out.size(), 400u) << out;
  }
  std::string out;
  EXPECT_EQ(runVleader("run " + quoted(dir / "pipe.yaml") + " -o " + quoted(dir / "out"), &out), 2) << out;
  EXPECT_EQ(runVleader("import " + quoted(dir / "pipe.yaml") + " -o " + quoted(dir / "map.yaml"), &out), 2)
      << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "map.yaml"));
}

// `run` and `plan` of `yaml` (written to DIR/scenario.yaml) end with exit code 2 within a minute,
// their message says `expected`, and nothing is written.
void expectRefusedBeforePlanning(const fs::path& dir, const std::string& yaml, const std::string& expected) {
  writeText(dir / "scenario.yaml", yaml);
  for (const std::string cmd : {"run", "plan"}) {
    std::string out;
    EXPECT_EQ(runVleader(cmd + " " + quoted(dir / "scenario.yaml") + " -o " + quoted(dir / "out"), &out, 60), 2)
        << out;
    EXPECT_NE(out.find((dir / "scenario.yaml").string() + ": " + expected), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A goal 10 km away at vt_max 1e-6 m/s once laid out billions of initial elements before
// anything was flown; the element count is bounded and named up front.
TEST(HostileInput, SlowFarGoalIsRefusedBeforeAllocating) {
  expectRefusedBeforePlanning(
      scratchDir("slow_far"),
      "name: slow\nstart: {position: [0, 0, 1.5]}\ngoal: {position: [10000, 0, 1.5]}\n"
      "limits: {vt_max: 0.000001}\nformation:\n  followers:\n    - {p: 0.5, q: 0.4}\n",
      "initial: the initial trajectory would need");
}

// A goal 2 km away at the default speed is 1250 elements of a dense problem: plan took more than
// 3.6 GB and two minutes for three iterations. It is refused at once, naming the key.
TEST(HostileInput, AGoalTwoKilometresAwayIsRefusedBeforePlanning) {
  expectRefusedBeforePlanning(scratchDir("two_km"),
                              "name: far\nstart: {position: [0, 0, 1.5]}\ngoal: {position: [2000, 0, 1.5]}\n"
                              "formation:\n  followers:\n    - {p: 0.5, q: 0.4}\n",
                              "initial: the initial trajectory would need 1256 elements of at most planner.dt_max 2 "
                              "s, more than the 500 allowed");
}

// `statistics.runs: 10000000` of seven weights took more than 2 GB before the first plan: the
// batch's (run, weight) tasks are laid out up front. The loader and `stats --runs` bound them.
TEST(HostileInput, AStatisticsBatchOfTooManyRunsIsRefusedUpFront) {
  const fs::path dir = scratchDir("many_runs");
  std::string yaml = readText(fs::path(VLEADER_SCENARIOS_DIR) / "statistics.yaml");
  const std::size_t at = yaml.find("  runs: 300");
  ASSERT_NE(at, std::string::npos);
  writeText(dir / "many.yaml", yaml.replace(at, 11, "  runs: 10000000"));
  std::string out;
  EXPECT_EQ(runVleader("validate " + quoted(dir / "many.yaml"), &out), 2) << out;
  EXPECT_NE(out.find("statistics.runs: 10000000 runs of 7 weights are 70000000, more than the 1000000"),
            std::string::npos)
      << out;
  EXPECT_EQ(runVleader("stats " + quoted(fs::path(VLEADER_SCENARIOS_DIR) / "statistics.yaml") + " -o " +
                           quoted(dir / "out") + " --runs 200000 --jobs 1",
                       &out, 60),
            2)
      << out;
  EXPECT_NE(out.find("--runs 200000 of 7 weights are 1400000 runs, more than the 1000000"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// `validate /etc/passwd` echoed the whole file: a plain scalar folds every following line into itself.
TEST(HostileInput, MessagesEchoNoMoreThanTheOffendingLine) {
  const fs::path dir = scratchDir("echo");
  writeText(dir / "passwd",
            "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n"
            "bin:x:2:2:bin:/bin:/usr/sbin/nologin\n");
  std::string out;
  EXPECT_EQ(runVleader("validate " + quoted(dir / "passwd"), &out), 2) << out;
  EXPECT_NE(out.find("root:x:0:0:root:/root:/bin/bash"), std::string::npos) << out;
  EXPECT_EQ(out.find("daemon"), std::string::npos) << out;
  writeText(dir / "long.yaml",
            std::string(kSmallScenario) + "robot_radius: \"" + std::string(5000, 'x') + "\"\n");
  EXPECT_EQ(runVleader("validate " + quoted(dir / "long.yaml"), &out), 2) << out;
  EXPECT_LT(out.size(), 300u) << out;
}

// `vleader CMD small.yaml -o DIR/out --no-figures` in a fresh scratch directory DIR: its exit code.
int flySmall(const std::string& cmd, const fs::path& dir, std::string* out) {
  writeText(dir / "small.yaml", kSmallScenario);
  return runVleader(cmd + " " + quoted(dir / "small.yaml") + " -o " + quoted(dir / "out") + " --no-figures", out);
}

// A list nested 1000 deep was refused as "malformed YAML: bad file" (yaml-cpp's words for its depth
// guard), which names no cause.
TEST(HostileInput, DeepNestingIsRefusedSayingSo) {
  const fs::path dir = scratchDir("deep");
  writeText(dir / "deep.yaml", "name: deep\nstart: {position: " + std::string(1000, '[') + std::string(1000, ']') +
                                   "}\n");
  std::string out;
  EXPECT_EQ(runVleader("validate " + quoted(dir / "deep.yaml"), &out), 2) << out;
  EXPECT_NE(out.find((dir / "deep.yaml").string() + ":2:"), std::string::npos) << out;
  EXPECT_NE(out.find("malformed YAML: lists or mappings nested more than about 500 levels deep"), std::string::npos)
      << out;
  EXPECT_LT(out.size(), 300u) << out;
}

// With no obstacles the summary printed the "infinitely far" sentinel as a 309-digit number.
TEST(HostileInput, SummaryWithoutObstaclesSaysNone) {
  const fs::path dir = scratchDir("no_obstacles");
  std::string out;
  const int rc = flySmall("run", dir, &out);
  EXPECT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_NE(out.find("min clearance none (no obstacles)"), std::string::npos) << out;
  EXPECT_NE(out.find("results in " + (dir / "out").string()), std::string::npos) << out;
  EXPECT_LT(out.size(), 400u) << out;
}

// plan writes no clearance into its summary, and its metrics say null, not the sentinel.
TEST(HostileInput, PlanWithoutObstaclesWritesNoSentinel) {
  const fs::path dir = scratchDir("plan_no_obstacles");
  std::string out;
  const int rc = flySmall("plan", dir, &out);
  EXPECT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_LT(out.size(), 400u) << out;
  const std::string metrics = readText(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"min_obstacle_distance\": null"), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find("e+300"), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find("00000000000000000000"), std::string::npos) << metrics;
}

// The atomic write renamed its temporary file over whatever the output path named.
TEST(HostileOutput, DeviceNodeIsRefusedAndLeftAlone) {
  ASSERT_TRUE(isCharacterDevice("/dev/null"));
  std::string out;
  EXPECT_EQ(runVleader("import " + kMesh + " -o /dev/null", &out), 2) << out;
  EXPECT_NE(out.find("/dev/null"), std::string::npos) << out;
  EXPECT_TRUE(isCharacterDevice("/dev/null"));
  const fs::path dir = scratchDir("device_out");
  writeText(dir / "small.yaml", kSmallScenario);
  EXPECT_EQ(runVleader("run " + quoted(dir / "small.yaml") + " -o /dev/null --no-figures", &out), 2) << out;
  EXPECT_EQ(runVleader("plan " + quoted(dir / "small.yaml") + " -o /dev/null --no-figures", &out), 2) << out;
  EXPECT_TRUE(isCharacterDevice("/dev/null"));
}

TEST(HostileOutput, FifoIsRefusedAndLeftAlone) {
  const fs::path dir = scratchDir("fifo_out");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  writeText(dir / "small.yaml", kSmallScenario);
  std::string out;
  EXPECT_EQ(runVleader("import " + kMesh + " -o " + quoted(dir / "pipe"), &out), 2) << out;
  EXPECT_NE(out.find("FIFO"), std::string::npos) << out;
  EXPECT_EQ(
      runVleader("run " + quoted(dir / "small.yaml") + " -o " + quoted(dir / "pipe") + " --no-figures", &out),
      2)
      << out;
  // Through a symbolic link the FIFO is refused as well, and the link is kept.
  fs::create_symlink("pipe", dir / "pipe_link");
  for (const std::string& args : {"import " + kMesh + " -o " + quoted(dir / "pipe_link"),
                                  "run " + quoted(dir / "small.yaml") + " -o " + quoted(dir / "pipe_link")}) {
    EXPECT_EQ(runVleader(args + (args[0] == 'r' ? " --no-figures" : ""), &out), 2) << out;
    EXPECT_NE(out.find("pipe_link: exists and is a FIFO"), std::string::npos) << out;
  }
  EXPECT_TRUE(fs::is_symlink(dir / "pipe_link"));
  EXPECT_EQ(fs::status(dir / "pipe").type(), fs::file_type::fifo);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3) << "stray files";
}

TEST(HostileOutput, DirectoryIsRefusedAsAMapFile) {
  const fs::path dir = scratchDir("dir_out");
  fs::create_directories(dir / "map.yaml");
  std::string out;
  EXPECT_EQ(runVleader("import " + kMesh + " -o " + quoted(dir / "map.yaml"), &out), 2) << out;
  EXPECT_TRUE(fs::is_directory(dir / "map.yaml"));
  EXPECT_TRUE(fs::is_empty(dir / "map.yaml"));
}

// A second run into the same directory left the first run's mrs/f2.txt and figures beside the
// new results; only vleader's own file names are removed, never other files.
TEST(HostileOutput, SecondResultLeavesNoFileOfTheFirst) {
  const fs::path dir = scratchDir("stale");
  writeText(dir / "three.yaml", std::string(kSmallScenario) +
                                    "    - {p: 0.5, q: -0.4, r: 0}\n"
                                    "    - {p: 1.0, q: 0, r: 0}\n");
  writeText(dir / "one.yaml", kSmallScenario);
  const fs::path out = dir / "out";
  std::string log;
  int rc = runVleader("run " + quoted(dir / "three.yaml") + " -o " + quoted(out), &log);
  ASSERT_TRUE(rc == 0 || rc == 1) << log;
  ASSERT_TRUE(fs::exists(out / "mrs" / "f3.txt"));
  ASSERT_FALSE(fs::is_empty(out / "figures"));
  writeText(out / "notes.txt", "mine\n");
  writeText(out / "mrs" / "readme.md", "mine\n");
  fs::create_symlink("notes.txt", out / "mrs" / "f9.txt");

  rc = runVleader("run " + quoted(dir / "one.yaml") + " -o " + quoted(out) + " --no-figures", &log);
  ASSERT_TRUE(rc == 0 || rc == 1) << log;
  EXPECT_TRUE(fs::exists(out / "mrs" / "f1.txt"));
  EXPECT_FALSE(fs::exists(out / "mrs" / "f2.txt"));
  EXPECT_FALSE(fs::exists(out / "mrs" / "f3.txt"));
  EXPECT_TRUE(fs::is_empty(out / "figures"));
  EXPECT_EQ(readText(out / "notes.txt"), "mine\n");
  EXPECT_EQ(readText(out / "mrs" / "readme.md"), "mine\n");
  EXPECT_TRUE(fs::is_symlink(out / "mrs" / "f9.txt"));

  rc = runVleader("plan " + quoted(dir / "one.yaml") + " -o " + quoted(out) + " --no-figures", &log);
  ASSERT_TRUE(rc == 0 || rc == 1) << log;
  EXPECT_FALSE(fs::exists(out / "events.json"));
  EXPECT_FALSE(fs::exists(out / "objectives.csv"));
  EXPECT_FALSE(fs::exists(out / "mrs" / "f1.txt"));
  EXPECT_TRUE(fs::exists(out / "mrs" / "leader.txt"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
}

// A symbolic link is written through: its target gets the new content, the link stays a link.
TEST(HostileOutput, SymlinkIsWrittenThrough) {
  const fs::path dir = scratchDir("symlink_out");
  fs::create_directories(dir / "maps");
  writeText(dir / "maps" / "real.yaml", "old\n");
  fs::create_symlink("maps/real.yaml", dir / "link.yaml");
  std::string out;
  ASSERT_EQ(runVleader("import " + kMesh + " -o " + quoted(dir / "link.yaml"), &out), 0) << out;
  EXPECT_TRUE(fs::is_symlink(dir / "link.yaml"));
  EXPECT_EQ(fs::read_symlink(dir / "link.yaml"), fs::path("maps/real.yaml"));
  EXPECT_NE(readText(dir / "maps" / "real.yaml").find("obstacles:"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2) << "stray files";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "maps"), fs::directory_iterator()), 1)
      << "stray files";

  // -o DIR through a link to a directory writes the results into that directory.
  fs::create_directories(dir / "results");
  fs::create_directory_symlink("results", dir / "results_link");
  writeText(dir / "small.yaml", kSmallScenario);
  const int rc = runVleader(
      "run " + quoted(dir / "small.yaml") + " -o " + quoted(dir / "results_link") + " --no-figures", &out);
  EXPECT_TRUE(rc == 0 || rc == 1) << out;
  EXPECT_TRUE(fs::is_symlink(dir / "results_link"));
  EXPECT_TRUE(fs::is_regular_file(dir / "results" / "metrics.json")) << out;
}

// `run -o FILE` named a regular file "not a regular file"; it is refused, kept, and named for what
// it is — also through a symbolic link to it.
TEST(HostileOutput, RegularFileAsOutputDirectoryIsRefusedAndKept) {
  const fs::path dir = scratchDir("file_out");
  writeText(dir / "small.yaml", kSmallScenario);
  writeText(dir / "results", "mine\n");
  fs::create_symlink("results", dir / "results_link");
  for (const std::string cmd : {"run", "plan"}) {
    for (const fs::path& o : {dir / "results", dir / "results_link"}) {
      std::string out;
      EXPECT_EQ(runVleader(cmd + " " + quoted(dir / "small.yaml") + " -o " + quoted(o) + " --no-figures", &out),
                2)
          << out;
      EXPECT_NE(out.find(o.string() + ": exists and is a regular file, not a directory"), std::string::npos)
          << out;
    }
  }
  EXPECT_EQ(readText(dir / "results"), "mine\n");
  EXPECT_TRUE(fs::is_symlink(dir / "results_link"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3) << "stray files";
}

// A dangling symbolic link as an output was written through: the file, and its missing
// directories, were created wherever the link pointed. It is refused and left as it is.
TEST(HostileOutput, DanglingSymlinkIsRefusedAndLeftAlone) {
  const fs::path dir = scratchDir("dangling_out");
  fs::create_symlink("elsewhere/map.yaml", dir / "link.yaml");
  fs::create_symlink("gone", dir / "results_link");
  writeText(dir / "small.yaml", kSmallScenario);
  std::string out;
  EXPECT_EQ(runVleader("import " + kMesh + " -o " + quoted(dir / "link.yaml"), &out), 2) << out;
  EXPECT_NE(out.find("link.yaml: is a symbolic link to"), std::string::npos) << out;
  EXPECT_NE(out.find("which does not exist"), std::string::npos) << out;
  for (const std::string cmd : {"run", "plan"}) {
    EXPECT_EQ(runVleader(cmd + " " + quoted(dir / "small.yaml") + " -o " + quoted(dir / "results_link") +
                             " --no-figures",
                         &out),
              2)
        << out;
    EXPECT_NE(out.find("results_link: is a symbolic link to"), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(dir / "elsewhere"));
  EXPECT_FALSE(fs::exists(dir / "gone"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.yaml"));
  EXPECT_TRUE(fs::is_symlink(dir / "results_link"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3) << "stray files";
}

// A scenario name with byte 0xFF passed validation, then the JSON writer failed after
// trajectory.csv had been written: "bad input, nothing written" was not true.
TEST(HostileInput, InvalidUtf8NameIsRefusedBeforeAnythingIsWritten) {
  const fs::path dir = scratchDir("utf8_name");
  std::string yaml = kSmallScenario;
  yaml.replace(0, 11, "name: \"sm\xff" "all\"\n");
  writeText(dir / "bad.yaml", yaml);
  for (const std::string cmd : {"validate", "run", "plan"}) {
    std::string out;
    const std::string args = cmd == "validate" ? "" : " -o " + quoted(dir / "out") + " --no-figures";
    EXPECT_EQ(runVleader(cmd + " " + quoted(dir / "bad.yaml") + args, &out), 2) << cmd << "\n" << out;
    EXPECT_NE(out.find("bad.yaml:1:"), std::string::npos) << out;
    EXPECT_NE(out.find("not valid UTF-8"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir / "out")) << cmd;
  }
}

// render.width 16384 was accepted, then refused by the renderer after the flight as an internal
// error, beside the files already written.
TEST(HostileInput, FigureTooLargeToRenderIsRefusedBeforeTheFlight) {
  const fs::path dir = scratchDir("huge_figure");
  writeText(dir / "wide.yaml", std::string(kSmallScenario) + "render: {width: 16384}\n");
  std::string out;
  EXPECT_EQ(runVleader("run " + quoted(dir / "wide.yaml") + " -o " + quoted(dir / "out"), &out), 2) << out;
  EXPECT_NE(out.find("render.width"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A run that ends at max_time no closer to the goal than it began says that it made no progress,
// not only that time ran out. Half a second from rest moves the leader a few centimetres.
TEST(HostileInput, ARunThatMakesNoProgressSaysSo) {
  const fs::path dir = scratchDir("no_progress");
  std::string yaml = kSmallScenario;
  yaml.replace(yaml.find("max_time: 30"), 12, "max_time: 0.5");
  writeText(dir / "stuck.yaml", yaml);
  std::string out;
  EXPECT_EQ(runVleader("run " + quoted(dir / "stuck.yaml") + " -o " + quoted(dir / "out") + " --no-figures", &out),
            1)
      << out;
  EXPECT_NE(out.find("made no progress"), std::string::npos) << out;
  const std::string metrics = readText(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"status\": \"max_time\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("made no progress: the leader ended"), std::string::npos) << metrics;
}

// The office's outputs (the hull vertex order in scene.json, and flight_3d.png) changed with the
// length of the -o path. Two plans into a short and a 200-character path must be byte-identical.
TEST(HostileOutput, ResultsDoNotDependOnTheOutputPath) {
  const fs::path dir = scratchDir("path_length");
  const fs::path short_out = dir / "a";
  const fs::path long_out = dir / (std::string(100, 'x') + "/" + std::string(100, 'y'));
  const std::string office = quoted(fs::path(VLEADER_SCENARIOS_DIR) / "office.yaml");
  std::string out;
  for (const fs::path& o : {short_out, long_out}) {
    const int rc = runVleader("plan " + office + " -o " + quoted(o), &out);
    ASSERT_TRUE(rc == 0 || rc == 1) << out;
  }
  for (const std::string f : {"scene.json", "trajectory.csv", "figures/flight_3d.png", "figures/flight_top.png",
                              "figures/plan.png"}) {
    const std::string a = readText(short_out / f), b = readText(long_out / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between -o paths of " << short_out.string().size() << " and "
                        << long_out.string().size() << " characters";
  }
}

// A full disk while the figures were written ended as an "internal error" (exit 3) with libpng's
// own line on the console. A file-size limit makes every write past 4 KiB fail as a full disk
// does (SIGXFSZ ignored, so write() returns the error): the result logs, smaller, are written
// whole; the first figure fails, named, with exit code 2 and no temporary file left behind.
TEST(HostileOutput, AFullDiskIsAWriteErrorNamingTheFile) {
  const fs::path dir = scratchDir("full_disk");
  writeText(dir / "small.yaml", kSmallScenario);
  const fs::path log = dir / "console.txt";
  const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 4; '" + std::string(VLEADER_BINARY) + "' run " +
                          quoted(dir / "small.yaml") + " -o " + quoted(dir / "out") + "\" < /dev/null > " +
                          quoted(log) + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = readText(log);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("figures/"), std::string::npos) << out;
  EXPECT_NE(out.find(".png: write failed"), std::string::npos) << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
  EXPECT_EQ(out.find("libpng"), std::string::npos) << out;
  EXPECT_NE(readText(dir / "out" / "metrics.json").find("\"status\""), std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
}

// `stats` ignored write errors on its partial-results file and solved on to the end of the batch
// with nothing recorded. A 1 KiB file-size limit (SIGXFSZ ignored) fails the appends after a few
// runs: the batch stops there with exit code 2, naming the file, and writes no runs.csv.
TEST(HostileOutput, AStatisticsBatchStopsAtAWriteErrorOfItsPartialResults) {
  const fs::path dir = scratchDir("stats_full_disk");
  const fs::path log = dir / "console.txt";
  const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 1; '" + std::string(VLEADER_BINARY) + "' stats " +
                          quoted(fs::path(VLEADER_SCENARIOS_DIR) / "statistics.yaml") + " -o " +
                          quoted(dir / "out") + " --runs 40 --weights 0 --jobs 1 --no-figures\" < /dev/null > " +
                          quoted(log) + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = readText(log);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("runs.partial.csv: write failed"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out" / "runs.csv"));
}

// The Slurm example of docs/statistics.md put `-q` after the subcommand, where vleader refused it.
// The global flags (-q, -v) are now accepted on either side of the subcommand, so every command
// line the docs show works as written: both orders give the same exit code and the same (empty)
// output.
TEST(HostileInput, GlobalFlagsWorkOnEitherSideOfTheSubcommand) {
  const std::string scenario = quoted(fs::path(VLEADER_SCENARIOS_DIR) / "corridor.yaml");
  std::string after, before;
  EXPECT_EQ(runVleader("validate -q " + scenario, &after), 0) << after;
  EXPECT_EQ(runVleader("-q validate " + scenario, &before), 0) << before;
  EXPECT_EQ(after, before);
  EXPECT_EQ(after, "");
}

}  // namespace
}  // namespace vleader::test
