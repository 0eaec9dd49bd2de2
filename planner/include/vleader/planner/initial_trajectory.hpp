#pragma once
// The leader's initial trajectory (thesis 4.4): feasible, not optimal. From waypoints (straight
// elements; each corner a rotation maneuver with α = the turn angle, or an arc) or from explicit
// controls, laid out as the extended vector of N fixed and M variable elements.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vleader/planner/control_element.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/planner/planner_settings.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

class DistanceField;

enum class CornerStyle { Maneuver, Arc };

struct WaypointOptions {
  CornerStyle corners = CornerStyle::Maneuver;
  double speed = 0.8;       ///< [m/s]
  double arc_radius = 0.6;  ///< [m]
  double min_turn = 0.05;   ///< corners below this angle [rad] get no maneuver or arc of their own
  /// The leader problem's element bounds (thesis 4.4: the initial trajectory is feasible): a leg
  /// or arc that would turn faster than omega_max or climb faster than vn_max is flown slower.
  MotionLimits limits;
  /// planner.dt_min [s]: with arcs, a leg shorter than speed · dt_min (3D) is merged with the
  /// next (its end waypoint dropped; the last waypoint is kept and the one before it dropped).
  double dt_min = 0.1;
};

/// Legs through the waypoints (the last one is the leader's goal), one element per leg or arc;
/// durations are free (not yet laid out as the extended vector). With maneuver corners the
/// intermediate waypoints are corners of the formation centre's path: the formation turns in
/// place about its centre there (the migration rotates about it, 5.2.2), so the leader flies
/// parallel to the polyline, the circle radius ahead of it. With arcs the leader's own path
/// follows the polyline with rounded corners (docs/scenario-format.md, "Arc corners"): each
/// leg aims at its end from where the elements so far really lead, so the legs end at the last
/// waypoint, and every element keeps `options.limits` (with limits.vt_min > 0 a corner too
/// tight for an arc at vt_min is a rotation maneuver instead).
std::vector<ControlElement> legsThroughWaypoints(const Pose& start,
                                                 const std::vector<Eigen::Vector3d>& waypoints,
                                                 const MigrationModel& migration,
                                                 const WaypointOptions& options);

/// Lays legs out as N fixed elements of Δt followed by at least M variable ones within
/// [Δt_min, Δt_max] (docs/architecture.md): the fixed part flies the first leg; longer legs are split. The
/// geometry is preserved exactly (same end pose).
std::vector<ControlElement> layOutExtendedVector(const std::vector<ControlElement>& legs,
                                                 const LeaderSettings& settings, const MotionLimits& limits,
                                                 int* variable_elements);

/// The receding-horizon shift (thesis 4.1, figure 2) after the first element was applied: the
/// fixed elements move up by one, the first variable element gives Δt to a new last fixed element
/// and is removed when what is left of it is shorter than Δt_min (its rest is added to the next).
/// `variable_elements` is updated.
std::vector<ControlElement> shiftExtendedVector(const std::vector<ControlElement>& elements,
                                                int fixed_elements, int& variable_elements,
                                                const LeaderSettings& settings);

/// Where a trajectory comes closest to the obstacles, sampled finely.
struct ClearanceReport {
  double min_clearance = 1e300;  ///< robot surface to obstacle [m]
  double time = 0.0;             ///< when [s from start]
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  int obstacle = -1;
};

/// Samples the leader's trajectory every `spacing` metres at most (and every element end).
ClearanceReport checkClearance(const Pose& start, const std::vector<ControlElement>& elements,
                               const MigrationModel& migration, const DistanceField& field,
                               double robot_radius, double spacing);

/// Count of elements with |α| > threshold (0.05 rad: the maneuver threshold of docs/outputs.md).
int countManeuvers(const std::vector<ControlElement>& elements, double threshold = kManeuverThreshold);
/// Σ |ω_j| Δt_j (thesis 6.6).
double trajectoryCurvature(const std::vector<ControlElement>& elements);
/// Σ Δt_j plus the hover time of every maneuver (decelerate, migrate, accelerate).
double timeOfFlight(const std::vector<ControlElement>& elements, double initial_speed, double accel_max,
                    double migration_time, double threshold = 0.05);

/// A row of a logged trajectory (trajectory.csv).
struct TimedSample {
  double t = 0.0;
  Pose pose;
  double vt = 0.0, vn = 0.0, omega = 0.0;
};

/// Samples a leader trajectory every `step` seconds on the flight's clock, which includes the hover
/// time of each maneuver (two rows at a migration: before, and after the hover).
std::vector<TimedSample> timedSamples(const Pose& start, const std::vector<ControlElement>& elements,
                                      const MigrationModel& migration, double step, double initial_speed,
                                      double accel_max, double migration_time, double threshold = 0.05);

}  // namespace vleader
