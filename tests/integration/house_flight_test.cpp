// A flight through a real building: the small house Gazebo world imported whole
// (scenarios/small_house.yaml, maps/aws_small_house.yaml). The map the repository ships is the
// importer's output today (byte for byte), and the formation flies from the bedroom through the
// doorway to the kitchen with clearance and separation kept.

#include <gtest/gtest.h>

#include "cli_run.hpp"
#include "vleader/importers/world_import.hpp"
#include "vleader/scenarios/scenario_flight.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

const std::string kRoot = std::string(VLEADER_TEST_DATA) + "/../..";

TEST(HouseFlight, TheShippedMapIsTheImportOfTheWorld) {
  const std::string house = std::string(VLEADER_TEST_DATA) + "/worlds/aws_small_house/";
  WorldImportOptions o;
  o.model_paths = {house + "models"};
  const WorldImportResult r = importWorld(house + "worlds/small_house.world", o);
  EXPECT_EQ(worldMapYaml(r, "aws_small_house"), test::readText(kRoot + "/maps/aws_small_house.yaml"))
      << "maps/aws_small_house.yaml is stale: re-run the import its scenario names";
}

TEST(HouseFlight, FromTheBedroomThroughTheDoorwayToTheKitchen) {
  const Scenario s = loadScenario(kRoot + "/scenarios/small_house.yaml");
  EXPECT_GE(s.obstacles.size(), 500u);
  const FlightResult r = flyFormation(scenarioFlightSetup(s));
  const FlightMetrics m = scenarioFlightMetrics(s, r);
  EXPECT_EQ(m.status, "success") << r.status_message;
  EXPECT_GE(r.min_obstacle_distance, s.safety_distance - 1e-3);
  EXPECT_GE(r.min_leader_obstacle_distance, s.safety_distance - 1e-3);
  EXPECT_GE(r.min_inter_robot_distance, s.min_separation - 1e-3);
  // The leader crosses the bedroom wall (x = −2.5) inside the doorway (y ∈ [−2.6, −0.25] at
  // the flight height, where the wall has no clearance for it elsewhere) and ends in the kitchen.
  std::vector<Eigen::Vector3d> leader;
  for (const auto& row : r.rows)
    if (row.robot == "leader") leader.push_back(row.position);
  bool crossed = false;
  for (size_t k = 1; k < leader.size(); ++k)
    if (leader[k - 1].x() < -2.5 && leader[k].x() >= -2.5) {
      crossed = true;
      EXPECT_GT(leader[k].y(), -2.6);
      EXPECT_LT(leader[k].y(), -0.25);
    }
  EXPECT_TRUE(crossed);
  EXPECT_TRUE(m.reached_goal);
}

}  // namespace
}  // namespace vleader
