// The thesis scenarios flown through the real binary (issue 3 and 4): metrics a user relies on.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

int runVleader(const std::string& args, std::string* output = nullptr) {
  const std::string log =
      (fs::temp_directory_path() / ("vleader_it_" + std::to_string(::getpid()) + ".log")).string();
  const int rc = std::system((std::string(VLEADER_BINARY) + " " + args + " > " + log + " 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *output = ss.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string scenario(const std::string& name) {
  return std::string(VLEADER_SCENARIOS_DIR) + "/" + name + ".yaml";
}

std::string outDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vleader_it_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Leader positions from trajectory.csv.
std::vector<std::array<double, 3>> leaderTrack(const std::string& dir, const std::string& robot = "leader") {
  std::ifstream in(dir + "/trajectory.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::array<double, 3>> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, r, x, y, z;
    std::getline(ss, t, ',');
    std::getline(ss, r, ',');
    std::getline(ss, x, ',');
    std::getline(ss, y, ',');
    std::getline(ss, z, ',');
    if (r == robot) out.push_back({std::stod(x), std::stod(y), std::stod(z)});
  }
  return out;
}

double closestApproach(const std::vector<std::array<double, 3>>& track, double x, double y) {
  double best = 1e300;
  for (const auto& p : track) best = std::min(best, std::hypot(p[0] - x, p[1] - y));
  return best;
}

TEST(ScenarioPlan, CorridorPlanIsFeasibleAndReachesTheGoal) {
  const std::string dir = outDir("plan_corridor");
  ASSERT_EQ(runVleader("plan " + scenario("corridor") + " -o " + dir + " --no-figures"), 0);
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["status"], "success");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  // Measured on a resampling at most 10 cm apart, 10× finer than the planner's samples.
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
  EXPECT_LE(m["time_of_flight"].get<double>(), m["initial"]["time_of_flight"].get<double>());
}

TEST(ScenarioPlan, RotationManeuverPlanKeepsItsManeuvers) {
  const std::string dir = outDir("plan_rot");
  ASSERT_EQ(runVleader("plan " + scenario("rotation_maneuver") + " -o " + dir + " --no-figures"), 0);
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["rotation_maneuvers"].get<int>(), 2);
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
}

TEST(ScenarioFlight, CorridorFlightFliesTheThreeTurnsSafely) {
  const std::string dir = outDir("run_corridor");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("corridor") + " -o " + dir + " --no-figures", &out), 0) << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);     // safety distance of corridor.yaml
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);  // min separation
  // The three turns: the leader passes each leg of the corridor (centreline corners (6,0), (6,6),
  // (12,6); half-width 1.3 m).
  const auto track = leaderTrack(dir);
  EXPECT_LT(closestApproach(track, 6.0, 3.0), 1.0);
  EXPECT_LT(closestApproach(track, 9.0, 6.0), 1.0);
  EXPECT_LT(closestApproach(track, 12.0, 2.5), 1.0);
  for (const char* f :
       {"trajectory.csv", "scene.json", "events.json", "objectives.csv", "mrs/leader.txt", "mrs/f4.txt"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
}

TEST(ScenarioFlight, RotationManeuverHoversThenMigratesAndIsDeterministic) {
  const std::string a = outDir("run_rot_a"), b = outDir("run_rot_b");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("rotation_maneuver") + " -o " + a + " --no-figures", &out), 0)
      << out;
  const auto m = readJson(a + "/metrics.json");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  EXPECT_GE(m["rotation_maneuvers"].get<int>(), 1);
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);
  int maneuvers = 0;
  const auto events = readJson(a + "/events.json");  // keep it alive: the loop iterates a member
  for (const auto& e : events["events"])
    if (e["type"] == "rotation_maneuver") {
      ++maneuvers;
      EXPECT_GT(e["hover_time"].get<double>(), 0.0) << "thesis 5.2.1: hover before the migration";
      const auto c = e["center"], before = e["leader_before"], after = e["leader_after"];
      const double r0 = std::hypot(before[0].get<double>() - c[0].get<double>(),
                                   before[1].get<double>() - c[1].get<double>());
      const double r1 = std::hypot(after[0].get<double>() - c[0].get<double>(),
                                   after[1].get<double>() - c[1].get<double>());
      EXPECT_NEAR(r0, e["radius"].get<double>(), 1e-6);
      EXPECT_NEAR(r1, e["radius"].get<double>(), 1e-6);
    }
  EXPECT_GE(maneuvers, 1);
  ASSERT_EQ(runVleader("run " + scenario("rotation_maneuver") + " -o " + b + " --no-figures"), 0);
  EXPECT_EQ(readText(a + "/trajectory.csv"), readText(b + "/trajectory.csv"));
}

TEST(ScenarioFlight, BadScenariosExitTwoWithAMessage) {
  const fs::path dir = fs::temp_directory_path() / ("vleader_it_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = readText(scenario("rotation_maneuver"));
  // Initial trajectory through a block: a waypoint inside block_a's footprint line.
  std::string bad = base;
  const std::string from = "waypoints: [[4, 0, 1.5], [4, 4, 1.5], [8, 4, 1.5]]";
  ASSERT_NE(bad.find(from), std::string::npos);
  bad.replace(bad.find(from), from.size(), "waypoints: [[1, 3, 1.5], [8, 4, 1.5]]");
  std::ofstream((dir / "collides.yaml").string()) << bad;
  std::string out;
  EXPECT_EQ(runVleader("run " + (dir / "collides.yaml").string() + " -o " + (dir / "out").string(), &out), 2);
  EXPECT_NE(out.find("initial"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  // Goal inside a block.
  std::string inside = base;
  const std::string goal = "goal: {position: [8, 4, 1.5], tolerance: 0.3}";
  ASSERT_NE(inside.find(goal), std::string::npos);
  inside.replace(inside.find(goal), goal.size(), "goal: {position: [7, 0.5, 1.5], tolerance: 0.3}");
  std::ofstream((dir / "goal_inside.yaml").string()) << inside;
  EXPECT_EQ(runVleader("run " + (dir / "goal_inside.yaml").string() + " -o " + (dir / "out2").string(), &out),
            2);
  EXPECT_NE(out.find("goal"), std::string::npos) << out;
}

}  // namespace
