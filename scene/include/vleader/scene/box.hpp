#pragma once
// A box turned about +Z (thesis 5.4: the thesis' obstacles are 8-point boxes) and the yaw
// rotation every module that places a box uses.

#include <Eigen/Core>
#include <vector>

#include "vleader/scene/surface_distance.hpp"

namespace vleader {

/// Rotation by yaw about +Z: a local frame to the world (Z up, yaw 0 along +X).
Eigen::Matrix3d yawRotation(double yaw);

class OrientedBox {
 public:
  /// `size`: full edge lengths along the local axes; `yaw` about +Z.
  OrientedBox(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw);

  /// The 8 corners; corner k has the sign pattern of the bits of k (bit 0: x, bit 1: y, bit 2: z).
  std::vector<Eigen::Vector3d> corners() const;

  /// Exact signed distance: outside, the point clamped to the box in its local frame; inside,
  /// the nearest face.
  SurfaceDistance signedDistance(const Eigen::Vector3d& p) const;
  /// d²(signed distance)/dp² at p, `at` = signedDistance(p): outside by the clamped axes (a face
  /// 0, an edge (I − n nᵀ − t tᵀ)/d, a corner (I − n nᵀ)/d); inside 0 (the nearest face's plane).
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

 private:
  Eigen::Vector3d center_;
  Eigen::Matrix3d rotation_;  ///< local -> world
  Eigen::Vector3d half_;      ///< half edge lengths
};

}  // namespace vleader
