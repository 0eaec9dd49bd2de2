#pragma once
// A ball: the sphere obstacle (thesis 5.4).

#include <Eigen/Core>

#include "vleader/scene/surface_distance.hpp"

namespace vleader {

class Ball {
 public:
  Ball(const Eigen::Vector3d& center, double radius) : center_(center), radius_(radius) {}

  /// Exact signed distance: |p - centre| - radius.
  SurfaceDistance signedDistance(const Eigen::Vector3d& p) const;
  /// d²(signed distance)/dp² at p, `at` = signedDistance(p): (I − n nᵀ)/|p − centre| inside and
  /// out (0 at the centre, where no direction is the nearest).
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

 private:
  Eigen::Vector3d center_;
  double radius_;
};

}  // namespace vleader
