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

 private:
  Eigen::Vector3d center_;
  double radius_;
  double half_length_;
};

}  // namespace vleader
