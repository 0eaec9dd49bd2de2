// `flight_volume:` (docs/scenario-format.md): read with its defaults, and every bad volume named by
// file, key path and line: ceiling not above ground, start or goal outside it, a malformed bound.

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

const std::string kBase =
    "name: t\n"
    "start: {position: [0, 0, 1.5]}\n"
    "goal: {position: [5, 0, 1.5]}\n"
    "formation:\n"
    "  followers:\n"
    "    - {p: 0.3, q: 0.3}\n"
    "    - {p: 0.3, q: -0.3}\n";

int lineOf(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

void expectError(const std::string& yaml, const std::string& key, const std::string& line_needle,
                 const std::string& words) {
  try {
    loadScenarioFromString(yaml, "test.yaml", ".");
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.where().file, "test.yaml");
    EXPECT_EQ(e.where().key_path, key) << msg;
    EXPECT_EQ(e.where().line, lineOf(yaml, line_needle)) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

TEST(FlightVolumeLoader, ReadsTheBoundsAndLeavesTheRestOpen) {
  const Scenario s = loadScenarioFromString(kBase + "flight_volume: {z_min: 0.2, z_max: 2.5}\n", "t.yaml", ".");
  ASSERT_TRUE(s.flight_volume);
  EXPECT_EQ(s.flight_volume->min.z(), 0.2);
  EXPECT_EQ(s.flight_volume->max.z(), 2.5);
  EXPECT_TRUE(std::isinf(s.flight_volume->min.x()) && std::isinf(s.flight_volume->max.y()));
  const Scenario h = loadScenarioFromString(
      kBase + "flight_volume: {z_min: 0, z_max: 3, min: [-1, -2], max: [6, 2]}\n", "t.yaml", ".");
  EXPECT_EQ(h.flight_volume->min.head<2>(), Eigen::Vector2d(-1, -2));
  EXPECT_EQ(h.flight_volume->max.head<2>(), Eigen::Vector2d(6, 2));
  EXPECT_FALSE(loadScenarioFromString(kBase, "t.yaml", ".").flight_volume);
}

TEST(FlightVolumeLoader, CeilingMustBeAboveTheGround) {
  const std::string y = kBase + "flight_volume:\n  z_min: 2.0\n  z_max: 1.0\n";
  expectError(y, "flight_volume.z_max", "z_max", "above z_min");
}

TEST(FlightVolumeLoader, StartAndGoalMustBeInside) {
  expectError(kBase + "flight_volume: {z_min: 1.6, z_max: 3.0}\n", "start.position", "[0, 0, 1.5]",
              "not inside flight_volume");
  const std::string goal_out = kBase + "flight_volume: {z_min: 0, z_max: 3, min: [-1, -1], max: [4, 1]}\n";
  expectError(goal_out, "goal.position", "[5, 0, 1.5]", "not inside flight_volume");
  // Inside by its centre but not with its body: 0.1 m below the ceiling, radius 0.15.
  expectError(kBase + "flight_volume: {z_min: 0, z_max: 1.6}\n", "start.position", "[0, 0, 1.5]", "robot_radius");
}

TEST(FlightVolumeLoader, MalformedBoundsAreNamed) {
  const std::string y = kBase + "flight_volume:\n  z_min: 0\n  z_max: 3\n  min: [1, 2, 3]\n";
  expectError(y, "flight_volume.min", "min: [1", "2 numbers");
  const std::string z = kBase + "flight_volume:\n  z_min: 0\n";
  expectError(z, "flight_volume.z_max", "z_min: 0", "z_max");
  const std::string w = kBase + "flight_volume:\n  z_min: 0\n  z_max: 3\n  hight: 2\n";
  expectError(w, "flight_volume.hight", "hight", "unknown key");
}

}  // namespace
}  // namespace vleader
