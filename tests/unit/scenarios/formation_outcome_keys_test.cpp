// The scenario keys of a flight's formation outcome (docs/scenario-format.md, simulation):
// goal_settle_time, formation_break_distance, formation_break_time — defaults and checks.

#include <gtest/gtest.h>

#include <string>

#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

const std::string kScenario =
    "name: t\n"
    "start: {position: [0, 0, 1.5]}\n"
    "goal: {position: [5, 0, 1.5]}\n"
    "formation:\n"
    "  followers:\n"
    "    - {p: 0.3, q: 0.3}\n";

Scenario load(const std::string& extra) { return loadScenarioFromString(kScenario + extra, "test.yaml"); }

// The message of the error loading `extra` gives, or "" when it loads.
std::string errorOf(const std::string& extra) {
  try {
    load(extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FormationOutcomeKeys, DefaultsFollowTheDeviationBound) {
  const Scenario s = load("");
  EXPECT_DOUBLE_EQ(s.simulation.goal_settle_time, 10.0);
  EXPECT_DOUBLE_EQ(s.simulation.formation_break_time, 3.0);
  EXPECT_DOUBLE_EQ(s.simulation.formation_break_distance, 2.0 * s.follower.max_deviation);
  // The derived distance follows a scenario's own bound, with or without a simulation mapping.
  EXPECT_DOUBLE_EQ(load("follower: {max_deviation: 0.7}\n").simulation.formation_break_distance, 1.4);
  EXPECT_DOUBLE_EQ(load("follower: {max_deviation: 0.7}\nsimulation: {max_time: 30}\n")
                       .simulation.formation_break_distance,
                   1.4);
}

TEST(FormationOutcomeKeys, GivenValuesAreKept) {
  const Scenario s =
      load("simulation: {goal_settle_time: 4, formation_break_distance: 0.8, formation_break_time: 1.5}\n");
  EXPECT_DOUBLE_EQ(s.simulation.goal_settle_time, 4.0);
  EXPECT_DOUBLE_EQ(s.simulation.formation_break_distance, 0.8);
  EXPECT_DOUBLE_EQ(s.simulation.formation_break_time, 1.5);
}

TEST(FormationOutcomeKeys, BadValuesNameTheKey) {
  const std::string within = errorOf("simulation: {formation_break_distance: 0.4}\n");
  EXPECT_NE(within.find("simulation.formation_break_distance"), std::string::npos) << within;
  EXPECT_NE(within.find("greater than follower.max_deviation"), std::string::npos) << within;
  const std::string time = errorOf("simulation: {formation_break_time: 0}\n");
  EXPECT_NE(time.find("simulation.formation_break_time"), std::string::npos) << time;
  EXPECT_NE(time.find("must be > 0"), std::string::npos) << time;
  const std::string settle = errorOf("simulation: {goal_settle_time: -1}\n");
  EXPECT_NE(settle.find("simulation.goal_settle_time"), std::string::npos) << settle;
}

}  // namespace
}  // namespace vleader
