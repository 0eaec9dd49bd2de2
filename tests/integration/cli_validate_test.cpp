// `vleader validate` through the real binary: each planning rule refuses a scenario that breaks
// it (exit code 2) naming the file, the offending key's line and the distance found and needed;
// `run` and `plan` refuse the same scenarios before anything is written; every shipped scenario
// passes.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace vleader::test {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

int lineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return at == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// A wall along y = 1.1 north of a flight east; robot radius 0.15 m, safety distance 0.2 m.
const std::string kHead =
    "name: t\nrobot_radius: 0.15\nsafety_distance: 0.2\nmin_separation: 0.3\n"
    "map:\n  obstacles:\n    - {name: wall, type: box, center: [3, 1.1, 1.5], size: [6, 0.2, 3]}\n";
const std::string kFormation = "formation:\n  followers:\n    - {p: 0.5, q: 0.4}\n    - {p: 0.5, q: -0.4}\n";
const std::string kStartGoal = "start: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [6, 0, 1.5]}\n";

struct Refusal {
  std::string output;
  fs::path file;
};

// validate refuses `yaml` (exit 2) with "FILE:LINE:" where LINE holds `line_needle`, and every
// one of `words` (the distances) in its output.
Refusal expectRefused(const std::string& name, const std::string& yaml, const std::string& line_needle,
                      const std::vector<std::string>& words) {
  const fs::path dir = scratchDir("validate_" + name);
  Refusal r;
  r.file = dir / (name + ".yaml");
  writeText(r.file, yaml);
  const int rc = runVleader("validate " + quoted(r.file), &r.output, 120);
  EXPECT_EQ(rc, 2) << r.output;
  const std::string at = r.file.string() + ":" + std::to_string(lineOf(yaml, line_needle)) + ":";
  EXPECT_NE(r.output.find(at), std::string::npos) << "expected " << at << " in:\n" << r.output;
  for (const auto& w : words) EXPECT_NE(r.output.find(w), std::string::npos) << "no '" << w << "' in:\n" << r.output;
  EXPECT_NE(r.output.find("hint: "), std::string::npos) << r.output;
  return r;
}

TEST(ValidateChecks, FollowersWithTheSameOffset) {
  expectRefused("same_offset",
                kHead + kStartGoal + "formation:\n  followers:\n    - {p: 0.5, q: 0.4}\n    - {p: 0.5, q: 0.4, r: 0}\n",
                "r: 0}", {"same offset as follower 1", "0.300 m"});
}

TEST(ValidateChecks, FollowersCloserThanMinSeparation) {
  expectRefused("separation",
                kHead + kStartGoal + "formation:\n  followers:\n    - {p: 0.5, q: 0.1}\n    - {p: 0.5, q: -0.1}\n",
                "q: -0.1", {"0.200 m from follower 1", "min_separation 0.300 m"});
}

TEST(ValidateChecks, TheLeaderNotInFront) {
  expectRefused("leader_front",
                kHead + kStartGoal + "formation:\n  followers:\n    - {p: -0.5, q: 0.3}\n    - {p: -0.5, q: -0.3}\n",
                "p: -0.5, q: 0.3", {"not in front", "0.500 m", "0.300 m"});
}

TEST(ValidateChecks, TheLeaderWithinTheSafetyDistanceAtTheStart) {
  // 0.25 m from the wall's face: the robot's surface 0.1 m, 0.2 m needed (the run refused this
  // while validate said ok).
  expectRefused("leader_start",
                kHead + "start: {position: [0.5, 0.75, 1.5], yaw: 0}\ngoal: {position: [6, 0, 1.5]}\n" +
                    "formation:\n  followers:\n    - {p: 0.5, q: -0.3}\n    - {p: 0.9, q: -0.3}\n",
                "start:", {"the leader at the start", "0.100 m from obstacle 'wall'", "0.200 m"});
}

TEST(ValidateChecks, AFollowersPlaceAtTheStart) {
  // The leader is clear; f1, 0.4 m to its left, is 0.15 m (surface) from the wall.
  expectRefused("follower_start",
                kHead + "start: {position: [1, 0.3, 1.5], yaw: 0}\ngoal: {position: [6, 0, 1.5]}\n" + kFormation,
                "start:", {"follower f1's place at the start", "0.150 m", "0.200 m"});
}

TEST(ValidateChecks, AFollowerStartingInsideAnObstacle) {
  // f1's place lies inside a pillar (a start that `run` only found out as a collision in flight).
  expectRefused("follower_inside",
                "name: t\nmap:\n  obstacles:\n    - {name: pillar, type: cylinder, center: [-0.5, 0.6, 1.5], "
                "radius: 0.3, length: 3}\n" + kStartGoal + kFormation,
                "start:", {"follower f1's place at the start", "inside obstacle 'pillar'"});
}

TEST(ValidateChecks, AnInfeasibleInitialTrajectory) {
  const std::string yaml = kHead + "start: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [7, 0, 1.5]}\n" +
                           kFormation + "initial:\n  type: waypoints\n  waypoints:\n    - [3, 2.5, 1.5]\n    - [7, 2.5, 1.5]\n";
  expectRefused("initial", yaml, "- [3, 2.5, 1.5]", {"initial.waypoints[0]", "infeasible", "0.200 m"});
}

TEST(ValidateChecks, NoAutoPathToAGoalInAClosedRoom) {
  const std::string yaml =
      "name: t\nmap:\n  obstacles:\n"
      "    - {type: box, center: [4, 0, 1.5], size: [0.2, 4.4, 60]}\n"
      "    - {type: box, center: [8, 0, 1.5], size: [0.2, 4.4, 60]}\n"
      "    - {type: box, center: [6, 2.1, 1.5], size: [4.4, 0.2, 60]}\n"
      "    - {type: box, center: [6, -2.1, 1.5], size: [4.4, 0.2, 60]}\n" +
      kStartGoal + kFormation + "initial: {type: auto, time_limit: 0.5}\n";
  expectRefused("no_path", yaml, "initial:", {"initial", " m"});
}

TEST(ValidateChecks, AFollowersPlaceAtTheGoal) {
  const std::string yaml =
      "name: t\nmap:\n  obstacles:\n    - {name: block, type: box, center: [6.25, 3.25, 1.5], size: [3.5, 2.5, 3.0]}\n"
      "start: {position: [0, 0, 1.5]}\ngoal: {position: [6, 0, 1.5]}\nformation: {followers: [{p: 0.5, q: 3.0}]}\n";
  expectRefused("follower_goal", yaml, "goal:", {"follower f1's place at the goal", "inside obstacle 'block'"});
}

TEST(ValidateChecks, EveryFindingNotOnlyTheFirst) {
  // Start and goal both within the safety distance, and a follower pair too close: three lines.
  const std::string yaml = kHead + "start: {position: [0.5, 0.75, 1.5], yaw: 0}\ngoal: {position: [5.5, 0.75, 1.5]}\n" +
                           "formation:\n  followers:\n    - {p: 0.5, q: -0.3}\n    - {p: 0.6, q: -0.3}\n";
  const Refusal r = expectRefused("several", yaml, "p: 0.6", {"0.100 m from follower 1"});
  for (const std::string needle : {"start:", "goal:"}) {
    const std::string at = r.file.string() + ":" + std::to_string(lineOf(yaml, needle)) + ":";
    EXPECT_NE(r.output.find(at), std::string::npos) << "expected " << at << " in:\n" << r.output;
  }
}

// run and plan refuse what validate refuses, before writing anything, with the same first line.
TEST(ValidateChecks, RunAndPlanRefuseTheSameWithFileAndLine) {
  const std::string yaml = kHead + "start: {position: [1, 0.3, 1.5], yaw: 0}\ngoal: {position: [6, 0, 1.5]}\n" + kFormation;
  const Refusal v = expectRefused("run_same", yaml, "start:", {"0.150 m"});
  const std::string first = v.output.substr(0, v.output.find('\n'));
  for (const std::string cmd : {"run", "plan"}) {
    const fs::path out = v.file.parent_path() / ("out_" + cmd);
    std::string text;
    EXPECT_EQ(runVleader(cmd + " " + quoted(v.file) + " -o " + quoted(out) + " --no-figures", &text, 120), 2) << text;
    EXPECT_NE(text.find(first.substr(first.find(v.file.string()))), std::string::npos)
        << cmd << " said:\n" << text << "\nvalidate said:\n" << first;
    EXPECT_FALSE(fs::exists(out)) << cmd << " wrote " << out;
  }
}

// An initial trajectory the optimiser starts from outside its bounds or its goal box is a warning
// (docs/scenario-format.md): validate names the file, the line of `initial` and the quantity, and
// succeeds; plan plans from it (no refusal, exit code 0 or 1).
TEST(ValidateChecks, AnInitialTrajectoryOutsideTheBoundsOrTheGoalBoxIsAWarning) {
  struct Case {
    std::string name, initial, needle, line;  // `line`: where the named key's value starts
  };
  const std::vector<Case> cases{
      // A climb of 0.5 m with no vertical speed allowed.
      {"vn_bound", "limits: {vn_max: 0.0}\ninitial:\n  type: waypoints\n  waypoints:\n    - [3, -0.5, 2.0]\n",
       "above limits.vn_max 0.000", "type: waypoints"},
      // 2 m of the 6 to the goal.
      {"short_controls", "initial:\n  type: controls\n  controls:\n    - {vt: 0.5, dt: 4}\n", "outside the goal box",
       "- {vt: 0.5"}};
  for (const auto& c : cases) {
    const fs::path dir = scratchDir("validate_" + c.name);
    const fs::path file = dir / (c.name + ".yaml");
    const std::string yaml = kHead + kStartGoal + kFormation + c.initial;
    writeText(file, yaml);
    std::string out;
    EXPECT_EQ(runVleader("validate " + quoted(file), &out, 120), 0) << out;
    const std::string at = file.string() + ":" + std::to_string(lineOf(yaml, c.line)) + ":";
    EXPECT_NE(out.find(at), std::string::npos) << "expected " << at << " in:\n" << out;
    EXPECT_NE(out.find("warning: "), std::string::npos) << out;
    EXPECT_NE(out.find(c.needle), std::string::npos) << "no '" << c.needle << "' in:\n" << out;
    std::string quiet;
    EXPECT_EQ(runVleader("-q validate " + quoted(file), &quiet, 120), 0) << quiet;
    EXPECT_EQ(quiet.find("warning"), std::string::npos) << quiet;
    std::string text;
    const int rc = runVleader("plan " + quoted(file) + " -o " + quoted(dir / "plan") + " --no-figures", &text, 300);
    EXPECT_TRUE(rc == 0 || rc == 1) << rc << ": " << text;
  }
}

TEST(ValidateChecks, EveryShippedScenarioPasses) {
  std::string files;
  for (const auto& e : fs::directory_iterator(VLEADER_SCENARIOS_DIR))
    if (e.path().extension() == ".yaml") files += " " + quoted(e.path());
  std::string out;
  EXPECT_EQ(runVleader("validate" + files, &out, 300), 0) << out;
}

}  // namespace
}  // namespace vleader::test
