#pragma once
// A flight for the MRS UAV system (`vleader export mrs`, docs/outputs.md "vleader export mrs"): one
// trajectory file per follower in the trajectory loader's `x,y,z,heading` format, resampled at a
// fixed dt, headings rate-limited to an MRS constraint profile, the whole flight checked against
// the profile's speeds and accelerations; spawn positions on the ground under each first point and
// the UAV ↔ follower mapping. The virtual leader is left out: it is no vehicle, and at a rotation
// maneuver it jumps across the formation (thesis 5.2.2), which no UAV could follow. Beside the
// trajectories the bundle holds what the MRS UAV system needs to fly them: loader configs (ROS1
// multi-UAV, ROS2 per UAV) in one shared frame, a world config whose safety area covers the flight
// and the map, and the MPC tracker's collision avoidance switched off (the formation flies closer
// than its radius).

#include <cstddef>
#include <string>
#include <vector>

#include "vleader/results/mrs_trajectory_file.hpp"

namespace vleader {

/// The limits of one constraint profile of the MRS UAV system's constraint manager
/// (mrs_uav_managers, config/public/constraint_manager/constraints.yaml; ascending and
/// descending limits are equal in the profiles used here).
struct MrsProfile {
  std::string name;
  double horizontal_speed = 0.0;         ///< [m/s]
  double horizontal_acceleration = 0.0;  ///< [m/s²]
  double vertical_speed = 0.0;           ///< [m/s]
  double vertical_acceleration = 0.0;    ///< [m/s²]
  double heading_rate = 0.0;             ///< [rad/s]
};

/// "slow" and "medium"; throws std::invalid_argument for any other name.
MrsProfile mrsProfile(const std::string& name);

/// The real UAV a formation's robot radius is compared with: MRS's X500 platform (Holybro X500
/// frame: 500 mm motor to motor, 10-inch propellers), whose propeller tips reach 0.25 m + 0.127 m
/// from its centre.
struct MrsPlatform {
  std::string name = "MRS X500";
  double radius = 0.377;  ///< [m] centre to propeller tip
};

/// The safety area of world_config.yaml in the shared frame: a rectangle (written as a polygon)
/// and a height band [m].
struct MrsSafetyArea {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  double min_z = 0.0, max_z = 0.0;
};

/// The safety area reaches this far beyond the flight's points and the map's obstacles [m]: the
/// MPC tracker refuses references outside it, and a UAV tracking a reference lags behind it by
/// up to about a metre at the medium profile's speeds.
constexpr double kMrsSafetyMargin = 2.0;

struct MrsUav {
  std::string name;   ///< "uav1", ...: the N-th follower by number
  std::string robot;  ///< "f1", ...
  std::vector<MrsTrajectoryPoint> points;  ///< every dt from the flight's first row
};

/// The sample that comes closest to (or goes farthest beyond) one of the profile's limits.
struct MrsWorstSample {
  std::string uav;
  double t = 0.0;        ///< [s] from the first point
  std::string quantity;  ///< "horizontal speed", "vertical acceleration", ...
  double value = 0.0, limit = 0.0;
};

struct MrsBundle {
  double dt = 0.2;
  MrsProfile profile;
  std::vector<MrsUav> uavs;
  MrsWorstSample worst;            ///< speed and acceleration against the profile
  std::size_t limited_headings = 0;  ///< samples whose heading the rate limit changed
  double max_heading_lag = 0.0;      ///< [rad] the largest of those changes
  double robot_radius = 0.0;      ///< [m] the scenario's (scene.json)
  double min_separation = 0.0;    ///< [m] the closest two UAVs came in the bundle's samples
  MrsSafetyArea safety_area;
  MrsPlatform platform;
  /// The WGS84 point of the world origin in world_config.yaml (as `export sdf --latitude
  /// --longitude`, so the world and the bundle agree) [deg].
  double origin_latitude = 0.0, origin_longitude = 0.0;
  bool withinProfile() const { return worst.value <= worst.limit * (1 + 1e-9); }
  /// The scenario's robots are smaller than the real platform: the clearances vleader kept do
  /// not hold for it.
  bool radiusBelowPlatform() const { return robot_radius < platform.radius; }
};

/// The bundle of a `run` result directory, read from its trajectory.csv and scene.json (robot
/// radius, obstacles). Throws InputError naming the file when it cannot be read or holds no
/// follower (a `plan` result has none).
MrsBundle readMrsBundle(const std::string& result_dir, const MrsProfile& profile, double dt = 0.2);

/// The shared frame every file of the bundle is in (the MRS UAV system's world origin).
constexpr const char* kMrsFrame = "world_origin";

/// Writes DIR/uavN.txt, spawn.csv (`id,x,y,z,heading`), mapping.yaml (uavN: fK),
/// trajectories.yaml (the ROS1 multi-UAV trajectory loader's config), ros2/uavN.yaml (the ROS2
/// per-UAV loader's parameters), world_config.yaml (world origin and safety area),
/// custom_config.yaml (MPC tracker collision avoidance off) and README.md; `source` is named in
/// mapping.yaml and README.md.
void writeMrsBundle(const std::string& dir, const MrsBundle& bundle, const std::string& source);

}  // namespace vleader
