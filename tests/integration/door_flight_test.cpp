// The office.yaml formation (thesis table 3: p 0.5/0.9, q ±0.4; robot radius 0.15, safety distance
// 0.15, minimum separation 0.3) on an automatic path through a 1.2 m door in two imported
// buildings (scenarios/office_door.yaml, scenarios/small_house_auto.yaml). The nominal formation's
// sphere (1.48 m) is wider than either door: only the squeezed formation's clearance (0.45 m,
// docs/scenario-format.md `initial`) lets the search through. Each test first measures the door
// in the map (the free interval across it, with the distance field), then flies: goal reached
// (`success`), clearance and separation kept, every follower inside the flight volume, the leader
// through the door.

#include <gtest/gtest.h>

#include <cmath>

#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

const std::string kScenarios = VLEADER_SCENARIOS_DIR;

// The free width across a door in the plane x = `x` at height z: from the door's middle `y_mid`
// along y until a point touches an obstacle (1 mm steps; the jambs are 0.1 m thick, so the scan
// cannot step over one).
double doorWidth(const DistanceField& f, double x, double y_mid, double z) {
  auto edge = [&](double dir) {
    double y = y_mid;
    while (f.query({x, y, z}, 0.0).distance > 0.0 && std::abs(y - y_mid) < 5.0) y += dir * 1e-3;
    return y;
  };
  return edge(1.0) - edge(-1.0);
}

struct DoorCase {
  const char* scenario;
  double door_x, door_y, door_z;  // the door's middle
};

void flyThroughTheDoor(const DoorCase& c) {
  const Scenario s = loadScenario(kScenarios + "/" + c.scenario);
  const DistanceField all(s.obstacles);
  // 1.2 m within 2 mm (the scan's step and the jambs' faces at 1 µm of the map's precision).
  EXPECT_NEAR(doorWidth(all, c.door_x, c.door_y, c.door_z), 1.2, 2e-3) << "the door as the map has it";
  ASSERT_TRUE(s.flight_volume);
  AutoPathReport report;
  const FlightSetup setup = scenarioFlightSetup(s, &report);
  // The rule made the difference: the nominal sphere does not fit the door's half width, the
  // squeezed formation does, and the path keeps it.
  EXPECT_GT(report.preferred, 0.6);
  EXPECT_NEAR(report.required, 0.45, 1e-9);  // rows of two at 0.3 m, + radius + safety
  EXPECT_DOUBLE_EQ(report.clearance, report.required);
  EXPECT_GE(report.narrowest, report.required);
  const FlightResult r = flyFormation(setup);
  const FlightMetrics m = scenarioFlightMetrics(s, r, &report);
  EXPECT_EQ(m.status, "success") << r.status_message;
  EXPECT_GE(r.min_obstacle_distance, s.safety_distance - 1e-3);
  EXPECT_GE(r.min_leader_obstacle_distance, s.safety_distance - 1e-3);
  EXPECT_GE(r.min_inter_robot_distance, s.min_separation - 1e-3);
  // Every follower's body inside the flight volume (1 cm: the metrics' round-off), and the
  // recorded altitudes within it.
  for (const auto& row : r.rows) {
    if (row.robot == "leader" || row.robot == "initial") continue;
    EXPECT_TRUE(s.flight_volume->contains(row.position, s.robot_radius, 0.01)) << row.robot << " at t " << row.t;
  }
  EXPECT_GE(m.min_altitude - s.robot_radius, s.flight_volume->min.z() - 0.01);
  EXPECT_LE(m.max_altitude + s.robot_radius, s.flight_volume->max.z() + 0.01);
  // The leader crosses the door's plane within the door (its middle ± 0.6 m less the robot's
  // radius and safety distance: 0.3 m either side).
  bool crossed = false;
  Eigen::Vector3d prev(NAN, NAN, NAN);
  for (const auto& row : r.rows) {
    if (row.robot != "leader") continue;
    if (std::isfinite(prev.x()) && prev.x() < c.door_x && row.position.x() >= c.door_x) {
      crossed = true;
      EXPECT_LT(std::abs(row.position.y() - c.door_y), 0.3 + 1e-3) << "the leader passes the door off its middle";
    }
    prev = row.position;
  }
  EXPECT_TRUE(crossed);
}

TEST(DoorFlight, OfficeFormationThroughADoorOfTheOffice) { flyThroughTheDoor({"office_door.yaml", -4.0, 0.0, 1.3}); }

TEST(DoorFlight, OfficeFormationThroughADoorOfTheSmallHouse) {
  flyThroughTheDoor({"small_house_auto.yaml", -2.46, -1.25, 1.3});
}

}  // namespace
}  // namespace vleader
