// Scenario/map loader: every bad input names its file, key path and (where the parser has one)
// line; defaults; includes; and every shipped file under scenarios/ loads (docs/scenario-format.md, §10).

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <fstream>
#include <optional>
#include <set>

#include "vleader/common/input_error.hpp"
#include "vleader/scenarios/scenario_checks.hpp"
#include "vleader/scenarios/scenario_loader.hpp"

namespace vleader {
namespace {

namespace fs = std::filesystem;

const std::string kHead =
    "name: t\n"
    "start: {position: [0, 0, 1.5]}\n"
    "goal: {position: [5, 0, 1.5]}\n";
const std::string kFormation =
    "formation:\n"
    "  followers:\n"
    "    - {p: 0.3, q: 0.3}\n"
    "    - {p: 0.3, q: -0.3}\n";
const std::string kMinimal = kHead + kFormation;

/// 1-based line of the first occurrence of `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::optional<InputError> errorOf(const std::string& yaml, const std::string& base_dir = ".") {
  try {
    loadScenarioFromString(yaml, "test.yaml", base_dir);
  } catch (const InputError& e) {
    return e;
  }
  return std::nullopt;
}

/// The error names `key_path`, is reported at the line holding `line_needle` (if given), and its
/// message contains `words`.
void expectError(const std::string& yaml, const std::string& key_path, const std::string& line_needle,
                 const std::string& words) {
  const auto e = errorOf(yaml);
  ASSERT_TRUE(e.has_value()) << "no error for:\n" << yaml;
  EXPECT_EQ(e->where().file, "test.yaml");
  EXPECT_EQ(e->where().key_path, key_path) << e->what();
  const std::string msg = e->what();
  EXPECT_NE(msg.find(key_path), std::string::npos) << msg;
  EXPECT_NE(msg.find(words), std::string::npos) << msg;
  if (!line_needle.empty()) {
    EXPECT_EQ(e->where().line, lineOf(yaml, line_needle)) << msg;
    EXPECT_NE(msg.find("test.yaml:" + std::to_string(e->where().line)), std::string::npos) << msg;
  }
}

/// A rule of planning rather than of the file (scenario_checks.hpp): the file loads, and one of
/// the checks' findings names `key_path` at the line holding `line_needle`, with `words`.
void expectFinding(const std::string& yaml, const std::string& key_path, const std::string& line_needle,
                   const std::string& words) {
  const auto findings = checkScenario(loadScenarioFromString(yaml, "test.yaml", "."));
  for (const auto& f : findings) {
    if (f.where.key_path != key_path || f.problem.find(words) == std::string::npos) continue;
    EXPECT_EQ(f.where.file, "test.yaml");
    EXPECT_EQ(f.where.line, lineOf(yaml, line_needle)) << f.message();
    return;
  }
  ADD_FAILURE() << "no finding at " << key_path << " with '" << words << "' among " << findings.size();
  for (const auto& f : findings) ADD_FAILURE() << f.message();
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("vleader_scen_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& rel, const std::string& text) const {
    const fs::path p = path_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// --- malformed YAML and structure ----------------------------------------------------------

TEST(ScenarioLoaderErrors, MalformedYamlReportsParserLine) {
  const std::string yaml = kHead + "formation:\n  followers: [{p: 0.3, q: 0.3}\nrobot_radius: 0.1\n";
  const auto e = errorOf(yaml);
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("malformed YAML"), std::string::npos) << e->what();
  EXPECT_GE(e->where().line, lineOf(yaml, "followers:"));
}

TEST(ScenarioLoaderErrors, MalformedBadIndentation) {
  const std::string yaml = kMinimal + "limits:\n  vt_max: 1\n vt_min: 0\n";
  const auto e = errorOf(yaml);
  ASSERT_TRUE(e);
  EXPECT_GT(e->where().line, 0) << e->what();
  EXPECT_NE(std::string(e->what()).find("malformed YAML"), std::string::npos) << e->what();
}

TEST(ScenarioLoaderErrors, EmptyFile) {
  const auto e = errorOf("");
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("empty"), std::string::npos);
}

TEST(ScenarioLoaderErrors, TopLevelNotAMapping) {
  expectError("- a\n- b\n", "", "- a", "expected a mapping");
}

TEST(ScenarioLoaderErrors, UnknownTopLevelKeySuggestsClosest) {
  const std::string yaml = kMinimal + "robot_radiuss: 0.2\n";
  expectError(yaml, "robot_radiuss", "robot_radiuss", "did you mean 'robot_radius'");
}

TEST(ScenarioLoaderErrors, UnknownNestedKeySuggestsClosest) {
  const std::string yaml = kMinimal + "planner:\n  weights:\n    obstacl: 1\n";
  expectError(yaml, "planner.weights.obstacl", "obstacl", "did you mean 'obstacle'");
}

TEST(ScenarioLoaderErrors, UnknownKeyInFollower) {
  const std::string yaml = kHead + "formation:\n  followers:\n    - {p: 0.3, q: 0.3, z: 1}\n";
  expectError(yaml, "formation.followers[0].z", "z: 1", "unknown key 'z'");
}

TEST(ScenarioLoaderErrors, DuplicateKey) {
  const std::string yaml = kMinimal + "robot_radius: 0.1\nrobot_radius: 0.12\n";
  expectError(yaml, "robot_radius", "robot_radius: 0.12", "twice");
}

// --- wrong types -----------------------------------------------------------------------------

TEST(ScenarioLoaderErrors, StringWhereNumber) {
  expectError(kMinimal + "robot_radius: abc\n", "robot_radius", "robot_radius", "expected a number");
}

TEST(ScenarioLoaderErrors, QuotedStringWhereNumber) {
  expectError(kMinimal + "safety_distance: \"0.2\"\n", "safety_distance", "safety_distance", "quoted string");
}

TEST(ScenarioLoaderErrors, StringWhereNumberInFollowerList) {
  const std::string yaml = kHead +
                           "formation:\n  followers:\n    - {p: 0.3, q: 0.3}\n    - {p: 0.3, q: -0.3}\n"
                           "    - {p: far, q: 0.6}\n";
  expectError(yaml, "formation.followers[2].p", "far", "expected a number");
}

TEST(ScenarioLoaderErrors, BoolWhereNumber) {
  expectError(kMinimal + "robot_radius: true\n", "robot_radius", "robot_radius", "boolean");
}

TEST(ScenarioLoaderErrors, NumberWhereBool) {
  expectError(kMinimal + "planner: {include_followers: 1}\n", "planner.include_followers",
              "include_followers", "true or false");
}

TEST(ScenarioLoaderErrors, ScalarWhereList) {
  const std::string yaml = "name: t\nstart: {position: 3}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "start.position", "start:", "expected a list of 3 numbers");
}

TEST(ScenarioLoaderErrors, VectorOfWrongLength) {
  const std::string yaml = "name: t\nstart: {position: [0, 0]}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "start.position", "start:", "got 2 element");
}

TEST(ScenarioLoaderErrors, ListWhereMapping) {
  expectError(kMinimal + "limits: [1, 2]\n", "limits", "limits", "expected a mapping");
}

TEST(ScenarioLoaderErrors, FloatWhereInteger) {
  expectError(kMinimal + "planner: {horizon_fixed: 2.5}\n", "planner.horizon_fixed", "horizon_fixed",
              "expected an integer");
}

// --- non-finite and out-of-range values ------------------------------------------------------

TEST(ScenarioLoaderErrors, NaN) {
  expectError(kMinimal + "safety_distance: .nan\n", "safety_distance", "safety_distance", "finite");
}

TEST(ScenarioLoaderErrors, Infinity) {
  expectError(kMinimal + "limits:\n  vt_max: .inf\n", "limits.vt_max", "vt_max", "finite");
}

TEST(ScenarioLoaderErrors, NegativeInfinityInVector) {
  const std::string yaml =
      "name: t\nstart: {position: [0, -.inf, 1]}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "start.position[1]", "start:", "finite");
}

TEST(ScenarioLoaderErrors, NegativeRadius) {
  expectError(kMinimal + "robot_radius: -0.1\n", "robot_radius", "robot_radius", "must be > 0");
}

TEST(ScenarioLoaderErrors, NegativeDuration) {
  expectError(kMinimal + "simulation:\n  max_time: -5\n", "simulation.max_time", "max_time", "must be > 0");
}

TEST(ScenarioLoaderErrors, NegativeLimit) {
  expectError(kMinimal + "limits: {omega_max: -1}\n", "limits.omega_max", "omega_max", "must be > 0");
}

TEST(ScenarioLoaderErrors, ZeroDt) {
  expectError(kMinimal + "planner:\n  dt: 0\n", "planner.dt", "dt: 0", "must be in");
}

TEST(ScenarioLoaderErrors, DtOutsideSensibleRange) {
  expectError(kMinimal + "planner:\n  dt: 250\n", "planner.dt", "dt: 250", "must be in [0.01, 2]");
}

TEST(ScenarioLoaderErrors, ZeroDtMax) {
  expectError(kMinimal + "planner:\n  dt_max: 0\n", "planner.dt_max", "dt_max", "must be in");
}

TEST(ScenarioLoaderErrors, ZeroRobotRadius) {
  expectError(kMinimal + "robot_radius: 0\n", "robot_radius", "robot_radius", "must be > 0");
}

TEST(ScenarioLoaderErrors, VtMinAboveVtMax) {
  expectError(kMinimal + "limits:\n  vt_min: 2\n  vt_max: 1\n", "limits.vt_min", "vt_min",
              "greater than vt_max");
}

TEST(ScenarioLoaderErrors, DtMinAboveDtMax) {
  expectError(kMinimal + "planner:\n  dt_min: 3\n  dt_max: 2\n", "planner.dt_min", "dt_min",
              "greater than dt_max");
}

TEST(ScenarioLoaderErrors, HorizonBelowOne) {
  expectError(kMinimal + "planner: {horizon_fixed: 0}\n", "planner.horizon_fixed", "horizon_fixed",
              "[1, 1000]");
  expectError(kMinimal + "follower: {horizon: -2}\n", "follower.horizon", "horizon", "[1, 1000]");
}

TEST(ScenarioLoaderErrors, DetectionDistanceBelowSafetyDistance) {
  expectError(kMinimal + "planner: {detection_distance: 0.1}\n", "planner.detection_distance",
              "detection_distance", "greater than safety_distance");
}

// --- required keys and formation -------------------------------------------------------------

TEST(ScenarioLoaderErrors, MissingStart) {
  const std::string yaml = "name: t\ngoal: {position: [5, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "start", "name:", "missing required key 'start'");
}

TEST(ScenarioLoaderErrors, MissingGoal) {
  const std::string yaml = "name: t\nstart: {position: [0, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "goal", "name:", "missing required key 'goal'");
}

TEST(ScenarioLoaderErrors, MissingFollowersUsesParentLine) {
  const std::string yaml = kHead + "formation:\n  safety_radius: 0.2\n";
  expectError(yaml, "formation.followers", "safety_radius", "missing required key 'followers'");
}

TEST(ScenarioLoaderErrors, NoFollowers) {
  expectError(kHead + "formation:\n  followers: []\n", "formation.followers", "followers",
              "at least one follower");
}

TEST(ScenarioLoaderErrors, IdenticalFollowerOffsets) {
  const std::string yaml =
      kHead + "formation:\n  followers:\n    - {p: 0.3, q: 0.3}\n    - {p: 0.3, q: 0.3, r: 0}\n";
  expectFinding(yaml, "formation.followers[1]", "r: 0}", "same offset as follower 1");
}

TEST(ScenarioLoaderErrors, StartEqualsGoal) {
  const std::string yaml =
      "name: t\nstart: {position: [1, 2, 1.5]}\ngoal: {position: [1, 2, 1.5]}\n" + kFormation;
  expectError(yaml, "goal.position", "goal:", "within tolerance");
}

TEST(ScenarioLoaderErrors, StartInsideObstacle) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {name: b, type: box, center: [0, 0, 1.5], size: [1, 1, 1]}\n";
  expectFinding(yaml, "start.position", "start:", "inside obstacle 'b'");
}

TEST(ScenarioLoaderErrors, GoalInsideConvexObstacle) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {name: h, type: convex, vertices: [[4,-1,0],[6,-1,0],[5,1,0],"
      "[5,0,3]]}\n";
  expectFinding(yaml, "goal.position", "goal:", "inside obstacle 'h'");
}

TEST(ScenarioLoaderErrors, MinSeparationBelowRobotDiameter) {
  expectError(kMinimal + "min_separation: 0.2\n", "min_separation", "min_separation", "twice robot_radius");
}

// --- obstacles -------------------------------------------------------------------------------

TEST(ScenarioLoaderErrors, UnknownObstacleType) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {type: cube, center: [3, 3, 1], size: [1, 1, 1]}\n";
  expectError(yaml, "map.obstacles[0].type", "cube", "unknown value 'cube'");
}

TEST(ScenarioLoaderErrors, ZeroBoxSize) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {name: a, type: box, center: [3, 3, 1], size: [1, 1, 1]}\n"
      "    - {name: b, type: box, center: [3, -3, 1],\n"
      "       size: [1, 0, 1]}\n";
  expectError(yaml, "map.obstacles[1].size[1]", "size: [1, 0", "must be > 0");
}

TEST(ScenarioLoaderErrors, ZeroSphereRadius) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 0}\n";
  expectError(yaml, "map.obstacles[0].radius", "radius: 0", "must be > 0");
}

// Geometry far beyond any map passed validation and then crashed the broad phase of a run.
TEST(ScenarioLoaderErrors, ObstacleFarBeyondAnyMap) {
  const std::string yaml = kMinimal +
                           "map:\n  obstacles:\n    - {type: box, center: [3, 3, 1], size: [1, 1, 1]}\n"
                           "    - {type: box, center: [2e154, 0, 1.5], size: [1, 1, 1]}\n";
  expectError(yaml, "map.obstacles[1].center[0]", "2e154", "must be within +-1e6 m");
}

TEST(ScenarioLoaderErrors, HugeObstacleSizes) {
  expectError(kMinimal + "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 1e200}\n",
              "map.obstacles[0].radius", "radius: 1e200", "at most 100000");
  expectError(kMinimal + "map:\n  obstacles:\n    - {type: box, center: [3, 3, 1], size: [1, 2e5, 1]}\n",
              "map.obstacles[0].size[1]", "2e5", "at most 1e5 m");
}

TEST(ScenarioLoaderErrors, StartFarBeyondAnyMap) {
  const std::string yaml =
      "name: t\nstart: {position: [0, -1.1e6, 1.5]}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation;
  expectError(yaml, "start.position[1]", "-1.1e6", "must be within +-1e6 m");
}

// Every number has a plausible range (docs/scenario-format.md), so a run's work and memory are bounded.
TEST(ScenarioLoaderErrors, NumbersOutsideTheirPlausibleRange) {
  expectError(kMinimal + "limits: {vt_max: 1e4}\n", "limits.vt_max", "vt_max", "at most 1000");
  expectError(kMinimal + "limits: {omega_max: 1e3}\n", "limits.omega_max", "omega_max", "at most 100");
  expectError(kMinimal + "robot_radius: 2e5\n", "robot_radius", "robot_radius", "at most 100000");
  expectError(kMinimal + "planner: {weights: {goal: 1e12}}\n", "planner.weights.goal", "weights",
              "[0, 1e+09]");
  expectError(kMinimal + "simulation: {max_time: 1e6}\n", "simulation.max_time", "max_time",
              "at most 100000");
  expectError(kMinimal + "planner: {dt: 0.01}\nsimulation: {max_time: 1000}\n", "simulation", "",
              "more than 20000 MPC steps");
  expectError(
      "name: t\nstart: {position: [0, 0, 1.5], yaw: 100}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation,
      "start.yaw", "yaw: 100", "must be in [-6.28319, 6.28319]");
}

TEST(ScenarioLoaderErrors, TooManyFollowers) {
  std::string yaml = kHead + "min_separation: 0.3\nformation:\n  followers:\n";
  for (int i = 1; i <= 101; ++i) yaml += "    - {p: " + std::to_string(0.5 * i) + ", q: 0}\n";
  expectError(yaml, "formation.followers", "p: 0.500000", "at most 100 items, got 101");
}

TEST(ScenarioLoaderErrors, StatisticsWeightsMustBeDistinct) {
  const std::string stats = "statistics:\n  region: {min: [0, 0, 0], max: [4, 4, 3]}\n  weights: [0, 1, 1]\n";
  expectError(kMinimal + stats, "statistics.weights[2]", "weights:", "listed twice");
}

// --- cylinders (Gazebo's <cylinder>: radius and length, upright) ------------------------------

TEST(ScenarioLoaderCylinder, ReadsCentreRadiusAndLength) {
  const Scenario s = loadScenarioFromString(
      kMinimal + "map:\n  obstacles:\n    - {name: post, type: cylinder, center: [3, 2, 1], radius: 0.4,"
                 " length: 2, discovered_within: 1.5}\n",
      "test.yaml", ".");
  ASSERT_EQ(s.obstacles.size(), 1u);
  const Obstacle& o = s.obstacles[0];
  EXPECT_EQ(o.shape, ObstacleShape::Cylinder);
  EXPECT_EQ(o.name, "post");
  EXPECT_TRUE(o.center.isApprox(Eigen::Vector3d(3, 2, 1)));
  EXPECT_DOUBLE_EQ(o.radius, 0.4);
  EXPECT_DOUBLE_EQ(o.length, 2.0);
  EXPECT_DOUBLE_EQ(*o.discovered_within, 1.5);
}

TEST(ScenarioLoaderCylinder, ErrorsNameFileKeyAndLine) {
  const std::string head =
      kMinimal + "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 0.5}\n";
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0.5}\n", "map.obstacles[1].length",
              "", "required");
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0, length: 1}\n",
              "map.obstacles[1].radius", "radius: 0, length", "must be > 0");
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0.5,\n       length: -2}\n",
              "map.obstacles[1].length", "length: -2", "must be > 0");
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0.5, length: 2e5}\n",
              "map.obstacles[1].length", "length: 2e5", "at most 100000");
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0.5, length: 1, size: [1, 1, 1]}\n",
              "map.obstacles[1].size", "size", "does not apply to a cylinder");
  expectError(head + "    - {type: cylinder, center: [3, -3, 1], radius: 0.5, length: \"1\"}\n",
              "map.obstacles[1].length", "length", "expected a number");
  expectError(
      kMinimal + "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 0.5, length: 1}\n",
      "map.obstacles[0].length", "length", "does not apply to a sphere");
  expectError(
      kMinimal + "map:\n  obstacles:\n    - {type: cylinder, center: [3, 3, 1], radius: 0.5, lenght: 1}\n",
      "map.obstacles[0].lenght", "lenght", "did you mean 'length'");
}

TEST(ScenarioLoaderCylinder, StartNearOrInsideACylinder) {
  // The start (0, 0, 1.5) is 0.1 m from the side: closer than robot_radius 0.15.
  expectFinding(kMinimal +
                  "map:\n  obstacles:\n    - {name: c, type: cylinder, center: [0.6, 0, 1], radius: 0.5, "
                  "length: 2}\n",
              "start.position", "start:", "inside obstacle 'c' (the robot overlaps it by 0.050 m)");
  // Inside, by the cap: the start is 0.5 m below the top.
  expectFinding(
      kMinimal +
          "map:\n  obstacles:\n    - {name: c, type: cylinder, center: [0, 0, 0], radius: 1, length: 4}\n",
      "start.position", "start:", "inside obstacle 'c'");
  // 0.2 m above the top is clear.
  EXPECT_NO_THROW(loadScenarioFromString(
      kMinimal + "map:\n  obstacles:\n    - {type: cylinder, center: [0, 0, 0.3], radius: 1, length: 2}\n",
      "test.yaml", "."));
}

TEST(ScenarioLoaderErrors, KeyNotForThisShape) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], size: [1, 1, 1]}\n";
  expectError(yaml, "map.obstacles[0].size", "size", "does not apply to a sphere");
}

TEST(ScenarioLoaderErrors, ConvexTooFewPoints) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {type: convex, vertices: [[3,3,0],[4,3,0],[3,4,0]]}\n";
  expectError(yaml, "map.obstacles[0].vertices", "vertices", "at least 4 points");
}

TEST(ScenarioLoaderErrors, ConvexCoplanar) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {type: convex, vertices: [[3,3,0],[4,3,0],[3,4,0],[4,4,0],[3.5,3.5,0]]}\n";
  expectError(yaml, "map.obstacles[0].vertices", "vertices", "degenerate");
}

TEST(ScenarioLoaderErrors, ConvexCollinear) {
  const std::string yaml =
      kMinimal + "map:\n  obstacles:\n    - {type: convex, vertices: [[3,3,0],[4,3,0],[5,3,0],[6,3,0]]}\n";
  expectError(yaml, "map.obstacles[0].vertices", "vertices", "degenerate");
}

TEST(ScenarioLoaderErrors, BothDiscoveryKinds) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 0.5, discovered_at: 2,"
      " discovered_within: 1.5}\n";
  expectError(yaml, "map.obstacles[0].discovered_within", "discovered_at", "not both");
}

TEST(ScenarioLoaderErrors, NegativeDiscoveryTime) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {type: sphere, center: [3, 3, 1], radius: 0.5, discovered_at: -1}\n";
  expectError(yaml, "map.obstacles[0].discovered_at", "discovered_at", "must be >= 0");
}

TEST(ScenarioLoaderErrors, DuplicateObstacleNames) {
  const std::string yaml =
      kMinimal +
      "map:\n  obstacles:\n    - {name: w, type: sphere, center: [3, 3, 1], radius: 0.5}\n"
      "    - {name: w, type: sphere, center: [3, -3, 1], radius: 0.5}\n";
  expectError(yaml, "map.obstacles[1].name", "center: [3, -3", "duplicate obstacle name 'w'");
}

// --- enums and initial trajectory ------------------------------------------------------------

TEST(ScenarioLoaderErrors, UnknownInitialType) {
  expectError(kMinimal + "initial: {type: waypoint}\n", "initial.type", "initial",
              "did you mean 'waypoints'");
}

TEST(ScenarioLoaderErrors, UnknownCornerMode) {
  expectError(kMinimal + "initial: {waypoints: [[2, 0, 1.5]], corners: curve}\n", "initial.corners",
              "initial", "unknown value 'curve'");
}

TEST(ScenarioLoaderErrors, UnknownSolver) {
  expectError(kMinimal + "planner: {solver: snopt}\n", "planner.solver", "planner", "unknown value 'snopt'");
}

TEST(ScenarioLoaderErrors, UnknownView) {
  const std::string yaml = kMinimal + "render:\n  views:\n    - top\n    - side\n";
  expectError(yaml, "render.views[1]", "- side", "unknown value 'side'");
}

TEST(ScenarioLoaderErrors, UnknownFigureFormat) {
  expectError(kMinimal + "render: {format: eps}\n", "render.format", "render", "unknown value 'eps'");
}

TEST(ScenarioLoaderErrors, EmptyWaypoints) {
  expectError(kMinimal + "initial:\n  type: waypoints\n  waypoints: []\n", "initial.waypoints",
              "waypoints: []", "at least one waypoint");
}

TEST(ScenarioLoaderErrors, MissingWaypoints) {
  expectError(kMinimal + "initial:\n  type: waypoints\n", "initial.waypoints", "type: waypoints",
              "missing required key");
}

TEST(ScenarioLoaderErrors, EmptyControls) {
  expectError(kMinimal + "initial:\n  type: controls\n  controls: []\n", "initial.controls", "controls: []",
              "at least one control");
}

TEST(ScenarioLoaderErrors, ControlWithNegativeDuration) {
  const std::string yaml = kMinimal +
                           "initial:\n  type: controls\n  controls:\n    - {vt: 0.5, dt: 2}\n"
                           "    - {vt: 0.5, dt: -1}\n";
  expectError(yaml, "initial.controls[1].dt", "dt: -1", "must be > 0");
}

TEST(ScenarioLoaderErrors, InitialSpeedAboveLimit) {
  expectError(kMinimal + "initial: {waypoints: [[2, 0, 1.5]], speed: 3}\n", "initial.speed", "initial",
              "must be in");
}

TEST(ScenarioLoaderErrors, StatisticsRegionInverted) {
  const std::string yaml = kMinimal + "statistics:\n  region: {min: [0, 0, 0], max: [5, -1, 3]}\n";
  expectError(yaml, "statistics.region.max[1]", "region", "must be >= min");
}

// --- includes --------------------------------------------------------------------------------

TEST(ScenarioLoaderIncludes, MissingIncludeFile) {
  TempDir dir;
  const std::string yaml = kMinimal + "map:\n  include: [maps/nothere.yaml]\n";
  const auto e = errorOf(yaml, dir.path().string());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where().key_path, "map.include[0]");
  EXPECT_EQ(e->where().line, lineOf(yaml, "include"));
  EXPECT_NE(std::string(e->what()).find("file not found"), std::string::npos) << e->what();
  EXPECT_NE(std::string(e->what()).find("nothere.yaml"), std::string::npos) << e->what();
}

TEST(ScenarioLoaderIncludes, DuplicateNameAcrossIncludedMap) {
  TempDir dir;
  dir.write("maps/a.yaml", "obstacles:\n  - {name: wall, type: box, center: [3, 3, 1], size: [1, 1, 1]}\n");
  const std::string yaml = kMinimal +
                           "map:\n  include: [maps/a.yaml]\n  obstacles:\n"
                           "    - {name: wall, type: sphere, center: [3, -3, 1], radius: 0.5}\n";
  const auto e = errorOf(yaml, dir.path().string());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where().key_path, "map.obstacles[0].name");
  EXPECT_NE(std::string(e->what()).find("duplicate obstacle name 'wall'"), std::string::npos) << e->what();
  EXPECT_NE(std::string(e->what()).find("a.yaml:2"), std::string::npos) << e->what();
}

TEST(ScenarioLoaderIncludes, ErrorInsideIncludedMapNamesThatFile) {
  TempDir dir;
  const std::string map = dir.write("m.yaml",
                                    "source: {file: x.dae}\nobstacles:\n"
                                    "  - {type: sphere, center: [3, 3, 1], radius: 0.5}\n"
                                    "  - {type: sphere, center: [3, 3, 1], radius: -0.5}\n");
  const auto e = errorOf(kMinimal + "map: {include: [m.yaml]}\n", dir.path().string());
  ASSERT_TRUE(e);
  EXPECT_EQ(e->where().file, fs::path(map).lexically_normal().string());
  EXPECT_EQ(e->where().key_path, "obstacles[1].radius");
  EXPECT_EQ(e->where().line, 4);
}

TEST(ScenarioLoaderIncludes, MalformedIncludedMap) {
  TempDir dir;
  dir.write("m.yaml", "obstacles:\n  - {type: sphere, center: [3, 3, 1], radius: 0.5\n");
  const auto e = errorOf(kMinimal + "map: {include: [m.yaml]}\n", dir.path().string());
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("m.yaml:"), std::string::npos) << e->what();
  EXPECT_NE(std::string(e->what()).find("malformed YAML"), std::string::npos) << e->what();
}

TEST(ScenarioLoaderIncludes, RelativeToIncludingFileAndInOrder) {
  TempDir dir;
  dir.write("maps/office.yaml",
            "name: office\ndescription: test map\nsource: {file: office.dae, scale: 1}\n"
            "options: {up: z, anything: [1, 2, {x: y}]}\nobstacles:\n"
            "  - {name: desk, type: box, center: [2, 3, 0.5], size: [1, 1, 1], yaw: 0.3}\n"
            "  - {type: convex, vertices: [[0,5,0],[1,5,0],[0,6,0],[0,5,1]], discovered_at: 4}\n");
  const std::string scen =
      dir.write("scen/s.yaml", kMinimal +
                                   "map:\n  include: [../maps/office.yaml]\n  obstacles:\n"
                                   "    - {type: sphere, center: [3, -3, 1], radius: 0.5,"
                                   " discovered_within: 2}\n");
  const Scenario s = loadScenario(scen);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].name, "desk");
  EXPECT_EQ(s.obstacles[0].shape, ObstacleShape::Box);
  EXPECT_DOUBLE_EQ(s.obstacles[0].yaw, 0.3);
  EXPECT_EQ(s.obstacles[1].name, "obstacle_1");
  EXPECT_EQ(s.obstacles[1].shape, ObstacleShape::Convex);
  EXPECT_EQ(s.obstacles[1].points.size(), 4u);
  EXPECT_DOUBLE_EQ(*s.obstacles[1].discovered_at, 4.0);
  EXPECT_EQ(s.obstacles[2].name, "obstacle_2");
  EXPECT_EQ(s.obstacles[2].shape, ObstacleShape::Sphere);
  EXPECT_DOUBLE_EQ(*s.obstacles[2].discovered_within, 2.0);
  EXPECT_FALSE(s.obstacles[2].discovered_at.has_value());
  EXPECT_TRUE(s.obstacles[0].knownFromStart());

  const auto map = loadMap((dir.path() / "maps/office.yaml").string());
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map[1].name, "obstacle_1");
  EXPECT_EQ(detectFileKind((dir.path() / "maps/office.yaml").string()), VleaderFileKind::Map);
  EXPECT_EQ(detectFileKind(scen), VleaderFileKind::Scenario);
  // The file and its include load; the one finding is a planning rule: kMinimal's followers put
  // the leader on their migration circle (r_s = 0), not in front of it (thesis 5.1).
  const auto problems = validateFile(scen);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("not in front"), std::string::npos) << problems[0];
}

TEST(ScenarioLoaderFiles, ValidateReportsOneLinePerBadFile) {
  TempDir dir;
  const std::string bad = dir.write("bad.yaml", kMinimal + "robot_radius: -1\n");
  const auto problems = validateFile(bad);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find(bad + ":" +
                             std::to_string(lineOf(kMinimal + "robot_radius: -1\n", "robot_radius")) + ":"),
            std::string::npos)
      << problems[0];
  EXPECT_EQ(problems[0].find('\n'), std::string::npos);
  // A scenario that lost its start is still validated as a scenario.
  const std::string nostart = dir.write("nostart.yaml", "goal: {position: [1, 0, 0]}\n" + kFormation);
  ASSERT_EQ(validateFile(nostart).size(), 1u);
  EXPECT_NE(validateFile(nostart)[0].find("missing required key 'start'"), std::string::npos);
  EXPECT_EQ(validateFile((dir.path() / "none.yaml").string()).size(), 1u);
  const std::string neither = dir.write("neither.yaml", "foo: 1\n");
  EXPECT_NE(validateFile(neither).at(0).find("neither a scenario"), std::string::npos);
  const std::string badmap = dir.write("map.yaml", "obstacles:\n  - {type: box, center: [0, 0, 0]}\n");
  EXPECT_NE(validateFile(badmap).at(0).find("obstacles[0].size"), std::string::npos)
      << validateFile(badmap)[0];
}

// --- defaults --------------------------------------------------------------------------------

TEST(ScenarioLoaderDefaults, MinimalScenarioGetsDocumentedDefaults) {
  const Scenario s = loadScenarioFromString(
      "start: {position: [0, 0, 1.5]}\ngoal: {position: [5, 0, 1.5]}\n" + kFormation, "dir/minimal.yaml");
  EXPECT_EQ(s.name, "minimal");  // file stem
  EXPECT_EQ(s.source_file, "dir/minimal.yaml");
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_DOUBLE_EQ(s.start.yaw, 0.0);
  EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.3);
  EXPECT_DOUBLE_EQ(s.robot_radius, 0.15);
  EXPECT_DOUBLE_EQ(s.safety_distance, 0.2);
  EXPECT_DOUBLE_EQ(s.min_separation, 0.3);
  EXPECT_DOUBLE_EQ(s.formation.safety_radius, -1.0);
  ASSERT_EQ(s.formation.followers.size(), 2u);
  EXPECT_DOUBLE_EQ(s.formation.followers[1].q, -0.3);
  EXPECT_DOUBLE_EQ(s.formation.followers[1].r, 0.0);
  EXPECT_DOUBLE_EQ(s.limits.vt_max, 1.0);
  EXPECT_EQ(s.planner.horizon_fixed, 6);
  EXPECT_EQ(s.planner.horizon_variable, 10);
  EXPECT_DOUBLE_EQ(s.planner.dt, 0.25);
  EXPECT_DOUBLE_EQ(s.planner.weights.rotation, 75.0);
  EXPECT_DOUBLE_EQ(s.planner.rotation_penalty.b, 1000.0);
  EXPECT_TRUE(s.planner.include_followers);
  EXPECT_FALSE(s.planner.try_arc_for_maneuver);
  EXPECT_EQ(s.follower.horizon, 6);
  EXPECT_EQ(s.follower.algorithm, NlpAlgorithm::Slsqp);
  EXPECT_EQ(s.initial.kind, InitialKind::Waypoints);
  ASSERT_EQ(s.initial.waypoints.size(), 1u);  // straight to the goal
  EXPECT_TRUE(s.initial.waypoints[0].isApprox(s.goal));
  EXPECT_EQ(s.initial.corners, CornerMode::Maneuver);
  EXPECT_DOUBLE_EQ(s.simulation.max_time, 120.0);
  EXPECT_EQ(s.simulation.seed, 1u);
  EXPECT_EQ(s.render.width, 1600);
  EXPECT_EQ(s.render.views, (std::vector<std::string>{"perspective", "top"}));
  EXPECT_EQ(s.render.format, "png");
  EXPECT_FALSE(s.statistics.has_value());
}

TEST(ScenarioLoaderDefaults, EverySectionIsRead) {
  const std::string yaml =
      kMinimal +
      "description: full\nrobot_radius: 0.1\nsafety_distance: 0.15\nmin_separation: 0.25\n"
      "limits: {vt_min: 0.1, vt_max: 1.2, vn_max: 0.3, omega_max: 0.8, accel_max: 0.9,"
      " omega_accel_max: 1.5}\n"
      "planner:\n  horizon_fixed: 4\n  horizon_variable: 8\n  dt: 0.2\n  dt_min: 0.2\n"
      "  dt_max: 3\n  samples_per_element: 5\n  detection_distance: 1.2\n"
      "  weights: {obstacle: 2, curvature: 0.4, length: 0.2, time: 1.5, goal: 20, rotation: 0}\n"
      "  rotation_penalty: {b: 500, c: 10, alpha_min: 0.5}\n  migration_time: 0.8\n"
      "  include_followers: false\n  try_arc_for_maneuver: yes\n  max_iterations: 50\n"
      "  tolerance: 1e-5\n  max_cpu_time: 2\n"
      "follower: {horizon: 5, max_deviation: 0.4, detection_distance: 0.9,"
      " weights: {obstacle: 3, formation: 8, curvature: 0.2, control: 2}, max_iterations: 30}\n"
      "initial: {type: controls, controls: [{alpha: 1.0, vt: 0.5, vn: 0, omega: 0.2, dt: 2}],"
      " corners: arc, speed: 0.6, arc_radius: 0.8, time_limit: 3, margin: 0.1}\n"
      "simulation: {max_time: 60, seed: 42, goal_settle_speed: 0.1}\n"
      "render: {width: 800, height: 600, views: [top], azimuth: 30, elevation: 60, format: pdf}\n"
      "statistics: {obstacles_per_run: 3, region: {min: [0, -1, 1], max: [5, 1, 2]},"
      " size: {min: [0.2, 0.2, 0.2], max: [1, 1, 1]}, min_clearance: 0.5,"
      " weights: [0, 75], runs: 10}\n";
  const Scenario s = loadScenarioFromString(yaml, "full.yaml");
  EXPECT_EQ(s.description, "full");
  EXPECT_DOUBLE_EQ(s.limits.omega_accel_max, 1.5);
  EXPECT_DOUBLE_EQ(s.planner.rotation_penalty.alpha_min, 0.5);
  EXPECT_DOUBLE_EQ(s.planner.weights.rotation, 0.0);
  EXPECT_FALSE(s.planner.include_followers);
  EXPECT_TRUE(s.planner.try_arc_for_maneuver);
  EXPECT_DOUBLE_EQ(s.planner.tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(s.follower.weights.control, 2.0);
  EXPECT_EQ(s.initial.kind, InitialKind::Controls);
  ASSERT_EQ(s.initial.controls.size(), 1u);
  EXPECT_DOUBLE_EQ(s.initial.controls[0].alpha, 1.0);
  EXPECT_EQ(s.initial.corners, CornerMode::Arc);
  EXPECT_DOUBLE_EQ(s.initial.auto_time_limit, 3.0);
  EXPECT_DOUBLE_EQ(s.initial.auto_margin, 0.1);
  EXPECT_EQ(s.simulation.seed, 42u);
  EXPECT_DOUBLE_EQ(s.render.azimuth_deg, 30.0);
  EXPECT_EQ(s.render.views, std::vector<std::string>{"top"});
  EXPECT_EQ(s.render.format, "pdf");
  ASSERT_TRUE(s.statistics.has_value());
  EXPECT_EQ(s.statistics->obstacles_per_run, 3);
  EXPECT_DOUBLE_EQ(s.statistics->region_max.y(), 1.0);
  EXPECT_EQ(s.statistics->weights, (std::vector<double>{0, 75}));
  EXPECT_EQ(s.statistics->runs, 10);
}

TEST(ScenarioLoaderDefaults, InitialAutoShorthand) {
  const Scenario s = loadScenarioFromString(kMinimal + "initial: auto\n", "a.yaml");
  EXPECT_EQ(s.initial.kind, InitialKind::Auto);
}

// --- the shipped scenarios -------------------------------------------------------------------

TEST(ShippedScenarios, EveryFileUnderScenariosLoads) {
  std::set<std::string> stems;
  for (const auto& e : fs::recursive_directory_iterator(VLEADER_SCENARIOS_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string p = e.path().string();
    SCOPED_TRACE(p);
    const auto problems = validateFile(p);
    EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems[0]);
    if (detectFileKind(p) != VleaderFileKind::Scenario) continue;
    const Scenario s = loadScenario(p);
    stems.insert(e.path().stem().string());
    // The buildings (an imported CAD mesh, an imported Gazebo world) are not thesis experiments.
    if (e.path().stem() != "office" && e.path().stem() != "small_house") {
      EXPECT_NE(s.description.find("Thesis 6."), std::string::npos) << s.description;
    }
    EXPECT_NEAR(s.start.position.z(), 1.5, 0.3);
    EXPECT_NEAR(s.goal.z(), 1.5, 0.3);
    EXPECT_DOUBLE_EQ(s.robot_radius, 0.15);
    EXPECT_GE(s.safety_distance, 0.15);
    EXPECT_LE(s.safety_distance, 0.2);
    EXPECT_DOUBLE_EQ(s.min_separation, 0.3);
  }
  for (const char* name :
       {"rotation_maneuver", "obstacle_avoidance", "corridor", "slalom", "large_formation", "statistics"})
    EXPECT_TRUE(stems.count(name)) << name;
}

TEST(ShippedScenarios, FormationsMatchThesisTables) {
  const std::string dir = VLEADER_SCENARIOS_DIR;
  const auto offsets = [&](const std::string& name) {
    return loadScenario(dir + "/" + name + ".yaml").formation.followers;
  };
  const auto t1 = offsets("rotation_maneuver");
  ASSERT_EQ(t1.size(), 4u);
  EXPECT_DOUBLE_EQ(t1[2].p, 0.8);
  EXPECT_DOUBLE_EQ(t1[1].q, -0.3);
  const auto t2 = offsets("obstacle_avoidance");
  ASSERT_EQ(t2.size(), 4u);
  EXPECT_DOUBLE_EQ(t2[3].p, 1.0);
  EXPECT_DOUBLE_EQ(t2[0].q, 0.4);
  EXPECT_DOUBLE_EQ(offsets("corridor")[2].p, 0.9);
  EXPECT_DOUBLE_EQ(offsets("slalom")[3].p, 1.1);
  const auto t5 = offsets("large_formation");
  ASSERT_EQ(t5.size(), 10u);
  EXPECT_DOUBLE_EQ(t5[0].r, -0.25);
  EXPECT_DOUBLE_EQ(t5[9].q, -0.4);
  const Scenario st = loadScenario(dir + "/statistics.yaml");
  ASSERT_TRUE(st.statistics.has_value());
  EXPECT_EQ(st.initial.kind, InitialKind::Waypoints);
  EXPECT_EQ(st.initial.corners, CornerMode::Maneuver);
  EXPECT_EQ(st.statistics->weights, (std::vector<double>{0, 25, 50, 75, 150, 300, 1000}));
}

// --- Hostile input (docs/robustness.md): each test is the regression test of one case found by
// trying the loader as a hostile user would.

// A name with byte 0xFF passed the loader and broke the JSON writer after trajectory.csv was
// written (an "internal error" with a lone file left behind).
TEST(ScenarioLoaderHostile, NameWithAnInvalidUtf8ByteIsRefused) {
  std::string yaml = kMinimal;
  yaml.replace(0, 7, "name: \"a\xff" "b\"\n");
  expectError(yaml, "name", "name:", "not valid UTF-8: byte 0xFF at offset 1");
  // Valid multi-byte UTF-8 (a 2-, 3- and 4-byte sequence) is a name like any other.
  std::string ok = kMinimal;
  ok.replace(0, 7, "name: \"\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x81\"\n");
  EXPECT_FALSE(errorOf(ok).has_value());
  // Overlong forms and surrogates are not UTF-8 either.
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    std::string y = kMinimal;
    y.replace(0, 7, std::string("name: \"x") + bad + "\"\n");
    expectError(y, "name", "name:", "not valid UTF-8");
  }
}

// render.width 16384 was accepted by the loader and refused by the renderer (at 8192) after the
// flight, as an internal error.
TEST(ScenarioLoaderHostile, FigureLargerThanTheRendererDrawsIsRefused) {
  expectError(kMinimal + "render: {width: 16384}\n", "render.width", "render:", "must be an integer in [16, 8192]");
  expectError(kMinimal + "render: {height: 8193}\n", "render.height", "render:", "[16, 8192]");
  EXPECT_FALSE(errorOf(kMinimal + "render: {width: 8192, height: 8192}\n").has_value());
}

// initial.speed == limits.vt_min was accepted where the documented range is open at vt_min.
TEST(ScenarioLoaderHostile, InitialSpeedAtVtMinIsRefused) {
  expectError(kMinimal + "limits: {vt_min: 0.2}\ninitial: {waypoints: [[2, 0, 1.5]], speed: 0.2}\n",
              "initial.speed", "initial", "must be in (0.2, ");
  EXPECT_FALSE(errorOf(kMinimal + "limits: {vt_min: 0.2}\ninitial: {waypoints: [[2, 0, 1.5]], speed: 0.21}\n")
                   .has_value());
}

// initial.time_limit allowed 1e5 s: a 27-hour OMPL search.
TEST(ScenarioLoaderHostile, AutoPathSearchTimeIsBounded) {
  expectError(kMinimal + "initial: {type: auto, time_limit: 301}\n", "initial.time_limit", "initial",
              "at most 300");
  EXPECT_FALSE(errorOf(kMinimal + "initial: {type: auto, time_limit: 300}\n").has_value());
}

// simulation.position_noise and render.snapshot_interval were documented but did nothing; they are
// gone, and a file that still sets them is told so instead of being silently ignored.
TEST(ScenarioLoaderHostile, SettingsThatDoNothingAreUnknownKeys) {
  expectError(kMinimal + "simulation: {position_noise: 0.05}\n", "simulation.position_noise", "simulation:",
              "unknown key 'position_noise'");
  expectError(kMinimal + "render: {snapshot_interval: 2}\n", "render.snapshot_interval", "render:",
              "unknown key 'snapshot_interval'");
  const std::string doc = [] {
    std::ifstream in(fs::path(VLEADER_SCENARIOS_DIR).parent_path() / "docs" / "scenario-format.md");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(doc.find("position_noise"), std::string::npos);
  EXPECT_EQ(doc.find("snapshot_interval"), std::string::npos);
}

// A waypoint at 1e9 m ended in std::bad_alloc with no key named (the horizon grew with it).
TEST(ScenarioLoaderHostile, WaypointFarBeyondAnyMapIsRefused) {
  expectError(kMinimal + "initial: {waypoints: [[1e9, 0, 1.5]]}\n", "initial.waypoints[0][0]", "initial",
              "within +-1e6 m");
}

}  // namespace
}  // namespace vleader

namespace vleader {
namespace {

// A name with a stray byte (0xFF) passed the loader, flew, and failed writing scene.json (JSON is
// UTF-8): the loader refuses it at its key. Multi-byte UTF-8 stays allowed.
TEST(ScenarioLoaderErrors, NamesMustBeUtf8) {
  const std::string bad_obstacle = kMinimal + "map:\n  obstacles:\n    - {name: s4_\xff" "_right, type: box, center: [3, 3, 1], size: [1, 1, 1]}\n";
  expectError(bad_obstacle, "map.obstacles[0].name", "s4_", "UTF-8");
  expectError("name: \"t\xff\"\n" + kMinimal.substr(kMinimal.find('\n') + 1), "name", "name:", "UTF-8");
  EXPECT_NO_THROW(loadScenarioFromString(
      kMinimal + "map:\n  obstacles:\n    - {name: \"Küche\", type: box, center: [3, 3, 1], size: [1, 1, 1]}\n",
      "test.yaml", "."));
}

}  // namespace
}  // namespace vleader
