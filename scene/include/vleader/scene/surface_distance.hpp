#pragma once
// The signed distance of a point to one solid, with its nearest surface point and gradient: what
// the obstacle terms of the leader's and the followers' problems are built from (thesis 5.4.1).

#include <Eigen/Core>
#include <limits>

namespace vleader {

struct SurfaceDistance {
  double distance = std::numeric_limits<double>::infinity();  ///< signed: negative inside (penetration)
  Eigen::Vector3d witness = Eigen::Vector3d::Zero();          ///< nearest point of the surface
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();         ///< d distance / d point (unit length)
};

}  // namespace vleader
