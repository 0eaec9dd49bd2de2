// The thesis scenarios flown through the real binary (issue 3 and 4): metrics a user relies on.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>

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

// The rotation maneuvers a flight logged in events.json: time, α and the migration circle's
// centre.
struct FlownManeuver {
  double t, alpha, x, y;
};
std::vector<FlownManeuver> flownManeuvers(const std::string& dir) {
  std::vector<FlownManeuver> out;
  const auto events = readJson(dir + "/events.json");
  for (const auto& e : events["events"])
    if (e["type"] == "rotation_maneuver")
      out.push_back({e["t"].get<double>(), e["alpha"].get<double>(), e["center"][0].get<double>(),
                     e["center"][1].get<double>()});
  return out;
}

// α_min of the rotation penalty (thesis 5.3): a maneuver on the penalty's plateau, not a
// heading correction.
constexpr double kAlphaMin = 0.7;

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

// `vleader plan` of the 6.1 course with the rotation weight `rotation` and `planner_keys` (YAML
// lines added under `planner:`); its metrics.json, or null after a reported failure.
nlohmann::json planRotationCourse(const fs::path& dir, const std::string& name, int rotation,
                                  const std::string& planner_keys = "") {
  std::string text = readText(scenario("rotation_maneuver"));
  const std::string planner = "\nplanner:\n", weights = "  weights: {";
  const size_t at = text.find(planner), w = text.find(weights);
  if (at == std::string::npos || w == std::string::npos) {
    ADD_FAILURE() << "rotation_maneuver.yaml has no planner.weights map";
    return nullptr;
  }
  text.insert(w + weights.size(), "rotation: " + std::to_string(rotation) + ", ");
  text.insert(at + planner.size(), planner_keys);
  const std::string file = (dir / (name + ".yaml")).string();
  std::ofstream(file) << text;
  const std::string out = (dir / ("out_" + name)).string();
  const int rc = runVleader("plan " + file + " -o " + out + " --no-figures");
  if (rc != 0) {
    ADD_FAILURE() << "vleader plan " << file << " exited " << rc;
    return nullptr;
  }
  return readJson(out + "/metrics.json");
}

// A global plan knows the whole map: the obstacle a flight of 6.2 discovers later is no reason to
// refuse the initial trajectory (built against the obstacles known at the start); the plan flies
// around it.
TEST(ScenarioPlan, ObstacleAvoidancePlansAroundTheObstacleAFlightDiscovers) {
  const std::string dir = outDir("plan_oa");
  std::string out;
  ASSERT_EQ(runVleader("plan " + scenario("obstacle_avoidance") + " -o " + dir + " --no-figures", &out), 0)
      << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_TRUE(m["feasible"].get<bool>());
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.15);  // safety distance of obstacle_avoidance.yaml
}

// `--solver` chooses the leader's backend over the scenario's planner.solver; anything else is bad
// input (exit 2).
TEST(ScenarioPlan, SolverOptionChoosesTheLeadersBackend) {
  const std::string dir = outDir("plan_solver");
  std::string out;
  const int rc = runVleader("plan " + scenario("rotation_maneuver") + " -o " + dir + " --no-figures --solver slsqp", &out);
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["message"].get<std::string>().rfind("slsqp:", 0), 0u) << m["message"];
  // SLSQP's result passes or fails the KKT check; either way the status says so honestly.
  const std::string solver_status = m["solver_status"];
  const bool converged = solver_status == "success" || solver_status == "acceptable";
  EXPECT_EQ(m["status"], converged ? "success" : "not_converged") << out;
  EXPECT_EQ(rc, converged ? 0 : 1) << out;
  EXPECT_EQ(runVleader("plan " + scenario("rotation_maneuver") + " -o " + dir + "_bad --solver newton", &out), 2);
}

// A plan the solver stopped short of a KKT point (here: a 5-iteration cap) is written, feasible or
// not, but is never `success`: status `not_converged` and exit 1.
TEST(ScenarioPlan, APlanStoppedShortIsNotASuccess) {
  const fs::path dir = fs::temp_directory_path() / ("vleader_it_short_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = readText(scenario("corridor"));
  const std::string key = "  max_iterations: 400";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "  max_iterations: 5");
  std::ofstream((dir / "short.yaml").string()) << text;
  std::string out;
  EXPECT_EQ(runVleader("plan " + (dir / "short.yaml").string() + " -o " + (dir / "out").string() + " --no-figures",
                       &out),
            1)
      << out;
  const auto m = readJson((dir / "out" / "metrics.json").string());
  EXPECT_EQ(m["solver_status"], "max_iterations");
  EXPECT_NE(m["status"], "success");
  EXPECT_NE(out.find("NOT_CONVERGED"), std::string::npos) << out;
  fs::remove_all(dir);
}

TEST(ScenarioPlan, RaisingTheRotationWeightReplacesManeuversByCurves) {
  // Thesis 5.3 / 6.6: on the 6.1 course, with α optimised, weight 0 keeps the initial trajectory's
  // two maneuvers and weight 1000 replaces them by curves.
  const fs::path dir = fs::temp_directory_path() / ("vleader_it_weights_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int maneuvers[2] = {0, 0};
  const int weights[2] = {0, 1000};
  for (int k = 0; k < 2; ++k) {
    const auto m = planRotationCourse(dir, "w" + std::to_string(weights[k]), weights[k]);
    ASSERT_FALSE(m.is_null());
    maneuvers[k] = m["rotation_maneuvers"].get<int>();
    EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
  }
  EXPECT_EQ(maneuvers[0], 2);
  EXPECT_LT(maneuvers[1], maneuvers[0]);
}

TEST(ScenarioPlan, TryArcForManeuverKeepsTheCheaperOfManeuverAndArc) {
  // The planner's option: at weight 0 the optimiser keeps the 6.1 course's two maneuvers; also trying
  // each as an arc finds the cheaper plan (no hover time), and the summary says so.
  const fs::path dir = fs::temp_directory_path() / ("vleader_it_arc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  nlohmann::json m[2];
  for (int k = 0; k < 2; ++k) {
    m[k] = planRotationCourse(dir, "arc" + std::to_string(k), 0,
        std::string("  try_arc_for_maneuver: ") + (k ? "true" : "false") + "\n");
    ASSERT_FALSE(m[k].is_null());
    EXPECT_TRUE(m[k]["feasible"].get<bool>());
    EXPECT_GE(m[k]["min_obstacle_distance"].get<double>(), 0.2);
  }
  EXPECT_EQ(m[0]["rotation_maneuvers"].get<int>(), 2);
  EXPECT_LT(m[1]["rotation_maneuvers"].get<int>(), 2);
  EXPECT_LT(m[1]["objective"]["total"].get<double>(), m[0]["objective"]["total"].get<double>());
  EXPECT_NE(m[1]["message"].get<std::string>().find("replaced by arcs"), std::string::npos)
      << m[1]["message"];
  fs::remove_all(dir);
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
  EXPECT_EQ(m["status"], "success");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  // Thesis 6.1 (figure 13): with α optimised, both sharp turns stay rotation maneuvers, one at
  // each corner of the Z ((8, 0) and (8, 8)), on the penalty's plateau.
  const auto flown = flownManeuvers(a);
  ASSERT_EQ(flown.size(), 2u);
  EXPECT_LT(std::hypot(flown[0].x - 8.0, flown[0].y - 0.0), 2.0);
  EXPECT_LT(std::hypot(flown[1].x - 8.0, flown[1].y - 8.0), 2.0);
  for (const auto& f : flown) EXPECT_GE(std::abs(f.alpha), kAlphaMin) << f.t;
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
      // The circle is the followers' actual one at the hover (thesis 5.2.2); the leader before the
      // migration is on their desired one, which the hover brings them within max_deviation/2 of.
      EXPECT_NEAR(r0, e["radius"].get<double>(), 0.25);
      EXPECT_NEAR(r1, e["radius"].get<double>(), 1e-6);
    }
  EXPECT_EQ(maneuvers, 2);
  ASSERT_EQ(runVleader("run " + scenario("rotation_maneuver") + " -o " + b + " --no-figures"), 0);
  EXPECT_EQ(readText(a + "/trajectory.csv"), readText(b + "/trajectory.csv"));
}

// Rows of one robot from objectives.csv: t and the deviation column (last).
std::vector<std::pair<double, double>> deviations(const std::string& dir, const std::string& robot) {
  std::ifstream in(dir + "/objectives.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<double, double>> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.size() >= 8 && f[1] == robot) out.emplace_back(std::stod(f[0]), std::stod(f[7]));
  }
  return out;
}

TEST(ScenarioFlight, ObstacleAvoidanceTurnsWithAManeuverDeformsInTheGapAndReplansOnDiscovery) {
  const std::string dir = outDir("run_oa");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("obstacle_avoidance") + " -o " + dir + " --no-figures", &out), 0)
      << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["status"], "success");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  // Thesis 6.2 (figure 17): the sharp turn at (8, 0) is a rotation maneuver; any other comes
  // after the discovery (the answer to the pillar), none before the corner.
  const auto flown = flownManeuvers(dir);
  ASSERT_GE(flown.size(), 1u);
  ASSERT_LE(flown.size(), 2u);
  // At the first corner: the migration circle's centre within the junction of the two legs, the
  // square the 4.8 m corridor makes round (8, 0).
  EXPECT_LE(std::abs(flown[0].x - 8.0), 2.4);
  EXPECT_LE(std::abs(flown[0].y), 2.4);
  for (const auto& f : flown) EXPECT_GE(std::abs(f.alpha), kAlphaMin) << f.t;
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.15);  // safety distance of obstacle_avoidance.yaml
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);
  // A discovery, then a re-plan at the same step.
  const auto events = readJson(dir + "/events.json");
  double discovered = -1, replanned = -1;
  for (const auto& e : events["events"]) {
    if (e["type"] == "discovery" && discovered < 0) discovered = e["t"].get<double>();
    if (e["type"] == "replan" && discovered >= 0 && replanned < 0) replanned = e["t"].get<double>();
  }
  ASSERT_GE(discovered, 0.0);
  if (flown.size() == 2) {
    EXPECT_GT(flown[1].t, discovered);
  }
  EXPECT_GE(replanned, discovered);
  EXPECT_LE(replanned, discovered + 0.5);
  // Some follower leaves its desired position by > 0.1 m while it is in the gap (walls at y = 4,
  // 1.2 m apart, narrower than the formation's 1.4 m with safety distance).
  double worst_in_gap = 0.0;
  for (int f = 1; f <= 4; ++f) {
    const auto track = leaderTrack(dir, "f" + std::to_string(f));
    const auto dev = deviations(dir, "f" + std::to_string(f));
    // trajectory rows are logged after each step: row k+1 is the position after the solve at t_k.
    for (size_t k = 0; k < dev.size() && k + 1 < track.size(); ++k)
      if (std::abs(track[k][1] - 4.0) < 0.5) worst_in_gap = std::max(worst_in_gap, dev[k].second);
  }
  EXPECT_GT(worst_in_gap, 0.1);
  // The reaction: the same flight without the discovered obstacle flies straight on near x = 8;
  // with it the leader passes the pillar's east face (x = 8.2) at its radius plus the safety
  // distance (0.35 m), at least 0.55 m off the plain path (0.61–0.98 m measured from starts moved
  // by 0 to 1 cm).
  std::ifstream in(scenario("obstacle_avoidance"));
  std::ostringstream without;
  for (std::string line; std::getline(in, line);)
    if (line.find("surprise") == std::string::npos) without << line << "\n";
  const std::string plain = outDir("run_oa_plain");
  std::ofstream(plain + ".yaml") << without.str();
  ASSERT_EQ(runVleader("run " + plain + ".yaml -o " + plain + " --no-figures", &out), 0) << out;
  const auto a = leaderTrack(dir, "leader"), b = leaderTrack(plain, "leader");
  double moved = 0.0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    moved = std::max(moved, std::hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]));
  EXPECT_GT(moved, 0.5);
}

TEST(ScenarioFlight, SlalomFliesAHighlyCurvedPathWithAManeuver) {
  const std::string dir = outDir("run_slalom");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("slalom") + " -o " + dir + " --no-figures", &out), 0) << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);
  // Thesis 6.4 combines the curved path with a maneuver. Ours is the initial trajectory's, kept by
  // the SQP after the last pillar (x > 8): a local minimum, not a demand of the course (a curve is
  // cheaper: SlalomsTurnAsACurveIsTheCheaperPlan). What is asserted is what a user sees: a real
  // maneuver (|α| ≥ α_min), never a heading correction at rest or in the weave.
  const auto flown = flownManeuvers(dir);
  ASSERT_GE(flown.size(), 1u);
  for (const auto& f : flown) {
    EXPECT_GT(f.x, 8.0) << f.t;
    EXPECT_GE(std::abs(f.alpha), kAlphaMin) << f.t;
  }
  // Thesis 6.4: highly curved. The net heading change start → goal is ~1.6 rad; weaving round the
  // three pillars adds more (2.31 rad measured), a straight-through path would add none.
  EXPECT_GT(m["curvature"].get<double>(), 2.0);
}

TEST(ScenarioFlight, SlalomsTurnAsACurveIsTheCheaperPlan) {
  // The maneuver the slalom's SQP keeps is a local minimum: with planner.try_arc_for_maneuver the
  // global plan re-solves it as an arc and keeps the arc, feasible and cheaper (3793.4 against
  // 4403.4, docs/thesis-experiments.md "Maneuvers and curves measured"; Ipopt from the shipped
  // guess ends on the same plan). If this fails because the arc no longer wins, the course has
  // become one where the maneuver is real: update that section and this test.
  const std::string kept = outDir("plan_slalom");
  std::string out;
  ASSERT_EQ(runVleader("plan " + scenario("slalom") + " -o " + kept + " --no-figures", &out), 0) << out;
  std::ifstream in(scenario("slalom"));
  std::ostringstream arcs;
  for (std::string line; std::getline(in, line);) {
    arcs << line << "\n";
    if (line == "planner:") arcs << "  try_arc_for_maneuver: true\n";
  }
  const std::string tried = outDir("plan_slalom_arc");
  std::ofstream(tried + ".yaml") << arcs.str();
  ASSERT_EQ(runVleader("plan " + tried + ".yaml -o " + tried + " --no-figures", &out), 0) << out;
  const auto a = readJson(kept + "/metrics.json"), b = readJson(tried + "/metrics.json");
  EXPECT_GE(a["rotation_maneuvers"].get<int>(), 1);
  EXPECT_EQ(b["rotation_maneuvers"].get<int>(), 0);
  EXPECT_TRUE(b["feasible"].get<bool>());
  EXPECT_GE(b["min_obstacle_distance"].get<double>(), 0.2);
  // 14 % cheaper measured; 5 % leaves room for round-off and solver changes while still saying
  // the curve wins by far more than a tie.
  EXPECT_LT(b["objective"]["total"].get<double>(), 0.95 * a["objective"]["total"].get<double>());
}

TEST(ScenarioFlight, LargeFormationKeepsOneOfTwoManeuversAndAllTenFollowersSeparated) {
  const std::string dir = outDir("run_large");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("large_formation") + " -o " + dir + " --no-figures", &out), 0)
      << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["status"], "success");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  // Thesis 6.5 (figure 23): of the initial trajectory's two maneuvers the one at the constrained
  // first turn (8, 0) is kept, the one at the open second turn (8, 8) becomes a curve.
  const auto flown = flownManeuvers(dir);
  ASSERT_EQ(flown.size(), 1u);
  EXPECT_LT(std::hypot(flown[0].x - 8.0, flown[0].y), 2.0);
  EXPECT_GE(std::abs(flown[0].alpha), kAlphaMin);
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.2);
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);  // over all 45 pairs of followers
  for (int f = 1; f <= 10; ++f) EXPECT_TRUE(fs::exists(dir + "/mrs/f" + std::to_string(f) + ".txt")) << f;
  // Two levels (table 5: r = −0.25 for f1, f4, f6, f8, f10 and +0.25 for the others): over the
  // flight the upper group flies 0.5 m above the lower one on average (followers may deviate
  // up to max_deviation, so single samples vary; 0.1 m tolerance).
  double upper = 0, lower = 0;
  int nu = 0, nl = 0;
  for (int f = 1; f <= 10; ++f) {
    const bool low = f == 1 || f == 4 || f == 6 || f == 8 || f == 10;
    for (const auto& p : leaderTrack(dir, "f" + std::to_string(f))) {
      (low ? lower : upper) += p[2];
      ++(low ? nl : nu);
    }
  }
  ASSERT_GT(nu, 0);
  ASSERT_GT(nl, 0);
  EXPECT_NEAR(upper / nu - lower / nl, 0.5, 0.1);
}

TEST(ScenarioFlight, OfficeFliesFromRoomToRoomOnTheImportedMap) {
  // Issue 6: the imported office (846 hulls), initial path by OMPL, start in the north-west room
  // and goal in the east wing, which meet only around the wall end at (3.27, 2.3).
  const std::string dir = outDir("run_office");
  std::string out;
  ASSERT_EQ(runVleader("run " + scenario("office") + " -o " + dir + " --no-figures", &out), 0) << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  EXPECT_GE(m["min_obstacle_distance"].get<double>(), 0.15);    // safety distance of office.yaml
  EXPECT_GE(m["min_inter_robot_distance"].get<double>(), 0.3);  // min separation
  // Every robot ends in the east wing (x > 3.27, y < 2.3) having started in the room.
  for (const std::string robot : {"leader", "f1", "f2", "f3", "f4"}) {
    const auto track = leaderTrack(dir, robot);
    ASSERT_FALSE(track.empty()) << robot;
    EXPECT_LT(track.front()[0], 3.27) << robot;
    EXPECT_GT(track.front()[1], 2.3) << robot;
    EXPECT_GT(track.back()[0], 3.27) << robot;
    EXPECT_LT(track.back()[1], 2.3) << robot;
  }
}

// Round pillars (cylinder obstacles, tests/data/scenarios/cylinder_pillars.yaml) flown end to end:
// validated, flown with clearance (the planners see the field's exact cylinder distance), written
// to scene.json as cylinders and drawn from it again by `vleader render`.
TEST(ScenarioFlight, CylinderPillarsAreFlownAroundAndOver) {
  const std::string file = std::string(VLEADER_TEST_DATA) + "/scenarios/cylinder_pillars.yaml";
  ASSERT_EQ(runVleader("validate " + file), 0);
  const std::string dir = outDir("run_cylinders");
  std::string out;
  ASSERT_EQ(runVleader("run " + file + " -o " + dir, &out), 0) << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["status"].get<std::string>(), "success");
  const double clearance = m["min_obstacle_distance"].get<double>();
  EXPECT_GE(clearance, 0.2);  // safety_distance
  // The followers' logged positions keep that clearance by the analytic cylinder distance too.
  const auto j = readJson(dir + "/scene.json");
  ASSERT_EQ(j["obstacles"].size(), 4u);
  for (const std::string robot : {"f1", "f2"})
    for (const auto& p : leaderTrack(dir, robot))
      for (const auto& o : j["obstacles"]) {
        ASSERT_EQ(o["type"].get<std::string>(), "cylinder");
        const double side =
            std::hypot(p[0] - o["center"][0].get<double>(), p[1] - o["center"][1].get<double>()) -
            o["radius"].get<double>();
        const double cap = std::abs(p[2] - o["center"][2].get<double>()) - o["length"].get<double>() / 2;
        const double d =
            side > 0 || cap > 0 ? std::hypot(std::max(side, 0.0), std::max(cap, 0.0)) : std::max(side, cap);
        EXPECT_GE(d - 0.15, clearance - 1e-9) << robot;  // robot_radius 0.15
      }
  // The leader flies over the drum (top at z = 1, axis at (9, -0.7)) on its way to the goal.
  EXPECT_LT(closestApproach(leaderTrack(dir), 9.0, -0.7), 0.4);
  EXPECT_FALSE(j["obstacles"][2]["discovered_at"].is_null());  // pillar_3, sensed within 2 m
  const std::string again = outDir("render_cylinders");
  fs::create_directories(again);
  for (const char* f : {"scene.json", "trajectory.csv", "metrics.json", "events.json"})
    fs::copy_file(dir + "/" + f, again + "/" + f);
  ASSERT_EQ(runVleader("render " + again, &out), 0) << out;
  EXPECT_TRUE(fs::exists(again + "/figures/flight_3d.png"));
  EXPECT_TRUE(fs::exists(again + "/figures/flight_top.png"));
}

// Outputs depend on the inputs only: the office (846 hulls from CGAL, whose vertex order once
// followed the heap layout) flown into a short and a long output path writes the same files.
TEST(ScenarioFlight, OutputsDoNotDependOnTheOutputPath) {
  const std::string a = outDir("o"), b = outDir("office_flown_into_a_much_longer_output_directory_name");
  ASSERT_EQ(runVleader("run " + scenario("office") + " -o " + a + " --no-figures"), 0);
  ASSERT_EQ(runVleader("run " + scenario("office") + " -o " + b + " --no-figures"), 0);
  for (const char* f : {"scene.json", "trajectory.csv", "events.json", "objectives.csv"})
    EXPECT_EQ(readText(a + "/" + f), readText(b + "/" + f)) << f;
}

TEST(ScenarioFlight, BadScenariosExitTwoWithAMessage) {
  const fs::path dir = fs::temp_directory_path() / ("vleader_it_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = readText(scenario("rotation_maneuver"));
  // Initial trajectory through a block: a waypoint inside block_a's footprint line.
  std::string bad = base;
  const std::string from = "waypoints: [[8, 0, 1.5], [8, 8, 1.5], [16, 8, 1.5]]";
  ASSERT_NE(bad.find(from), std::string::npos);
  bad.replace(bad.find(from), from.size(), "waypoints: [[1, 5, 1.5], [16, 8, 1.5]]");
  std::ofstream((dir / "collides.yaml").string()) << bad;
  std::string out;
  EXPECT_EQ(runVleader("run " + (dir / "collides.yaml").string() + " -o " + (dir / "out").string(), &out), 2);
  EXPECT_NE(out.find("initial"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  // Goal inside a block.
  std::string inside = base;
  const std::string goal = "goal: {position: [16, 8, 1.5], tolerance: 0.3}";
  ASSERT_NE(inside.find(goal), std::string::npos);
  inside.replace(inside.find(goal), goal.size(), "goal: {position: [14, 2, 1.5], tolerance: 0.3}");
  std::ofstream((dir / "goal_inside.yaml").string()) << inside;
  EXPECT_EQ(runVleader("run " + (dir / "goal_inside.yaml").string() + " -o " + (dir / "out2").string(), &out),
            2);
  EXPECT_NE(out.find("goal"), std::string::npos) << out;
}

// The behaviour a thesis figure stands for is the course's, not one trajectory's: the same
// maneuvers from starts moved east by 0.1 mm and 1 cm (scripts/perturbation-probe flies 1 mm too;
// docs/thesis-experiments.md, "How robust the behaviour is"). Before the courses had margins a
// tenth of a millimetre changed 6.1 and 6.4, and a change of round-off in the QP flipped 6.2, 6.5.
struct RobustCourse {
  const char* name;
  int maneuvers;
};

void PrintTo(const RobustCourse& c, std::ostream* os) { *os << c.name; }

class ThesisCourse : public ::testing::TestWithParam<std::tuple<RobustCourse, double>> {};

TEST_P(ThesisCourse, FliesTheSameManeuversFromAStartMovedAside) {
  const auto [course, shift] = GetParam();
  std::string text = readText(scenario(course.name));
  const std::string start = "start: {position: [0, ";
  ASSERT_NE(text.find(start), std::string::npos) << course.name << " starts elsewhere";
  std::ostringstream moved;
  moved.precision(17);
  moved << "start: {position: [" << shift << ", ";
  text.replace(text.find(start), start.size(), moved.str());
  const std::string dir = outDir(std::string("robust_") + course.name + (shift < 1e-3 ? "_a" : "_b"));
  const std::string file = dir + ".yaml";
  std::ofstream(file) << text;
  std::string out;
  const int rc = runVleader("run " + file + " -o " + dir + " --no-figures", &out);
  ASSERT_EQ(rc, 0) << out;
  const auto m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["status"], "success");
  const auto flown = flownManeuvers(dir);
  EXPECT_EQ(static_cast<int>(flown.size()), course.maneuvers) << course.name << " from x = " << shift;
  for (const auto& f : flown) EXPECT_GE(std::abs(f.alpha), kAlphaMin) << f.t;
}

INSTANTIATE_TEST_SUITE_P(
    Starts, ThesisCourse,
    ::testing::Combine(::testing::Values(RobustCourse{"rotation_maneuver", 2}, RobustCourse{"obstacle_avoidance", 1},
                                         RobustCourse{"corridor", 0}, RobustCourse{"slalom", 1},
                                         RobustCourse{"large_formation", 1}),
                       ::testing::Values(1e-4, 1e-2)),
    [](const auto& test) {
      return std::string(std::get<0>(test.param).name) + (std::get<1>(test.param) < 1e-3 ? "_0_1mm" : "_1cm");
    });

}  // namespace
