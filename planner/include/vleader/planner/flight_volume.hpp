#pragma once
// The flight volume (docs/scenario-format.md `flight_volume`): the box the robots' bodies must stay
// in — a ground and a ceiling, optionally walls in x and y — so that a formation keeps inside a
// roofless building and at its flight height. The leader's and followers' problems hold it as
// rows; the auto path searches inside it; a flight that leaves it is no success.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace vleader {

struct FlightVolume {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());

  /// Whether a sphere of `radius` around `p` lies inside (within `tolerance`).
  bool contains(const Eigen::Vector3d& p, double radius, double tolerance = 0.0) const {
    return ((p.array() - radius + tolerance) >= min.array()).all() &&
           ((p.array() + radius - tolerance) <= max.array()).all();
  }
  /// Whether the x, y bounds are finite.
  bool horizontal() const { return std::isfinite(min.x()) || std::isfinite(max.x()) || std::isfinite(min.y()) ||
                                   std::isfinite(max.y()); }
};

}  // namespace vleader
