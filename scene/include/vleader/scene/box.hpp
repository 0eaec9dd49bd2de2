#pragma once
// A box turned about +Z (thesis 5.4: the thesis' obstacles are 8-point boxes) and the yaw
// rotation every module that places a box uses.

#include <Eigen/Core>
#include <cmath>
#include <limits>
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
  /// The same signed distance and its gradient, and the witness only when `witness` is given:
  /// signedDistance's own arithmetic (it calls this), inline so the leader problem's inner loop,
  /// millions of box queries per plan (thesis 5.4.1's obstacle terms need no witness), pays for
  /// neither the witness nor a call.
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient, Eigen::Vector3d* witness = nullptr) const;
  /// d²(signed distance)/dp² at p, `at` = signedDistance(p): outside by the clamped axes (a face
  /// 0, an edge (I − n nᵀ − t tᵀ)/d, a corner (I − n nᵀ)/d); inside 0 (the nearest face's plane).
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

 private:
  Eigen::Vector3d center_;
  Eigen::Matrix3d rotation_;  ///< local -> world
  Eigen::Vector3d half_;      ///< half edge lengths
};

// The rotation is about +Z only: its products written out (c = R(0,0), s = R(1,0)), a third of a
// general 3 × 3 product's work on the hottest distance of the leader's problem (boxes are most
// maps' obstacles; every follower position of every sample queries them).
inline double OrientedBox::distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient,
                                    Eigen::Vector3d* witness) const {
  const double c = rotation_(0, 0), s = rotation_(1, 0);
  const Eigen::Vector3d v = p - center_;
  const Eigen::Vector3d q(c * v.x() + s * v.y(), c * v.y() - s * v.x(), v.z());  // Rᵀ v
  auto turn = [c, s](const Eigen::Vector3d& a) {  // R a
    return Eigen::Vector3d(c * a.x() - s * a.y(), s * a.x() + c * a.y(), a.z());
  };
  const Eigen::Vector3d clamped = q.cwiseMax(-half_).cwiseMin(half_);
  const Eigen::Vector3d out = q - clamped;
  const double d = out.norm();
  if (d > 0.0) {
    if (witness) *witness = center_ + turn(clamped);
    gradient = turn(out / d);
    return d;
  }
  // Inside or on the surface: the nearest face is the one with the largest (|q_i| - h_i).
  int axis = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double si = std::abs(q[i]) - half_[i];
    if (si > best) {
      best = si;
      axis = i;
    }
  }
  const double sign = q[axis] >= 0.0 ? 1.0 : -1.0;
  if (witness) {
    Eigen::Vector3d w = q;
    w[axis] = sign * half_[axis];
    *witness = center_ + turn(w);
  }
  gradient = rotation_.col(axis) * sign;
  return best;
}

}  // namespace vleader
