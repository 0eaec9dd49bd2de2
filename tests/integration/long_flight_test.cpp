// A long flight: 200 m through a generated hall of 1 000 pillars (the bench_scaling case), four
// followers. What a user flying a building needs of it: the goal reached in formation, clearance
// and separation kept the whole way, no slower than the initial trajectory's pace.

#include <gtest/gtest.h>

#include "generated_scenario.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

TEST(LongFlight, TwoHundredMetresThroughAHallOfPillarsReachTheGoalInFormation) {
  const Scenario s = loadScenarioFromString(test::generatedScenario(4, 1000, 200.0), "generated.yaml");
  ASSERT_EQ(s.obstacles.size(), 1000u);
  const FlightResult r = flyFormation(scenarioFlightSetup(s));
  const FlightMetrics m = scenarioFlightMetrics(s, r);
  EXPECT_EQ(m.status, "success") << r.status_message;
  EXPECT_TRUE(m.reached_goal);
  EXPECT_GE(r.min_obstacle_distance, s.safety_distance - 1e-3);
  EXPECT_GE(r.min_inter_robot_distance, s.min_separation - 1e-3);
  // The formation never broke: every follower stayed within the break distance of its place.
  EXPECT_LE(r.max_deviation, s.simulation.formation_break_distance);
  // The initial trajectory flies at 0.8 m/s (250 s); the top speed is 1 m/s (200 s).
  EXPECT_GE(r.time_of_flight, 200.0);
  EXPECT_LE(r.time_of_flight, 250.0);
  EXPECT_EQ(r.rotation_maneuvers, 0);  // a straight route needs none
}

// A single-file column of 50 followers 0.6 m apart (30 m long) behind the leader: the
// migration circle is the column's own (thesis 5.1), and the column flies 20 m to its goal in
// formation. (Such a column once ended in an internal NaN reported as bad input.)
TEST(LongFlight, AColumnOfFiftyFollowersReachesItsGoal) {
  std::string yaml =
      "name: column\nstart: {position: [0, 0, 1.5], yaw: 0}\ngoal: {position: [20, 0, 1.5], tolerance: 0.3}\n"
      "formation:\n  followers:\n";
  for (int k = 1; k <= 50; ++k) yaml += "    - {p: " + std::to_string(0.6 * k) + ", q: 0, r: 0}\n";
  yaml += "initial: {type: waypoints, waypoints: [[20, 0, 1.5]], speed: 0.8}\nsimulation: {max_time: 120}\n";
  const Scenario s = loadScenarioFromString(yaml, "column.yaml");
  const FlightResult r = flyFormation(scenarioFlightSetup(s));
  EXPECT_EQ(scenarioFlightMetrics(s, r).status, "success") << r.status_message;
  EXPECT_GE(r.min_inter_robot_distance, s.min_separation - 1e-3);
  EXPECT_LE(r.max_deviation, s.simulation.formation_break_distance);
}

}  // namespace
}  // namespace vleader
