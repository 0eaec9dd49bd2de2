// Every result file: written then read gives the rows written (values chosen exact at the files'
// precision), and a hand-written file reads as its text says.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "vleader/results/events_file.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/mrs_trajectory_file.hpp"
#include "vleader/results/objectives_file.hpp"
#include "vleader/results/provenance.hpp"
#include "vleader/results/robot_name.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"
#include "results_dir.hpp"

using namespace vleader;

namespace {

using RoundTrip = ResultsDir;

Provenance provenance() {
  Provenance p;
  p.vleader_version = "9.8.7";
  p.scenario_sha256 = std::string(64, 'a');
  p.seed = 42;
  p.leader_solver = "sqp";
  p.follower_solver = "slsqp";
  return p;
}

TrajectoryRow row(double t, const std::string& robot, double x) {
  TrajectoryRow r;
  r.t = t;
  r.robot = robot;
  r.position = {x, -0.5, 1.25};
  r.yaw = 1.5;
  r.vt = 0.75;
  r.vn = -0.125;
  r.omega = 0.0625;
  return r;
}

Event event(EventType type, double t) {
  Event e;
  e.type = type;
  e.t = t;
  return e;
}

PlanOutcome outcome(double tof, std::optional<double> dmin) {
  PlanOutcome o;
  o.reached_goal = true;
  o.time_of_flight = tof;
  o.min_obstacle_distance = dmin;
  o.rotation_maneuvers = 2;
  o.curvature = 0.25;
  o.feasible = true;
  o.elements = 20;
  o.objective = {10.5, 1, 2, 3, 4, 0.5, 0.125};
  return o;
}

}  // namespace

TEST_F(RoundTrip, Trajectory) {
  const std::vector<TrajectoryRow> rows = {row(0, "leader", 1), row(0, "f1", 0.5), row(0.1, "leader", 2)};
  writeTrajectoryCsv(path("trajectory.csv"), rows);
  EXPECT_EQ(readTrajectoryCsv(path("trajectory.csv")), rows);
  // Columns by name, in any order, spaces and signs as people write them.
  write("hand.csv", "robot,t,x,y,z,yaw,vt,vn,omega,extra\n f2 , 0.5,+1,2,3,0.1,1,0,0,x\n\n");
  const auto hand = readTrajectoryCsv(path("hand.csv"));
  ASSERT_EQ(hand.size(), 1u);
  EXPECT_EQ(hand[0].robot, "f2");
  EXPECT_EQ(hand[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(hand[0].yaw, 0.1);
}

TEST_F(RoundTrip, MrsTrajectory) {
  // Rows every 0.1 s resampled every 0.2 s: the points of t = 0, 0.2.
  const std::vector<TrajectoryRow> rows = {row(0, "f1", 0), row(0.1, "f1", 0.5), row(0.2, "f1", 1),
                                           row(0, "leader", 9)};
  writeMrsTrajectory(path("mrs/f1.txt"), rows, "f1");
  const auto pts = readMrsTrajectory(path("mrs/f1.txt"));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].position, Eigen::Vector3d(1, -0.5, 1.25));
  EXPECT_EQ(pts[1].heading, 1.5);
  EXPECT_EQ(readText("mrs/f1.txt"), "0.0000,-0.5000,1.2500,1.5000\n1.0000,-0.5000,1.2500,1.5000\n");
  writeMrsTrajectory(path("mrs/none.txt"), rows, "f7");
  EXPECT_TRUE(readMrsTrajectory(path("mrs/none.txt")).empty());
}

TEST_F(RoundTrip, SceneCylinder) {
  SceneFile s;
  s.obstacles.push_back(makeCylinder("post", {1, 2, 1.5}, 0.25, 3.0));
  writeSceneJson(path("scene.json"), s, provenance());
  const SceneFile r = readSceneJson(path("scene.json"));
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0].shape, ObstacleShape::Cylinder);
  EXPECT_EQ(r.obstacles[0].center, s.obstacles[0].center);
  EXPECT_EQ(r.obstacles[0].radius, 0.25);
  EXPECT_EQ(r.obstacles[0].length, 3.0);
}

// The flight volume: bounded sides as numbers, unbounded ones (infinite) as null and back; a
// scene without one has none.
TEST_F(RoundTrip, SceneFlightVolume) {
  const double inf = std::numeric_limits<double>::infinity();
  SceneFile s;
  s.flight_volume = SceneVolume{Eigen::Vector3d(-inf, -2.5, 0.0), Eigen::Vector3d(inf, 3.0, 2.4)};
  writeSceneJson(path("scene.json"), s, provenance());
  EXPECT_NE(readText("scene.json").find("null"), std::string::npos);
  const SceneFile r = readSceneJson(path("scene.json"));
  ASSERT_TRUE(r.flight_volume);
  EXPECT_EQ(r.flight_volume->min, s.flight_volume->min);
  EXPECT_EQ(r.flight_volume->max, s.flight_volume->max);
  writeSceneJson(path("scene.json"), SceneFile{}, provenance());
  EXPECT_FALSE(readSceneJson(path("scene.json")).flight_volume);
}

TEST_F(RoundTrip, Scene) {
  SceneFile s;
  s.scenario = "demo";
  s.obstacles.push_back(makeSphere("ball", {1, 2, 3}, 0.5));
  s.obstacles.push_back(makeConvex("tet", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  s.obstacles.back().discovered_at = 4.5;
  s.robot_radius = 0.15;
  s.safety_distance = 0.2;
  s.min_separation = 0.3;
  s.start = Eigen::Vector3d(0, 0, 1.5);
  s.goal = Eigen::Vector3d(8, 8, 1.5);
  s.goal_tolerance = 0.25;
  writeSceneJson(path("scene.json"), s, provenance());
  const SceneFile r = readSceneJson(path("scene.json"));
  EXPECT_EQ(r.scenario, s.scenario);
  ASSERT_EQ(r.obstacles.size(), 2u);
  EXPECT_EQ(r.obstacles[0].shape, ObstacleShape::Sphere);
  EXPECT_EQ(r.obstacles[0].center, s.obstacles[0].center);
  EXPECT_EQ(r.obstacles[0].radius, 0.5);
  EXPECT_FALSE(r.obstacles[0].discovered_at);
  EXPECT_EQ(r.obstacles[1].name, "tet");
  EXPECT_EQ(r.obstacles[1].points, s.obstacles[1].vertices());
  EXPECT_EQ(r.obstacles[1].discovered_at, 4.5);
  EXPECT_EQ(r.robot_radius, 0.15);
  EXPECT_EQ(r.safety_distance, 0.2);
  EXPECT_EQ(r.min_separation, 0.3);
  EXPECT_EQ(r.start, s.start);
  EXPECT_EQ(r.goal, s.goal);
  EXPECT_EQ(r.goal_tolerance, s.goal_tolerance);
}

TEST(SceneAsFlown, DiscoveryTimesAsTheFileRecordsThem) {
  std::vector<Obstacle> obs = {makeSphere("known", {0, 0, 0}, 1), makeSphere("found", {0, 0, 0}, 1),
                               makeSphere("never", {0, 0, 0}, 1)};
  obs[1].discovered_within = 2.0;
  obs[2].discovered_at = 50.0;
  const auto flown = obstaclesAsFlown(obs, {0.0, 3.5, INFINITY});
  EXPECT_FALSE(flown[0].discovered_at);
  EXPECT_EQ(flown[1].discovered_at, 3.5);
  EXPECT_FALSE(flown[1].discovered_within);
  EXPECT_FALSE(flown[2].discovered_at);
  // A plan passes no times: every obstacle a flight would discover is known at 0.
  EXPECT_EQ(obstaclesAsFlown(obs, {})[1].discovered_at, 0.0);
}

TEST_F(RoundTrip, Events) {
  Event m = event(EventType::RotationManeuver, 3);
  m.alpha = 1.5;
  m.center = {1, 2, 3};
  m.radius = 0.625;
  m.leader_before = {1.5, 2, 3};
  m.leader_after = {1, 2.5, 3};
  m.hover_time = 2.25;
  m.message = "hover did not settle within max_hover_time";
  Event d = event(EventType::Discovery, 4);
  d.obstacle = "pillar";
  d.message = "obstacle 'pillar' discovered";
  Event dev = event(EventType::Deviation, 5);
  dev.robot = "f2";
  dev.distance = 0.75;
  dev.bound = 0.5;
  dev.duration = 1.5;
  Event brk = dev;
  brk.type = EventType::FormationBroken;
  Event f = event(EventType::Fallback, 6);
  f.robot = "f1";
  const std::vector<Event> events = {m, d, dev, brk, event(EventType::Replan, 5.5), f,
                                     event(EventType::SolverFailure, 7)};
  writeEventsJson(path("events.json"), events, provenance());
  EXPECT_EQ(readEventsJson(path("events.json")), events);
  for (const Event& e : events) EXPECT_EQ(eventTypeFromName(toString(e.type)), e.type);
  EXPECT_FALSE(eventTypeFromName("landing"));
}

TEST_F(RoundTrip, EventsJsonSpelling) {
  Event d = event(EventType::Discovery, 4);
  d.obstacle = "pillar";
  Event f = event(EventType::SolverFailure, 6);
  f.robot = "f3";
  writeEventsJson(path("events.json"), {d, f}, provenance());
  // Only the fields of its type, sorted keys, two-space indentation (docs/outputs.md).
  EXPECT_EQ(readText("events.json"),
            "{\n  \"events\": [\n    {\n      \"obstacle\": \"pillar\",\n      \"t\": 4.0,\n      \"type\": "
            "\"discovery\"\n    },\n    {\n      \"robot\": \"f3\",\n      \"t\": 6.0,\n      \"type\": "
            "\"solver_failure\"\n    }\n  ],\n  \"format_version\": 1,\n  \"provenance\": {\n    "
            "\"scenario_sha256\": \"" + std::string(64, 'a') + "\",\n    \"seed\": 42,\n    \"solvers\": {\n      "
            "\"follower\": \"slsqp\",\n      \"leader\": \"sqp\"\n    },\n    \"vleader_version\": \"9.8.7\"\n  }\n}\n");
}

TEST_F(RoundTrip, Objectives) {
  const std::vector<ObjectiveRow> rows = {{0.5, "leader", 10.5, 1.25, 0, 2, 0, 0},
                                          {0.5, "f1", 3, 0.5, 1.5, 0.25, 0.75, 0.125}};
  writeObjectivesCsv(path("objectives.csv"), rows);
  EXPECT_EQ(readObjectivesCsv(path("objectives.csv")), rows);
}

TEST_F(RoundTrip, FlightMetrics) {
  FlightMetrics m;
  m.status = "formation_broken";
  m.status_message = "f2 farther than 1.00 m";
  m.time_of_flight = 12.5;
  m.steps = 50;
  m.min_obstacle_distance = 0.5;
  m.min_leader_obstacle_distance = 0.75;
  m.min_inter_robot_distance = 1e300;
  m.max_deviation = {0.25, 1.5};
  m.max_formation_deviation = 1.5;
  m.deviation_bound = 0.5;
  m.formation_break_distance = 1;
  m.formation_break_time = 3;
  m.rotation_maneuvers = 1;
  m.curvature = 0.5;
  m.leader_solve_ms = SolveTimes::of({3, 1, 2});
  m.leader_solves = 3;
  m.follower_fallbacks = 2;
  m.safety_distance = 0.2;
  m.min_separation = 0.3;
  writeMetricsJson(path("metrics.json"), m, provenance());
  const MetricsFile f = readMetricsJson(path("metrics.json"));
  ASSERT_TRUE(f.flight);
  EXPECT_FALSE(f.plan);
  EXPECT_EQ(*f.flight, m);
  EXPECT_EQ(f.timeOfFlight(), 12.5);
  EXPECT_EQ(f.flight->leader_solve_ms, (SolveTimes{2, 3, 3}));
  // The counts stay integers in the file, the distances numbers.
  EXPECT_NE(readText("metrics.json").find("\"steps\": 50,"), std::string::npos);
  EXPECT_NE(readText("metrics.json").find("\"formation_break_time\": 3.0,"), std::string::npos);
}

TEST_F(RoundTrip, PlanMetrics) {
  PlanMetrics m;
  m.plan = outcome(25.5, 0.75);
  m.initial = outcome(30, std::nullopt);
  m.status = "not_converged";
  m.solver_status = "max_iterations";
  m.iterations = 200;
  m.message = "iteration cap";
  m.leader_solve_ms = SolveTimes::of({42.5});
  writeMetricsJson(path("metrics.json"), m, provenance());
  const MetricsFile f = readMetricsJson(path("metrics.json"));
  ASSERT_TRUE(f.plan);
  EXPECT_EQ(*f.plan, m);
  EXPECT_EQ(f.minObstacleDistance(), 0.75);
  EXPECT_NE(readText("metrics.json").find("\"follower_solve_ms\": null"), std::string::npos);
}

// Every JSON writer records the provenance as given, and its format version; an empty version
// is the running program's.
TEST_F(RoundTrip, ProvenanceOfEveryJsonFile) {
  writeSceneJson(path("scene.json"), SceneFile{}, provenance());
  writeEventsJson(path("events.json"), {}, provenance());
  writeMetricsJson(path("metrics.json"), FlightMetrics{}, provenance());
  writeMetricsJson(path("plan.json"), PlanMetrics{}, provenance());
  for (const char* f : {"scene.json", "events.json", "metrics.json", "plan.json"}) {
    EXPECT_EQ(readProvenance(path(f)), provenance()) << f;
    EXPECT_NE(readText(f).find("\"format_version\": 1,"), std::string::npos) << f;
  }
  Provenance p = provenance();
  p.vleader_version.clear();
  writeEventsJson(path("events.json"), {}, p);
  EXPECT_FALSE(readProvenance(path("events.json")).vleader_version.empty());
}

// A file of a newer format is refused, naming the file and the key; one without the key (written
// before it existed) is read.
TEST_F(RoundTrip, NewerFormatVersionIsRefused) {
  const std::string f = path("metrics.json");
  writeMetricsJson(f, FlightMetrics{}, provenance());
  std::string text = readText(f);
  text.replace(text.find("\"format_version\": 1"), 19, "\"format_version\": 2");
  std::ofstream(f) << text;
  try {
    readMetricsJson(f);
    FAIL() << "a newer format was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format_version"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
  std::ofstream(path("events.json")) << "{\"events\": []}\n";
  EXPECT_TRUE(readEventsJson(path("events.json")).empty());
}

TEST(RobotName, NamesAndOrder) {
  EXPECT_EQ(robotName(0), "leader");
  EXPECT_EQ(robotName(12), "f12");
  EXPECT_TRUE(isFollowerName("f3"));
  EXPECT_FALSE(isFollowerName("f"));
  EXPECT_FALSE(isFollowerName("initial"));
  EXPECT_TRUE(robotOrderLess("leader", "f1"));
  EXPECT_TRUE(robotOrderLess("f2", "f10"));
  EXPECT_TRUE(robotOrderLess("f10", "initial"));
}
