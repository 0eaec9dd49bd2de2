// Malformed result files: an InputError naming the file, and the line (CSV, JSON syntax) or the
// key path (JSON values) of what is wrong.

#include <gtest/gtest.h>

#include "results_dir.hpp"
#include "vleader/results/events_file.hpp"
#include "vleader/results/metrics_file.hpp"
#include "vleader/results/mrs_trajectory_file.hpp"
#include "vleader/results/objectives_file.hpp"
#include "vleader/results/scene_file.hpp"
#include "vleader/results/trajectory_file.hpp"

using namespace vleader;

TEST_F(Malformed, TrajectoryCsv) {
  auto read = [](const std::string& p) { readTrajectoryCsv(p); };
  const std::string h = "t,robot,x,y,z,yaw,vt,vn,omega\n";
  expectError("t.csv", h + "0,leader,0,0,1,0,1,0,0\n0.5,leader,abc,0,1,0,1,0,0\n", read, 3, "column 'x'");
  expectError("t.csv", h + "0,leader,0,0\n", read, 2, "expected 9 fields");
  expectError("t.csv", "t,robot,x,y,yaw,vt,vn,omega\n0,leader,0,0,0,0,0,0\n", read, 1, "'z'");
  expectError("t.csv", h + "0,leader,nan,0,1,0,0,0,0\n", read, 2, "not finite");
  expectError("t.csv", h + "0,,0,0,1,0,0,0,0\n", read, 2, "empty robot name");
  expectError("t.csv", h, read, 0, "no trajectory rows");
  expectError("t.csv", "", read, 0, "no header");
}

TEST_F(Malformed, ObjectivesAndMrs) {
  expectError("o.csv", "t,robot,total,obstacle,formation,curvature,control\n0,f1,1,2,3,x,5\n",
              [](const std::string& p) { readObjectivesCsv(p); }, 2, "column 'curvature'");
  expectError("o.csv", "t,robot,total,obstacle,formation,control\n", [](const std::string& p) { readObjectivesCsv(p); },
              1, "'curvature'");
  expectError("f1.txt", "1,2,3,0\n1,2,3\n", [](const std::string& p) { readMrsTrajectory(p); }, 2, "expected 4");
  expectError("f1.txt", "1,2,3,0\n1,2,3,north\n", [](const std::string& p) { readMrsTrajectory(p); }, 2,
              "column 'heading'");
}

TEST_F(Malformed, SceneJson) {
  auto read = [](const std::string& p) { readSceneJson(p); };
  expectError("scene.json", "{\"obstacles\": [\n  {\"type\": \"sphere\",\n  oops]}\n", read, 3, "invalid JSON");
  expectError("scene.json", R"({"obstacles":[{"type":"sphere","center":[0,0],"radius":1}]})", read, 0,
              "obstacles[0].center: expected [x, y, z]");
  expectError("scene.json", R"({"obstacles":[{"type":"cone"}]})", read, 0, "obstacles[0].type");
  expectError("scene.json", R"({"obstacles":[],"goal":[0,0,"x"]})", read, 0, "goal[2]");
  expectError("scene.json", R"({"robot_radius":0.1})", read, 0, "missing key 'obstacles'");
}

TEST_F(Malformed, EventsJson) {
  auto read = [](const std::string& p) { readEventsJson(p); };
  expectError("events.json", R"({"events":[{"type":"rotation_maneuver","t":3}]})", read, 0, "events[0]");
  expectError("events.json", R"({"events":[{"type":"discovery","t":1},{"type":"landing","t":2}]})", read, 0,
              "events[1].type: unknown event type 'landing'");
  expectError("events.json", R"({"events":[{"type":"deviation","t":1,"robot":"f1","distance":1,"bound":0.5}]})",
              read, 0, "events[0]: missing key 'duration'");
  expectError("events.json", R"({"events":[{"type":"fallback","t":"soon"}]})", read, 0, "events[0].t");
}

TEST_F(Malformed, MetricsJson) {
  auto read = [](const std::string& p) { readMetricsJson(p); };
  expectError("metrics.json", R"({"status":"success"})", read, 0, "missing key");
  expectError("metrics.json", R"({"solver_status":"success","status":"success"})", read, 0, "missing key");
  expectError("metrics.json", "[1,\n2", read, 2, "invalid JSON");
}
