// `initial: auto` through the scenario layer: the office scenario gets a collision-free initial
// trajectory that ends at the goal, and an enclosed goal is reported as an InputError at `initial`.

#include <gtest/gtest.h>

#include <string>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

TEST(AutoInitial, OfficeReachesGoalWithoutCollision) {
  const Scenario s = loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/office.yaml");
  ASSERT_EQ(s.initial.kind, InitialKind::Auto);
  const DistanceField field(s.obstacles);
  const FormationGeometry formation = scenarioFormation(s);
  int variable = 0;
  const std::vector<ControlElement> elements = scenarioInitialTrajectory(s, formation, field, &variable);
  ASSERT_FALSE(elements.empty());
  EXPECT_GE(variable, s.planner.horizon_variable);
  const Pose end = endPose(Pose{s.start.position, s.start.yaw}, elements, formation.migration);
  EXPECT_LE((end.position - s.goal).norm(), s.goal_tolerance) << end.position.transpose();
  EXPECT_NO_THROW(checkInitialTrajectory(s, formation, field, elements));
  // The straight line is blocked by the wall end at (3.27, 2.3): the path turns at least once.
  EXPECT_GE(countManeuvers(elements), 2);
}

TEST(AutoInitial, EnclosedGoalIsAnInputError) {
  // The goal sits in the middle of a closed box of walls (taller than the planning bounds).
  const std::string yaml = R"(
name: enclosed
map:
  obstacles:
    - {name: west, type: box, center: [6.0, 0.0, 2.0], size: [0.3, 8.3, 16.0]}
    - {name: east, type: box, center: [14.0, 0.0, 2.0], size: [0.3, 8.3, 16.0]}
    - {name: south, type: box, center: [10.0, -4.0, 2.0], size: [8.3, 0.3, 16.0]}
    - {name: north, type: box, center: [10.0, 4.0, 2.0], size: [8.3, 0.3, 16.0]}
    - {name: lid, type: box, center: [10.0, 0.0, 10.0], size: [8.3, 8.3, 0.3]}
    - {name: bottom, type: box, center: [10.0, 0.0, -6.0], size: [8.3, 8.3, 0.3]}
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [10, 0, 1.5], tolerance: 0.3}
formation:
  followers:
    - {p: 0.5, q: 0.4, r: 0}
    - {p: 0.5, q: -0.4, r: 0}
    - {p: 0.9, q: 0.4, r: 0}
    - {p: 0.9, q: -0.4, r: 0}
initial: {type: auto, corners: maneuver, time_limit: 0.5}
)";
  const Scenario s = loadScenarioFromString(yaml, "enclosed.yaml");
  const DistanceField field(s.obstacles);
  const FormationGeometry formation = scenarioFormation(s);
  int variable = 0;
  try {
    scenarioInitialTrajectory(s, formation, field, &variable);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no collision-free path"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().key_path, "initial");
  }
}

}  // namespace
}  // namespace vleader
