// Boxes turned about +Z: corners and the closed-form signed distance (exact, and cheaper than
// GJK; thesis 5.4.1 uses GJK for general polyhedra).

#include "vleader/scene/box.hpp"

#include <cmath>
#include <limits>

namespace vleader {

Eigen::Matrix3d yawRotation(double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

OrientedBox::OrientedBox(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw)
    : center_(center), rotation_(yawRotation(yaw)), half_(0.5 * size) {}

std::vector<Eigen::Vector3d> OrientedBox::corners() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(8);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d local((k & 1) ? half_.x() : -half_.x(), (k & 2) ? half_.y() : -half_.y(),
                                (k & 4) ? half_.z() : -half_.z());
    out.push_back(center_ + rotation_ * local);
  }
  return out;
}

SurfaceDistance OrientedBox::signedDistance(const Eigen::Vector3d& p) const {
  SurfaceDistance r;
  r.distance = distance(p, r.gradient, &r.witness);
  return r;
}

// Outside, w = R clamp(q) with q = Rᵀ(p − c): W = R diag(free) Rᵀ, free the axes where q is within
// the box's slab, so the Hessian is R (A − n nᵀ) Rᵀ / d in the box frame with A = diag(clamped
// axes): 0 at a face, an edge's (I − n nᵀ − t tᵀ)/d, a corner's (I − n nᵀ)/d. Inside, the nearest
// face's plane: 0.
Eigen::Matrix3d OrientedBox::distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const {
  if (!(at.distance > 0.0)) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d q = rotation_.transpose() * (p - center_);
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
    if (q[i] > -half_[i] && q[i] < half_[i]) W(i, i) = 1.0;
  return outsideDistanceHessian(at.gradient, rotation_ * W * rotation_.transpose(), at.distance);
}

}  // namespace vleader
