#pragma once
// trajectory.csv (docs/outputs.md): `t,robot,x,y,z,yaw,vt,vn,omega`, one row per robot per logged
// time. Fixed precision (t 4 decimals, the rest 6), so equal flights give equal bytes.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace vleader {

/// One row: a robot's pose and the control it flies at time t.
struct TrajectoryRow {
  double t = 0.0;     ///< [s]
  std::string robot;  ///< robot_name.hpp: "leader", "f1".."fN", "initial"
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;    ///< [rad]
  double vt = 0.0;     ///< tangential (horizontal) speed [m/s]
  double vn = 0.0;     ///< vertical speed [m/s]
  double omega = 0.0;  ///< yaw rate [rad/s]
};

bool operator==(const TrajectoryRow& a, const TrajectoryRow& b);

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryRow>& rows);

/// The rows in file order. Columns are found by header name (others are ignored); throws
/// InputError naming the file, line and column of a bad value, and when there is no row.
std::vector<TrajectoryRow> readTrajectoryCsv(const std::string& path);

}  // namespace vleader
