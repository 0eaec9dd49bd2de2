#pragma once
// A cylinder with a vertical axis, given as Gazebo's <cylinder> is: radius and length, its pose
// at the centre (the thesis' obstacles are convex solids, thesis 5.4; a pillar is one).

#include <Eigen/Core>

#include "vleader/scene/surface_distance.hpp"

namespace vleader {

class UprightCylinder {
 public:
  /// `center`: the middle of the axis; `length`: the full height along +Z.
  UprightCylinder(const Eigen::Vector3d& center, double radius, double length);

  /// Exact signed distance, in the axis' (radial, axial) half-plane: outside, the point clamped
  /// to the rectangle [0, r] x [-l/2, l/2]; inside, the nearer of the side and the caps.
  SurfaceDistance signedDistance(const Eigen::Vector3d& p) const;
  /// d²(signed distance)/dp² at p, `at` = signedDistance(p), by the nearest feature: 0 at a cap
  /// (and inside, where a cap is the nearer), the radial curvature (I − u uᵀ)/ρ in the horizontal
  /// plane at the side (inside too), the rim circle's (outsideDistanceHessian) beyond both. On a
  /// boundary between regions (a kink of the distance) the branch signedDistance took.
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

 private:
  Eigen::Vector3d center_;
  double radius_;
  double half_length_;
};

}  // namespace vleader
