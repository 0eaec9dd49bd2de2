// A crash that depended on the start yaw: a non-finite iterate of a follower's SLSQP solve reached
// a distance query, which threw, and the run exited 2 (bad input) with nothing written (seen with
// start yaws 3.1416 and 0 on imported buildings). Now no non-finite point is queried (the problems
// evaluate to NaN there, the solver ends that step as a numerical failure and the follower flies
// its safest plan). The flights here start at yaws near ±π and at 0 in a room of our own with a
// door; each must end as a flight (exit 0 or 1) with its outputs, never as bad input (2) or an
// internal error (3).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "scratch.hpp"

namespace vleader {
namespace {

std::string room(const std::string& yaw) {
  return "name: yaw_" + yaw +
         "\n"
         "map:\n"
         "  obstacles:\n"
         "    - {name: wall_south, type: box, center: [0, -2.4, 1.5], size: [0.1, 3.6, 3.0], yaw: 0}\n"
         "    - {name: wall_north, type: box, center: [0, 2.4, 1.5], size: [0.1, 3.6, 3.0], yaw: 0}\n"
         "    - {name: outer_south, type: box, center: [0, -4.3, 1.5], size: [12, 0.2, 3.0], yaw: 0}\n"
         "    - {name: outer_north, type: box, center: [0, 4.3, 1.5], size: [12, 0.2, 3.0], yaw: 0}\n"
         "    - {name: floor, type: box, center: [0, 0, -0.05], size: [12, 8.6, 0.1], yaw: 0}\n"
         "start: {position: [3.0, 0.3, 1.2], yaw: " +
         yaw +
         "}\n"
         "goal: {position: [-3.0, -0.2, 1.2], tolerance: 0.3}\n"
         "flight_volume: {z_min: 0.0, z_max: 2.5}\n"
         "formation:\n"
         "  followers:\n"
         "    - {p: 0.5, q: 0.4, r: 0}\n"
         "    - {p: 0.5, q: -0.4, r: 0}\n"
         "    - {p: 0.9, q: 0.4, r: 0}\n"
         "    - {p: 0.9, q: -0.4, r: 0}\n"
         "robot_radius: 0.15\n"
         "safety_distance: 0.15\n"
         "min_separation: 0.3\n"
         "initial: {type: auto, corners: maneuver, speed: 0.8, time_limit: 5.0}\n"
         "simulation: {max_time: 40, seed: 1}\n";
}

class StartYaw : public ::testing::TestWithParam<const char*> {};

TEST_P(StartYaw, EndsAsAFlightWithItsOutputs) {
  const std::string yaw = GetParam();
  const auto dir = test::scratchDir("start_yaw_" + yaw);
  test::writeText(dir / "room.yaml", room(yaw));
  std::string out;
  const int rc = test::runVleader("run " + (dir / "room.yaml").string() + " -o " + (dir / "out").string() +
                                      " --no-figures",
                                  &out, 300);
  EXPECT_TRUE(rc == 0 || rc == 1) << "exit " << rc << ":\n" << out;
  EXPECT_EQ(out.find("distance query"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "metrics.json")) << out;
}

INSTANTIATE_TEST_SUITE_P(NearPiAndZero, StartYaw, ::testing::Values("3.1416", "3.14159", "-3.1416", "0"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = (c == '.' ? '_' : c == '-' ? 'm' : c);
                           return "yaw_" + n;
                         });

}  // namespace
}  // namespace vleader
