#pragma once
// A scenario file as typed values. The YAML loader (scenario_loader.hpp) fills it and checks every
// value; docs/scenario-format.md documents every key, its default and unit.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vleader/common/figure_defaults.hpp"
#include "vleader/planner/flight_volume.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/planner/formation.hpp"
#include "vleader/planner/planner_settings.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {

/// A pose of the leader: position and yaw about +Z.
struct StartPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  /// `yaw: auto`: the loader set `yaw` facing the first leg of the initial trajectory.
  bool yaw_auto = false;
};

/// One control element as written in a scenario (thesis 5.2, figure 8).
struct ControlSpec {
  double alpha = 0.0, vt = 0.0, vn = 0.0, omega = 0.0, dt = 1.0;
};

enum class InitialKind { Waypoints, Controls, Auto };
enum class CornerMode { Maneuver, Arc };

/// The leader's initial trajectory (thesis 4.4): waypoints joined by straight elements, explicit
/// controls, or `auto` (OMPL path for the formation's bounding radius).
struct InitialTrajectorySpec {
  InitialKind kind = InitialKind::Waypoints;
  std::vector<Eigen::Vector3d> waypoints;  ///< after the start; the goal is appended if not last
  std::vector<ControlSpec> controls;
  CornerMode corners = CornerMode::Maneuver;
  double speed = 0.8;                      ///< cruise speed of the initial elements [m/s]
  double arc_radius = 0.6;                 ///< for CornerMode::Arc [m]
  double auto_time_limit = 5.0;            ///< OMPL time limit [s]
  double auto_margin = 0.2;                ///< added to the formation's bounding radius [m]
};

struct SimulationSpec {
  double max_time = 120.0;      ///< [s]
  unsigned seed = 1;
  double goal_settle_speed = 0.05;  ///< followers "settled" below this speed [m/s]
  /// At the goal the followers must settle in place within this time [s] (else not_settled, or
  /// formation_broken when one is out of place).
  double goal_settle_time = 10.0;
  /// A follower farther than formation_break_distance from its desired position (thesis 4.5) for
  /// formation_break_time or longer breaks the formation [m], [s]. The loader's default distance
  /// is 2 × follower.max_deviation.
  double formation_break_distance = 1.0;
  double formation_break_time = 3.0;
};

struct RenderSpec {
  int width = kFigureWidth, height = kFigureHeight;
  std::vector<std::string> views = {"perspective", "top"};
  double azimuth_deg = kFigureAzimuthDeg, elevation_deg = kFigureElevationDeg;
  std::string format = "png";  ///< the figures' file format: png, svg or pdf
};

/// What a random obstacle of the statistical analysis is placed near (thesis 6.6: where it can
/// matter): the leader's initial path, the straight segment start -> goal (where the optimiser goes
/// when it drops maneuvers), or the formation centre at each maneuver of the initial trajectory.
enum class StatsNear { InitialPath, StraightLine, Maneuvers };

/// The random obstacles of the statistical analysis (thesis 6.6).
struct StatisticsSpec {
  int obstacles_per_run = 2;
  /// Box i is placed near near[i % near.size()]: its footprint within [near_min, near_max] of the
  /// reference, horizontally. Empty: anywhere in the region.
  std::vector<StatsNear> near;
  double near_min = 0.0;  ///< [m]
  double near_max = 1.0;  ///< [m]
  Eigen::Vector3d region_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d region_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_min = Eigen::Vector3d::Constant(0.5);
  Eigen::Vector3d size_max = Eigen::Vector3d::Constant(1.5);
  double min_clearance = 0.3;  ///< the initial trajectory stays this far from them [m]
  std::vector<double> weights = {0, 25, 50, 75, 150, 300, 1000};
  int runs = 300;
};

struct Scenario {
  std::string name;         ///< file stem unless given
  std::string description;  ///< one line
  std::string source_file;  ///< the path it was loaded from
  std::string sha256;       ///< of the scenario file's bytes (its text, loaded from a string)
  /// Line and column (1-based) of every key path the loader read in the scenario file itself
  /// (not in included maps), so that checks after loading name the line as the loader does.
  std::map<std::string, std::pair<int, int>> key_positions;

  /// Where `key_path` is in the scenario file: its own position, else that of the nearest
  /// enclosing key that was read ("initial.waypoints[2]" -> "initial.waypoints" -> "initial").
  InputLocation where(const std::string& key_path) const;

  std::vector<Obstacle> obstacles;  ///< inline and included maps, in file order

  StartPose start;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  double goal_tolerance = 0.3;  ///< [m]

  FormationSpec formation;
  double robot_radius = 0.15;      ///< [m]
  double safety_distance = 0.2;    ///< clearance robot surface <-> obstacle [m]
  double min_separation = 0.3;     ///< centre distance between robots [m]

  MotionLimits limits;
  LeaderSettings planner;
  FollowerSettings follower;
  InitialTrajectorySpec initial;
  SimulationSpec simulation;
  RenderSpec render;
  std::optional<StatisticsSpec> statistics;
  std::optional<FlightVolume> flight_volume;  ///< none: unbounded
};

}  // namespace vleader
