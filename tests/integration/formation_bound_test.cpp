// The formation's outcome as the outputs state it (docs/outputs.md): every shipped flight keeps
// each follower within the formation break distance and logs every excursion beyond the deviation
// bound; a follower whose place is blocked ends the flight as formation_broken with exit code 1.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vleader_bound_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// `vleader run SCENARIO -o DIR --no-figures`; its exit code.
int flyScenario(const std::string& scenario, const fs::path& out) {
  const std::string cmd = std::string(VLEADER_BINARY) + " run " + scenario + " -o " + out.string() +
                          " --no-figures > " + (out.string() + ".log") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

nlohmann::json loadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

struct DeviationRow {
  double t;
  std::string robot;
  double deviation;
};

// objectives.csv: t, robot and the deviation column (the last).
std::vector<DeviationRow> deviationRows(const fs::path& dir) {
  std::ifstream in(dir / "objectives.csv");
  std::string line;
  std::getline(in, line);
  std::vector<DeviationRow> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    // The leader's rows (its objective at each re-plan) have no deviation.
    if (cells.size() == 8 && cells[1] != "leader") out.push_back({std::stod(cells[0]), cells[1], std::stod(cells[7])});
  }
  return out;
}

// True when some deviation event of `robot` covers time t (its start ≤ t ≤ start + duration).
bool coveredByEvent(const nlohmann::json& events, const std::string& robot, double t) {
  for (const auto& e : events)
    if (e["type"] == "deviation" && e["robot"] == robot && e["t"].get<double>() <= t + 1e-9 &&
        t <= e["t"].get<double>() + e["duration"].get<double>() + 1e-9)
      return true;
  return false;
}

class ShippedFlight : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedFlight, KeepsEveryFollowerWithinTheFormationBound) {
  const fs::path dir = scratch(GetParam());
  const std::string file = std::string(VLEADER_SCENARIOS_DIR) + "/" + GetParam() + ".yaml";
  ASSERT_EQ(flyScenario(file, dir / "out"), 0) << GetParam();
  const fs::path out = dir / "out";
  const auto m = loadJson(out / "metrics.json");
  EXPECT_EQ(m["status"], "success");
  EXPECT_EQ(m["follower_solver_failures"].get<int>(), 0);
  EXPECT_LE(m["final_leader_goal_distance"].get<double>(), loadJson(out / "scene.json")["goal_tolerance"]);
  const double bound = m["deviation_bound"].get<double>();
  const double break_distance = m["formation_break_distance"].get<double>();
  // The per-follower maxima are over every step (the rows of objectives.csv and the final state).
  std::map<std::string, double> worst;
  const auto events = loadJson(out / "events.json")["events"];
  for (const auto& r : deviationRows(out)) {
    worst[r.robot] = std::max(worst[r.robot], r.deviation);
    if (r.deviation > bound) {
      EXPECT_TRUE(coveredByEvent(events, r.robot, r.t)) << r.robot << " at " << r.t;
    }
  }
  ASSERT_EQ(worst.size(), m["max_deviation"].size());
  for (const auto& [robot, dev] : worst) {
    const double reported = m["max_deviation"][robot].get<double>();
    // objectives.csv prints 6 decimals; the metric may also include the final state.
    EXPECT_GE(reported, dev - 1e-6) << robot;
    EXPECT_LE(reported, break_distance) << robot;
  }
  for (const auto& e : events) {
    if (e["type"] == "deviation") {
      EXPECT_GT(e["distance"].get<double>(), e["bound"].get<double>());
    }
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Formation, ShippedFlight,
                         ::testing::Values("rotation_maneuver", "obstacle_avoidance", "corridor", "slalom",
                                           "large_formation", "office"));

// A straight flight along a channel; the follower's place (q = 1.5 m to the left) runs through a
// 5 m block beside the channel, so it cannot stay within the break distance of it for long (the
// leader ignores its followers here: no obstacle term or formation rows for them).
const char* kBlockedPlace = R"(name: blocked_place
description: "a follower whose place runs through a block"
map:
  obstacles:
    - {name: block, type: box, center: [5.5, 1.75, 1.5], size: [5.0, 2.6, 3.0]}
    - {name: right_wall, type: box, center: [5.0, -0.55, 1.5], size: [14.0, 0.2, 3.0]}
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [10, 0, 1.5], tolerance: 0.3}
formation:
  followers:
    - {p: 0.5, q: 1.5, r: 0}
planner: {include_followers: false, formation_rows: false}
simulation: {max_time: 40}
)";

// Flies `yaml` (written to DIR/NAME.yaml, outputs in DIR/out) and checks the common outcome of a
// broken formation: exit code 1, status formation_broken, the goal not reached.
fs::path flyBrokenFormation(const std::string& name, const std::string& yaml) {
  const fs::path dir = scratch(name);
  std::ofstream(dir / (name + ".yaml")) << yaml;
  EXPECT_EQ(flyScenario((dir / (name + ".yaml")).string(), dir / "out"), 1);
  const auto m = loadJson(dir / "out" / "metrics.json");
  EXPECT_EQ(m["status"], "formation_broken");
  EXPECT_FALSE(m["reached_goal"].get<bool>());
  return dir;
}

TEST(FormationBroken, AFollowerWhosePlaceIsBlockedBreaksTheFormation) {
  const fs::path dir = flyBrokenFormation("blocked", kBlockedPlace);
  const auto m = loadJson(dir / "out" / "metrics.json");
  EXPECT_GT(m["max_deviation"]["f1"].get<double>(), m["formation_break_distance"].get<double>());
  EXPECT_NE(m["status_message"].get<std::string>().find("f1"), std::string::npos);
  const auto events = loadJson(dir / "out" / "events.json")["events"];
  int broken = 0, deviations = 0;
  for (const auto& e : events) {
    if (e["type"] == "deviation") ++deviations;
    if (e["type"] != "formation_broken") continue;
    ++broken;
    EXPECT_EQ(e["robot"], "f1");
    EXPECT_GT(e["distance"].get<double>(), e["bound"].get<double>());
    EXPECT_GE(e["duration"].get<double>(), m["formation_break_time"].get<double>() - 1e-9);
    // The flight ends at the break: it is the last event, at the flight's end.
    EXPECT_DOUBLE_EQ(e["t"].get<double>(), m["time_of_flight"].get<double>());
  }
  EXPECT_EQ(broken, 1);
  EXPECT_GE(deviations, 1);  // the soft bound's violation before the break was logged
  fs::remove_all(dir);
}

// The leader reaches the goal, but the follower's place there (q = 3 m to the left) lies inside a
// block: it cannot settle in place, which is not the formation reaching the goal. The break
// distance is set beyond the 1.35 m it stays away, so only the settle time ends the flight. The
// block is found half a second into the flight: known from the start, `run` would refuse the
// scenario before planning (the place at the goal is a planning rule, docs/scenario-format.md).
const char* kPlaceInsideAtTheGoal = R"(name: place_inside_at_the_goal
description: "the follower's place at the goal lies inside a block"
map:
  obstacles:
    - {name: block, type: box, center: [6.25, 3.25, 1.5], size: [3.5, 2.5, 3.0], discovered_at: 0.5}
start: {position: [0, 0, 1.5], yaw: 0}
goal: {position: [6, 0, 1.5], tolerance: 0.3}
formation: {followers: [{p: 0.5, q: 3.0}]}
planner: {include_followers: false, formation_rows: false}
simulation: {max_time: 40, goal_settle_time: 2, formation_break_distance: 3.0}
)";

TEST(FormationBroken, TheSettleTimeoutAtTheGoalIsNotReachingIt) {
  const fs::path dir = flyBrokenFormation("settle", kPlaceInsideAtTheGoal);
  const auto m = loadJson(dir / "out" / "metrics.json");
  // The leader is at the goal; the formation is not (its follower > the deviation bound off its place).
  EXPECT_LE(m["final_leader_goal_distance"].get<double>(), 0.3);
  EXPECT_GT(m["final_formation_goal_distance"].get<double>(), m["deviation_bound"].get<double>());
  EXPECT_NE(m["status_message"].get<std::string>().find("not in place"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
