// The planning rules of a scenario (scenario_checks.hpp): each rule refuses a scenario that breaks
// it, at the offending key's line, with the distance found and the one needed; every broken rule
// is reported; `run`'s setup refuses on the same findings; `start.yaw: auto` faces the first leg.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "vleader/common/constants.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

// 1-based line of the first line containing `needle`.
int lineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::vector<ScenarioFinding> findings(const std::string& yaml) {
  return checkScenario(loadScenarioFromString(yaml, "t.yaml", "."));
}

// A wall along y = 1.1 north of a straight flight east; two followers 0.4 m to either side.
const std::string kHead =
    "name: t\n"
    "robot_radius: 0.15\nsafety_distance: 0.2\nmin_separation: 0.3\n"
    "map:\n  obstacles:\n    - {name: wall, type: box, center: [3, 1.1, 1.5], size: [6, 0.2, 3]}\n";
const std::string kFormation = "formation:\n  followers:\n    - {p: 0.5, q: 0.4}\n    - {p: 0.5, q: -0.4}\n";
const std::string kGood = kHead +
                          "start: {position: [0, 0, 1.5], yaw: 0}\n"
                          "goal: {position: [6, 0, 1.5]}\n" +
                          kFormation;

TEST(ScenarioChecks, AGoodScenarioHasNoFinding) {
  const auto f = findings(kGood);
  EXPECT_TRUE(f.empty()) << f.front().message();
}

TEST(ScenarioChecks, FollowersTooCloseAreReportedEveryPairAtTheirLines) {
  const std::string yaml = kHead + "start: {position: [0, 0, 1.5]}\ngoal: {position: [6, 0, 1.5]}\n" +
                           "formation:\n  followers:\n    - {p: 0.5, q: 0.1}\n    - {p: 0.5, q: -0.1}\n"
                           "    - {p: 0.5, q: 0.1, r: 0}\n";
  const auto f = findings(yaml);
  // f2–f1 are 0.2 m apart, f3 equals f1 and is 0.2 m from f2: three findings.
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].where.key_path, "formation.followers[1]");
  EXPECT_EQ(f[0].where.line, lineOf(yaml, "q: -0.1"));
  EXPECT_NEAR(f[0].found, 0.2, 1e-12);
  EXPECT_NEAR(f[0].needed, 0.3, 1e-12);
  EXPECT_NE(f[1].problem.find("same offset as follower 1"), std::string::npos) << f[1].problem;
  EXPECT_EQ(f[1].where.line, lineOf(yaml, "r: 0}"));
  EXPECT_NE(f[0].message().find("t.yaml:" + std::to_string(f[0].where.line) + ":"), std::string::npos);
  EXPECT_NE(f[0].message().find("hint: "), std::string::npos);
}

TEST(ScenarioChecks, TheLeaderMustBeInFront) {
  // Followers ahead of the leader (p < 0): the circle's centre is in front of it.
  const std::string yaml = kHead + "start: {position: [0, 0, 1.5]}\ngoal: {position: [6, 0, 1.5]}\n" +
                           "formation:\n  followers:\n    - {p: -0.5, q: 0.3}\n    - {p: -0.5, q: -0.3}\n";
  const auto f = findings(yaml);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].where.key_path, "formation.followers");
  EXPECT_EQ(f[0].where.line, lineOf(yaml, "- {p: -0.5, q: 0.3}"));
  EXPECT_NE(f[0].problem.find("not in front"), std::string::npos);
  EXPECT_NEAR(f[0].found, 0.5, 1e-12);   // the centre (0.5, 0) ahead of the leader
  EXPECT_NEAR(f[0].needed, 0.3, 1e-12);  // half the 0.6 m between the followers
}

TEST(ScenarioChecks, AFollowersPlaceAtTheStartNearTheWall) {
  // The start at y = 0.3: f1's place is 0.4 m further north, centre 0.3 m from the wall's face at
  // y = 1.0, its surface 0.15 m: less than the 0.2 m safety distance. The leader is clear (0.55 m).
  const std::string yaml = kHead + "start: {position: [1, 0.3, 1.5], yaw: 0}\ngoal: {position: [6, 0.3, 1.5]}\n" +
                           kFormation;
  const auto f = findings(yaml);
  ASSERT_GE(f.size(), 1u);
  EXPECT_EQ(f[0].where.key_path, "start.position");
  EXPECT_EQ(f[0].where.line, lineOf(yaml, "start:"));
  EXPECT_GT(f[0].where.column, 1);
  EXPECT_NE(f[0].problem.find("follower f1's place at the start"), std::string::npos) << f[0].problem;
  EXPECT_NEAR(f[0].found, 0.15, 1e-6);
  EXPECT_NEAR(f[0].needed, 0.2, 1e-12);
  EXPECT_NE(f[0].problem.find("0.150 m"), std::string::npos) << f[0].problem;
  // The same scenario facing west puts f2 at the wall instead: the yaw is part of the rule.
  const auto g = findings(kHead + "start: {position: [1, 0.3, 1.5], yaw: 3.14159}\ngoal: {position: [6, 0.3, 1.5]}\n" +
                          kFormation);
  ASSERT_GE(g.size(), 1u);
  EXPECT_NE(g[0].problem.find("follower f2's place"), std::string::npos) << g[0].problem;
}

TEST(ScenarioChecks, TheLeaderWithinTheSafetyDistanceAtStartAndGoalBothReported) {
  // Start and goal 0.1 m (surface) below the wall: both are findings, not only the first.
  const std::string yaml = kHead + "start: {position: [0.5, 0.75, 1.5], yaw: 0}\ngoal: {position: [5.5, 0.75, 1.5]}\n" +
                           "formation:\n  followers:\n    - {p: 0.5, q: -0.3}\n    - {p: 0.9, q: -0.3}\n";
  const auto f = findings(yaml);
  ASSERT_GE(f.size(), 2u);
  EXPECT_EQ(f.front().where.key_path, "start.position");
  EXPECT_NEAR(f.front().found, 0.1, 1e-6);
  EXPECT_EQ(f.back().where.key_path, "goal.position");
  EXPECT_EQ(f.back().where.line, lineOf(yaml, "goal:"));
  EXPECT_NEAR(f.back().found, 0.1, 1e-6);
}

TEST(ScenarioChecks, AStartInsideAnObstacleSaysByHowMuch) {
  const std::string yaml = kHead + "start: {position: [3, 1.1, 1.5]}\ngoal: {position: [6, 0, 1.5]}\n" + kFormation;
  const auto f = findings(yaml);
  ASSERT_GE(f.size(), 1u);
  EXPECT_NE(f[0].problem.find("inside obstacle 'wall'"), std::string::npos) << f[0].problem;
  EXPECT_LT(f[0].found, 0.0);
}

TEST(ScenarioChecks, AnInfeasibleInitialTrajectoryNamesItsWaypoint) {
  // The first leg cuts through the wall; the others pass north of it and round its east end.
  const std::string yaml = kHead + "start: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [7, 0, 1.5]}\n" +
                           kFormation + "initial: {type: waypoints, waypoints: [[3, 2.5, 1.5], [7, 2.5, 1.5]]}\n";
  const auto f = findings(yaml);
  ASSERT_EQ(f.size(), 1u) << f.front().message();
  EXPECT_EQ(f[0].where.key_path, "initial.waypoints[0]");
  EXPECT_EQ(f[0].where.line, lineOf(yaml, "initial:"));
  EXPECT_NE(f[0].problem.find("infeasible"), std::string::npos);
  EXPECT_LT(f[0].found, 0.2);
  EXPECT_NEAR(f[0].needed, 0.2, 1e-12);
}

TEST(ScenarioChecks, NoAutoPathIsAFindingAtInitial) {
  // The goal in a closed room taller than the search's bounds: no path leads in.
  const std::string yaml =
      "name: t\nmap:\n  obstacles:\n"
      "    - {type: box, center: [4, 0, 1.5], size: [0.2, 4.4, 60]}\n"
      "    - {type: box, center: [8, 0, 1.5], size: [0.2, 4.4, 60]}\n"
      "    - {type: box, center: [6, 2.1, 1.5], size: [4.4, 0.2, 60]}\n"
      "    - {type: box, center: [6, -2.1, 1.5], size: [4.4, 0.2, 60]}\n"
      "start: {position: [0, 0, 1.5]}\ngoal: {position: [6, 0, 1.5]}\n" +
      kFormation + "initial: {type: auto, time_limit: 0.5}\n";
  const auto f = findings(yaml);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].where.key_path, "initial");
  EXPECT_EQ(f[0].where.line, lineOf(yaml, "initial:"));
  EXPECT_FALSE(f[0].hint.empty());
}

TEST(ScenarioChecks, AFollowersPlaceAtTheGoalInsideABlock) {
  // Arriving east, f1 (q = 3 m to the left) would settle inside the block north of the goal.
  const std::string yaml =
      "name: t\nmap:\n  obstacles:\n    - {name: block, type: box, center: [6.25, 3.25, 1.5], size: [3.5, 2.5, 3.0]}\n"
      "start: {position: [0, 0, 1.5]}\ngoal: {position: [6, 0, 1.5]}\nformation: {followers: [{p: 0.5, q: 3.0}]}\n";
  const auto f = findings(yaml);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].where.key_path, "goal.position");
  EXPECT_NE(f[0].problem.find("follower f1's place at the goal"), std::string::npos) << f[0].problem;
  EXPECT_LT(f[0].found, 0.0);
  // The same block discovered in flight is the flight's to deal with: no finding.
  std::string later = yaml;
  later.replace(later.find("size: [3.5, 2.5, 3.0]}"), 22, "size: [3.5, 2.5, 3.0], discovered_at: 1.0}");
  EXPECT_TRUE(findings(later).empty());
}

TEST(ScenarioChecks, RunRefusesOnTheSameFindingsAllListed) {
  const std::string yaml = kHead + "start: {position: [0.5, 0.75, 1.5], yaw: 0}\ngoal: {position: [5.5, 0.75, 1.5]}\n" +
                           "formation:\n  followers:\n    - {p: 0.5, q: -0.3}\n    - {p: 0.9, q: -0.3}\n";
  const Scenario s = loadScenarioFromString(yaml, "t.yaml", ".");
  try {
    scenarioFlightSetup(s);
    FAIL() << "run's setup accepted what validate refuses";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.where().key_path, "start.position");
    EXPECT_EQ(e.where().line, lineOf(yaml, "start:"));
    EXPECT_NE(msg.find("t.yaml:" + std::to_string(lineOf(yaml, "goal:"))), std::string::npos) << msg;
    EXPECT_NE(msg.find("0.100 m"), std::string::npos) << msg;
  }
}

TEST(ScenarioChecks, EveryShippedScenarioPasses) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(VLEADER_SCENARIOS_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    const auto f = checkScenario(loadScenario(e.path().string()));
    EXPECT_TRUE(f.empty()) << e.path() << ": " << f.front().message();
    ++n;
  }
  EXPECT_GE(n, 8);
}

// --- start.yaw: auto ---------------------------------------------------------------------------

TEST(StartYawAuto, FacesTheFirstWaypointAwayFromTheStart) {
  // The first waypoint is straight above the start (no heading): the second one, to the north-west.
  const Scenario s = loadScenarioFromString(
      "name: t\nstart: {position: [0, 0, 1.5], yaw: auto}\ngoal: {position: [-4, 4, 2]}\n" + kFormation +
          "initial: {type: waypoints, waypoints: [[0, 0, 2], [-2, 2, 2]]}\n",
      "t.yaml", ".");
  EXPECT_TRUE(s.start.yaw_auto);
  // atan2(2, -2) = 3π/4; with maneuver corners the first leg runs from the formation's centre,
  // which turns with the yaw: within the corner threshold of 0.05 rad.
  EXPECT_NEAR(s.start.yaw, 3 * kPi / 4, 0.05);
}

TEST(StartYawAuto, WithoutInitialFacesTheGoal) {
  const Scenario s =
      loadScenarioFromString("name: t\nstart: {position: [1, 1, 1.5], yaw: auto}\ngoal: {position: [1, -5, 1.5]}\n" +
                                 kFormation, "t.yaml", ".");
  EXPECT_NEAR(s.start.yaw, -kPi / 2, 1e-9);  // the last waypoint is the leader's goal: exact
}

TEST(StartYawAuto, FacesTheFirstLegOfTheAutoPath) {
  // A wall straight ahead: the auto path's first leg turns off the start->goal line, and the yaw
  // follows it, so the initial trajectory starts without a rotation maneuver.
  const std::string yaml =
      "name: t\nmap:\n  obstacles:\n    - {name: w, type: box, center: [4, 0, 1.5], size: [0.4, 6, 3]}\n"
      "start: {position: [0, 0, 1.5], yaw: auto}\ngoal: {position: [8, 0, 1.5]}\n" +
      kFormation + "initial: auto\n";
  const Scenario s = loadScenarioFromString(yaml, "t.yaml", ".");
  EXPECT_GT(std::abs(s.start.yaw), 0.1) << "the first leg must leave the blocked straight line";
  PlanningStart p = requirePlannable(s);
  ASSERT_FALSE(p.initial.empty());
  EXPECT_LE(std::abs(p.initial.front().alpha), 0.05) << "the formation still turns at the start";
}

TEST(StartYawAuto, WithControlsIsAnErrorAtTheYaw) {
  const std::string yaml = "name: t\nstart: {position: [0, 0, 1.5], yaw: auto}\ngoal: {position: [6, 0, 1.5]}\n" +
                           kFormation + "initial: {type: controls, controls: [{vt: 0.5, dt: 12}]}\n";
  try {
    loadScenarioFromString(yaml, "t.yaml", ".");
    FAIL() << "yaw: auto with controls was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key_path, "start.yaw");
    EXPECT_EQ(e.where().line, lineOf(yaml, "start:"));
  }
}

TEST(StartYawAuto, OtherWordsAreStillErrors) {
  EXPECT_THROW(loadScenarioFromString("name: t\nstart: {position: [0, 0, 1.5], yaw: automatic}\n"
                                      "goal: {position: [6, 0, 1.5]}\n" + kFormation,
                                      "t.yaml", "."),
               InputError);
  EXPECT_THROW(loadScenarioFromString("name: t\nstart: {position: [0, 0, 1.5], yaw: \"auto\"}\n"
                                      "goal: {position: [6, 0, 1.5]}\n" + kFormation,
                                      "t.yaml", "."),
               InputError);
}

}  // namespace
}  // namespace vleader
