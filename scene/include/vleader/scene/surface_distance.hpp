#pragma once
// The signed distance of a point to one solid, with its nearest surface point and gradient: what
// the obstacle terms of the leader's and the followers' problems are built from (thesis 5.4.1).

#include <Eigen/Core>
#include <limits>

namespace vleader {

/// The Hessian of a distance d = |p − w(p)| to the nearest point w(p) of a convex solid outside
/// it, from the Jacobian W = ∂w/∂p of that nearest point and the unit gradient n:
/// (I − n nᵀ)(I − W)/d (thesis 5.4.1's distance, differentiated twice). W = I − n nᵀ on a face
/// (the Hessian is 0), t tᵀ on an edge of direction t, 0 at a vertex.
Eigen::Matrix3d outsideDistanceHessian(const Eigen::Vector3d& gradient, const Eigen::Matrix3d& witness_jacobian,
                                       double distance);

struct SurfaceDistance {
  double distance = std::numeric_limits<double>::infinity();  ///< signed: negative inside (penetration)
  Eigen::Vector3d witness = Eigen::Vector3d::Zero();          ///< nearest point of the surface
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();         ///< d distance / d point (unit length)
};

}  // namespace vleader
