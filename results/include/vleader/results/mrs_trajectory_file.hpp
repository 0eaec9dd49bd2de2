#pragma once
// mrs/<robot>.txt: `x,y,z,heading` lines without a header every 0.2 s, the trajectory text format
// of the MRS UAV system's trajectory loader, so a flight can be replayed on its drones.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vleader/results/trajectory_file.hpp"

namespace vleader {

struct MrsTrajectoryPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0.0;  ///< yaw in (−π, π] [rad]
};

bool operator==(const MrsTrajectoryPoint& a, const MrsTrajectoryPoint& b);

/// The rows of `robot` resampled linearly every `step` seconds from its first row to its last
/// (the loader plays points at a fixed rate), the heading the shorter way round; empty when there
/// are no rows of `robot`.
std::vector<MrsTrajectoryPoint> resampleMrsTrajectory(const std::vector<TrajectoryRow>& rows, const std::string& robot,
                                                      double step = 0.2);

/// The points as `x,y,z,heading` lines, 4 decimals (no points: an empty file).
void writeMrsTrajectory(const std::string& path, const std::vector<MrsTrajectoryPoint>& points);

/// writeMrsTrajectory of resampleMrsTrajectory.
void writeMrsTrajectory(const std::string& path, const std::vector<TrajectoryRow>& rows, const std::string& robot,
                        double step = 0.2);

/// Throws InputError naming the file, line and column of a bad value.
std::vector<MrsTrajectoryPoint> readMrsTrajectory(const std::string& path);

}  // namespace vleader
