#pragma once
// Reader for a result directory written by `vleader run` / `vleader plan` (docs/outputs.md):
// trajectory.csv and scene.json are required; events.json, objectives.csv and metrics.json
// are optional (the figures that need them are skipped). Missing required files and corrupt
// files of any kind throw vleader::InputError naming the file (and the line for CSV).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vleader/scene/obstacle.hpp"

namespace vleader::render {

/// One row of trajectory.csv.
struct TrajectorySample {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;    ///< [rad]
  double vt = 0.0;     ///< tangential (horizontal) speed [m/s]
  double vn = 0.0;     ///< vertical speed [m/s]
  double omega = 0.0;  ///< yaw rate [rad/s]
};

/// All rows of one robot ("leader", "f1".."fN" or "initial"), in file order.
struct RobotTrack {
  std::string robot;
  std::vector<TrajectorySample> samples;
};

/// scene.json: the obstacles as flown (convex ones with their vertices, spheres) and sizes.
struct SceneInfo {
  std::vector<Obstacle> obstacles;
  double robot_radius = 0.0;
  double safety_distance = 0.0;
  double min_separation = 0.0;
  std::optional<Eigen::Vector3d> start;
  std::optional<Eigen::Vector3d> goal;
  std::optional<double> goal_tolerance;
};

enum class EventType { RotationManeuver, Discovery, SolverFailure, Fallback, Other };

/// One entry of events.json; the fields that do not apply to its type stay default.
struct Event {
  EventType type = EventType::Other;
  std::string type_name;  ///< as written in the file
  double t = 0.0;
  // rotation_maneuver (thesis 5.2.2)
  double alpha = 0.0;  ///< [rad]
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3d leader_before = Eigen::Vector3d::Zero();
  Eigen::Vector3d leader_after = Eigen::Vector3d::Zero();
  // discovery
  std::string obstacle;
  // solver_failure, fallback
  std::string robot;
  std::string message;
};

/// One row of objectives.csv (one planner call of one robot).
struct ObjectiveSample {
  double t = 0.0;
  double total = 0.0;
  double obstacle = 0.0;
  double formation = 0.0;
  double curvature = 0.0;
  double control = 0.0;
  std::map<std::string, double> extra;  ///< further columns by header name
};

struct ObjectiveTrack {
  std::string robot;
  std::vector<ObjectiveSample> samples;
};

struct ResultData {
  std::string directory;
  /// leader first, then followers in numeric order (f1, f2, ..., f10), then the others
  /// (e.g. "initial") by name.
  std::vector<RobotTrack> tracks;
  SceneInfo scene;
  std::optional<std::vector<Event>> events;               ///< absent file: empty optional
  std::optional<std::vector<ObjectiveTrack>> objectives;  ///< same order as tracks
  /// metrics.json flattened to numbers ("leader_solve_ms.median") and strings ("status").
  std::map<std::string, double> metrics;
  std::map<std::string, std::string> metric_strings;

  const RobotTrack* track(const std::string& robot) const;
  /// Tracks whose name is f<number>, in numeric order.
  std::vector<const RobotTrack*> followers() const;
};

/// Reads DIR/trajectory.csv, DIR/scene.json and the optional files. Throws InputError.
ResultData readResultDirectory(const std::string& directory);

// The single-file readers, for tests and tools.
std::vector<RobotTrack> readTrajectoryCsv(const std::string& path);
SceneInfo readSceneJson(const std::string& path);
std::vector<Event> readEventsJson(const std::string& path);
std::vector<ObjectiveTrack> readObjectivesCsv(const std::string& path);

}  // namespace vleader::render
