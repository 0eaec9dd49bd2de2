// The statistics generator, argument parsing, text formats and Table 6 aggregation (thesis 6.6).

#include "vleader/scenarios/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "vleader/common/input_error.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

const std::string kScenario = std::string(VLEADER_SCENARIOS_DIR) + "/statistics.yaml";

std::vector<Eigen::Vector3d> corners(const Obstacle& o) { return o.vertices(); }

TEST(StatsSeed, DependsOnlyOnSeedAndRun) {
  EXPECT_EQ(statsRunSeed(1, 0), statsRunSeed(1, 0));
  EXPECT_NE(statsRunSeed(1, 0), statsRunSeed(1, 1));
  EXPECT_NE(statsRunSeed(1, 0), statsRunSeed(2, 0));
  std::set<std::uint64_t> seeds;
  for (int run = 0; run < 1000; ++run) seeds.insert(statsRunSeed(7, run));
  EXPECT_EQ(seeds.size(), 1000u);
}

class StatsGenerator : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario = loadScenario(kScenario);
    ASSERT_TRUE(scenario.statistics.has_value());
    problem = prepareStatistics(scenario);
  }
  Scenario scenario;
  StatsProblem problem;
};

TEST_F(StatsGenerator, SameSeedAndRunGiveSameBoxes) {
  const auto& spec = *scenario.statistics;
  for (int run = 0; run < 5; ++run) {
    const auto a = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(1, run));
    const auto b = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(1, run));
    ASSERT_TRUE(a.complete);
    ASSERT_EQ(a.boxes.size(), b.boxes.size());
    EXPECT_EQ(a.tries, b.tries);
    for (std::size_t i = 0; i < a.boxes.size(); ++i) EXPECT_EQ(corners(a.boxes[i]), corners(b.boxes[i]));
  }
}

TEST_F(StatsGenerator, DifferentRunsGiveDifferentBoxes) {
  const auto& spec = *scenario.statistics;
  const auto a = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(1, 0));
  const auto b = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(1, 1));
  ASSERT_TRUE(a.complete && b.complete);
  EXPECT_NE(corners(a.boxes[0]), corners(b.boxes[0]));
}

TEST_F(StatsGenerator, BoxesKeepTheInitialTrajectoryClearAndStayInRange) {
  const auto& spec = *scenario.statistics;
  const Pose start{scenario.start.position, scenario.start.yaw};
  for (int run = 0; run < 40; ++run) {
    const auto r = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(3, run));
    ASSERT_TRUE(r.complete) << "run " << run;
    ASSERT_EQ(static_cast<int>(r.boxes.size()), spec.obstacles_per_run);
    for (const auto& box : r.boxes) {
      const Aabb bb = bounds(box);
      const Eigen::Vector3d center = 0.5 * (bb.min + bb.max), size = bb.max - bb.min;
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(center[a], spec.region_min[a] - 1e-9);
        EXPECT_LE(center[a], spec.region_max[a] + 1e-9);
        EXPECT_GE(size[a], spec.size_min[a] - 1e-9);
        EXPECT_LE(size[a], spec.size_max[a] + 1e-9);
      }
    }
    const DistanceField field(r.boxes);
    // Checked independently of the generator's own samples, on a 1 cm resampling; the generator
    // samples every ~4 cm, so the clearance between its samples may dip by about 2 cm.
    const ClearanceReport c = checkClearance(start, problem.initial, problem.formation.migration, field,
                                             scenario.robot_radius, 0.01);
    EXPECT_GE(c.min_clearance, spec.min_clearance - 0.02) << "run " << run;
    EXPECT_GE(field.query(scenario.start.position, scenario.robot_radius).distance, spec.min_clearance);
    EXPECT_GE(field.query(scenario.goal, scenario.robot_radius).distance, spec.min_clearance);
  }
}

TEST_F(StatsGenerator, BoxesLieNearTheManeuversInFreeSpaceAtFlightLevel) {
  // The shipped course (thesis 6.6): boxes near the initial trajectory's corners, never inside
  // or touching a block, spanning the flight level.
  const auto& spec = *scenario.statistics;
  ASSERT_EQ(spec.near, std::vector<StatsNear>{StatsNear::Maneuvers});
  ASSERT_EQ(problem.maneuvers.size(), 2u);
  // The corners are the formation centre's waypoints (corners: maneuver).
  EXPECT_LT((problem.maneuvers[0] - scenario.initial.waypoints[0]).norm(), 1e-6);
  EXPECT_LT((problem.maneuvers[1] - scenario.initial.waypoints[1]).norm(), 1e-6);
  for (int run = 0; run < 40; ++run) {
    const auto r = randomObstacles(spec, problem, scenario.robot_radius, statsRunSeed(5, run));
    ASSERT_TRUE(r.complete) << "run " << run;
    for (const auto& box : r.boxes) {
      const Aabb bb = bounds(box);
      double near = 1e9;  // horizontal distance of the footprint to the nearest corner
      for (const auto& c : problem.maneuvers)
        near = std::min(near, (c.head<2>() - c.head<2>().cwiseMax(bb.min.head<2>()).cwiseMin(bb.max.head<2>()))
                                  .norm());
      EXPECT_LE(near, spec.near_max + 1e-9) << "run " << run;
      EXPECT_LE(bb.min.z(), scenario.start.position.z());
      EXPECT_GE(bb.max.z(), scenario.start.position.z());
      for (const auto& block : scenario.obstacles) {
        const Aabb o = bounds(block);
        const bool overlap = (bb.min.array() < o.max.array()).all() && (o.min.array() < bb.max.array()).all();
        EXPECT_FALSE(overlap) << "run " << run << ": a box inside " << block.name;
      }
    }
  }
}

TEST(StatsGeneratorNear, EachBoxGoesNearItsOwnReference) {
  // near: [straight_line, maneuvers] within 0.5-1 m: box 0 by the line start -> goal, box 1 by the
  // corner (10, 0), 7 m from the line, so each box can only be near its own reference.
  const Scenario s = loadScenarioFromString(
      "name: t\nstart: {position: [0, 0, 1.5]}\ngoal: {position: [10, 10, 1.5]}\n"
      "formation:\n  followers:\n    - {p: 0.3, q: 0.3}\n    - {p: 0.3, q: -0.3}\n    - {p: 0.8, q: 0.3}\n    - {p: 0.8, q: -0.3}\n"
      "initial: {type: waypoints, waypoints: [[10, 0, 1.5], [10, 10, 1.5]], corners: maneuver}\n"
      "statistics: {region: {min: [-2, -2, 1.5], max: [12, 12, 1.5]}, size: {min: [0.3, 0.3, 1], max: [0.5, 0.5, 1]},"
      " near: [straight_line, maneuvers], near_distance: {min: 0.5, max: 1.0}}\n",
      "test.yaml");
  const StatsProblem p = prepareStatistics(s);
  ASSERT_EQ(p.maneuvers.size(), 1u);
  for (int run = 0; run < 10; ++run) {
    const auto r = randomObstacles(*s.statistics, p, s.robot_radius, statsRunSeed(1, run));
    ASSERT_TRUE(r.complete);
    const Aabb b0 = bounds(r.boxes[0]), b1 = bounds(r.boxes[1]);
    const Eigen::Vector2d c0 = 0.5 * (b0.min + b0.max).head<2>(), c1 = 0.5 * (b1.min + b1.max).head<2>();
    // A centre is within 1 m + half the box's diagonal (≤ 0.36 m) of its reference.
    EXPECT_LT(std::abs(c0.x() - c0.y()) / std::sqrt(2.0), 1.0 + 0.36) << "run " << run;
    EXPECT_LT((c1 - p.maneuvers[0].head<2>()).norm(), 1.0 + 0.36) << "run " << run;
  }
}

TEST(StatsGeneratorNear, LoaderRejectsBadNearKeys) {
  const std::string head =
      "name: t\nstart: {position: [0, 0, 1.5]}\ngoal: {position: [5, 0, 1.5]}\n"
      "formation:\n  followers:\n    - {p: 0.3, q: 0.3}\n    - {p: 0.3, q: -0.3}\n    - {p: 0.8, q: 0.3}\n    - {p: 0.8, q: -0.3}\n"
      "statistics: {region: {min: [0, 0, 0], max: [5, 5, 3]}, ";
  auto message = [&](const std::string& tail) {
    try {
      loadScenarioFromString(head + tail + "}\n", "test.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("near: [corners]").find("statistics.near"), std::string::npos);
  EXPECT_NE(message("near_distance: {min: 1, max: 0.5}").find("statistics.near_distance.max"), std::string::npos);
  EXPECT_NE(message("near_distance: {min: -1}").find("statistics.near_distance.min"), std::string::npos);
  // A straight initial trajectory has no maneuver to be near.
  const Scenario s = loadScenarioFromString(head + "near: [maneuvers]}\n", "test.yaml");
  try {
    prepareStatistics(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no maneuver"), std::string::npos) << e.what();
  }
}

TEST(StatsGeneratorLimits, ReportsWhenBoxesCannotBePlaced) {
  StatisticsSpec spec;
  spec.region_min = Eigen::Vector3d(-1, -1, -1);
  spec.region_max = Eigen::Vector3d(1, 1, 1);
  spec.size_min = spec.size_max = Eigen::Vector3d::Constant(1.0);
  spec.min_clearance = 5.0;  // nowhere in the region is 5 m from the origin's point
  StatsProblem origin;
  origin.initial_path = {Eigen::Vector3d::Zero()};
  const auto r = randomObstacles(spec, origin, 0.1, 42, 100);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.tries, 100);
}

TEST(StatsWeightsArg, ParsesAndRejects) {
  EXPECT_EQ(parseWeights("0,25,1000"), (std::vector<double>{0, 25, 1000}));
  EXPECT_EQ(parseWeights(" 12.5 "), (std::vector<double>{12.5}));
  for (const char* bad : {"", ",", "1,,2", "1,", "-1", "nan", "inf", "x", "1,1"})
    EXPECT_THROW(parseWeights(bad), InputError) << bad;
}

TEST(StatsOptionsValidate, NamesTheBadOption) {
  StatsOptions o;
  EXPECT_EQ(o.validate(), "");
  o.runs = 0;
  EXPECT_NE(o.validate().find("--runs"), std::string::npos);
  o = StatsOptions{};
  o.jobs = 0;
  EXPECT_NE(o.validate().find("--jobs"), std::string::npos);
  o = StatsOptions{};
  o.weights.clear();
  EXPECT_NE(o.validate().find("--weights"), std::string::npos);
  o = StatsOptions{};
  o.shard = {4, 3};
  EXPECT_NE(o.validate().find("--shard"), std::string::npos);
}

StatsRunResult result(int run, double weight, int maneuvers, double tof, bool feasible = true) {
  StatsRunResult r;
  r.run = run;
  r.weight = weight;
  r.seed = statsRunSeed(1, run);
  r.status = "success";
  r.feasible = feasible;
  r.time_of_flight = tof;
  r.rotation_maneuvers = maneuvers;
  r.min_obstacle_distance = 1.0 + run;
  r.curvature = 0.5 * maneuvers;
  r.solve_ms = 12.345;
  return r;
}

TEST(StatsTable, CountsManeuversTwoOrMoreAndAveragesFeasibleRuns) {
  std::vector<StatsRunResult> rs = {result(0, 0, 2, 28), result(1, 0, 3, 30), result(2, 0, 1, 26),
                                    result(3, 0, 0, 100, false), result(0, 1000, 0, 31)};
  const auto t = statsTable(rs, {0, 1000, 50});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].runs, 4);
  EXPECT_EQ(t[0].maneuvers_2, 2);
  EXPECT_EQ(t[0].maneuvers_more, 1);
  EXPECT_EQ(t[0].maneuvers_1, 1);
  EXPECT_EQ(t[0].maneuvers_0, 1);
  EXPECT_EQ(t[0].feasible, 3);
  EXPECT_DOUBLE_EQ(t[0].avg_time_of_flight, 28.0);
  EXPECT_EQ(t[1].maneuvers_0, 1);
  EXPECT_EQ(t[2].runs, 0);
  EXPECT_TRUE(std::isnan(t[2].avg_curvature));
  const std::string md = statsTableMarkdown(t);
  EXPECT_NE(md.find("| 2 rotation maneuvers | 2 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(statsTableCsv(t).find("maneuvers_2,2,0,0\n"), std::string::npos);
}

TEST(StatsSort, ByRunThenWeight) {
  std::vector<StatsRunResult> rs = {result(1, 1000, 0, 1), result(0, 1000, 0, 1), result(1, 0, 0, 1),
                                    result(0, 0, 0, 1)};
  sortStatsResults(rs);
  EXPECT_EQ(rs[0].run, 0);
  EXPECT_EQ(rs[0].weight, 0);
  EXPECT_EQ(rs[1].weight, 1000);
  EXPECT_EQ(rs[2].run, 1);
  EXPECT_EQ(rs[2].weight, 0);
}

}  // namespace
}  // namespace vleader
