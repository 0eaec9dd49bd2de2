// The Hessian of the distance to a convex solid from its nearest point's Jacobian (thesis 5.4.1).

#include "vleader/scene/surface_distance.hpp"

namespace vleader {

// d = |p − w|, n = (p − w)/d, nᵀW = 0 (w moves along the surface, n is normal to it): ∇d = n and
// ∇²d = ∂n/∂p = (I − n nᵀ)(I − W)/d.
Eigen::Matrix3d outsideDistanceHessian(const Eigen::Vector3d& n, const Eigen::Matrix3d& W, double d) {
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::Matrix3d H = P * (Eigen::Matrix3d::Identity() - W) / d;
  return 0.5 * (H + H.transpose());  // symmetric in exact arithmetic; removes rounding asymmetry
}

}  // namespace vleader
