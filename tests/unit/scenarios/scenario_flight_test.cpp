// A scenario's flight: its inputs (scenarioFlightSetup) and the rule that says whether it
// succeeded (scenarioFlightMetrics), on a real short flight and on its outcome changed one
// measure at a time.

#include <gtest/gtest.h>

#include <string>

#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

const std::string kScenario =
    "name: t\n"
    "map:\n"
    "  obstacles:\n"
    "    - {type: box, center: [3, 2.5, 1.5], size: [1, 1, 3]}\n"
    "start: {position: [0, 0, 1.5]}\n"
    "goal: {position: [6, 0, 1.5]}\n"
    "formation:\n"
    "  followers:\n"
    "    - {p: 0.5, q: 0.4}\n"
    "    - {p: 0.5, q: -0.4}\n"
    "initial: {type: waypoints, waypoints: [[6, 0, 1.5]], speed: 0.8}\n"
    "simulation: {max_time: 40}\n";

TEST(ScenarioFlight, TheSetupCarriesTheScenario) {
  const Scenario s = loadScenarioFromString(kScenario, "t.yaml");
  const FlightSetup fs = scenarioFlightSetup(s);
  EXPECT_EQ(fs.formation.offsets.size(), 2u);
  EXPECT_EQ(fs.obstacles.size(), 1u);
  EXPECT_EQ(fs.goal, s.goal);
  EXPECT_DOUBLE_EQ(fs.safety_distance, s.safety_distance);
  EXPECT_DOUBLE_EQ(fs.max_time, 40.0);
  EXPECT_EQ(static_cast<int>(fs.initial.size()), s.planner.horizon_fixed + fs.variable_elements);
}

// 0.2 m from the box: outside it (the loader accepts it) but within robot radius + safety distance.
TEST(ScenarioFlight, AStartWithinTheSafetyDistanceIsAnInputErrorAtStart) {
  const std::string bad = std::string(kScenario).replace(kScenario.find("[0, 0, 1.5]"), 11, "[3, 1.8, 1.5]");
  const Scenario s = loadScenarioFromString(bad, "t.yaml");
  try {
    scenarioFlightSetup(s);
    FAIL() << "a start 0.2 m from the box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << e.what();
  }
}

// Only a flight that reached the goal with clearance and separation kept is a success; each
// broken rule is named.
TEST(ScenarioFlight, SuccessNeedsGoalClearanceAndSeparation) {
  const Scenario s = loadScenarioFromString(kScenario, "t.yaml");
  const FlightResult r = flyFormation(scenarioFlightSetup(s));
  ASSERT_EQ(r.status, FlightStatus::ReachedGoal) << r.status_message;
  EXPECT_EQ(scenarioFlightMetrics(s, r).status, "success");

  FlightResult close = r;  // 2 mm inside the safety distance: beyond the 1 mm round-off allowance
  close.min_obstacle_distance = s.safety_distance - 2e-3;
  EXPECT_EQ(scenarioFlightMetrics(s, close).status, "clearance_violated");
  FlightResult leader_close = r;
  leader_close.min_leader_obstacle_distance = s.safety_distance - 2e-3;
  EXPECT_EQ(scenarioFlightMetrics(s, leader_close).status, "clearance_violated");
  FlightResult crowded = r;
  crowded.min_inter_robot_distance = s.min_separation - 2e-3;
  EXPECT_EQ(scenarioFlightMetrics(s, crowded).status, "separation_violated");
  FlightResult late = r;
  late.status = FlightStatus::MaxTime;
  const FlightMetrics m = scenarioFlightMetrics(s, late);
  EXPECT_EQ(m.status, "max_time");
  EXPECT_FALSE(m.reached_goal);
}

// When two rules break, `status` names one and the message the other: a flight that ran out of
// time showed only `max_time` and hid a separation of 0.209 m under the 0.3 m minimum.
TEST(ScenarioFlight, EveryBrokenRuleIsInTheMessage) {
  const Scenario s = loadScenarioFromString(kScenario, "t.yaml");
  FlightResult r;
  r.status = FlightStatus::MaxTime;
  r.status_message = "the formation did not reach the goal within the maximum time";
  r.min_obstacle_distance = r.min_leader_obstacle_distance = 1.0;
  r.min_inter_robot_distance = s.min_separation - 0.091;
  const FlightMetrics m = scenarioFlightMetrics(s, r);
  EXPECT_EQ(m.status, "max_time");
  EXPECT_NE(m.status_message.find("within the maximum time; also separation violated"), std::string::npos)
      << m.status_message;
  // Reached, but both too close to an obstacle and to each other: the status names the clearance,
  // the message the separation.
  r.status = FlightStatus::ReachedGoal;
  r.status_message.clear();
  r.min_obstacle_distance = s.safety_distance - 0.05;
  const FlightMetrics both = scenarioFlightMetrics(s, r);
  EXPECT_EQ(both.status, "clearance_violated");
  EXPECT_NE(both.status_message.find("separation violated"), std::string::npos) << both.status_message;
  EXPECT_EQ(both.status_message.find("clearance"), std::string::npos) << both.status_message;
}

}  // namespace
}  // namespace vleader
