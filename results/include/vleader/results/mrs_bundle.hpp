#pragma once
// A flight for the MRS UAV system (`vleader export mrs`, docs/outputs.md "vleader export mrs"): one
// trajectory file per follower in the trajectory loader's `x,y,z,heading` format, resampled at a
// fixed dt, headings rate-limited to an MRS constraint profile, the whole flight checked against
// the profile's speeds and accelerations; spawn positions on the ground under each first point and
// the UAV ↔ follower mapping. The virtual leader is left out: it is no vehicle, and at a rotation
// maneuver it jumps across the formation (thesis 5.2.2), which no UAV could follow.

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
  bool withinProfile() const { return worst.value <= worst.limit * (1 + 1e-9); }
};

/// The bundle of a `run` result directory, read from its trajectory.csv. Throws InputError naming
/// the file when it cannot be read or holds no follower (a `plan` result has none).
MrsBundle readMrsBundle(const std::string& result_dir, const MrsProfile& profile, double dt = 0.2);

/// Writes DIR/uavN.txt, spawn.csv (`id,x,y,z,heading`), mapping.yaml (uavN: fK), trajectories.yaml
/// (the trajectory loader's config) and README.md; `source` is named in the last two.
void writeMrsBundle(const std::string& dir, const MrsBundle& bundle, const std::string& source);

}  // namespace vleader
