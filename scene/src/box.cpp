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

// The rotation is about +Z only: its products written out (c = R(0,0), s = R(1,0)), a third of a
// general 3 × 3 product's work on the hottest distance of the leader's problem (boxes are most
// maps' obstacles; every follower position of every sample queries them).
SurfaceDistance OrientedBox::signedDistance(const Eigen::Vector3d& p) const {
  const double c = rotation_(0, 0), s = rotation_(1, 0);
  const Eigen::Vector3d v = p - center_;
  const Eigen::Vector3d q(c * v.x() + s * v.y(), c * v.y() - s * v.x(), v.z());  // Rᵀ v
  auto turn = [c, s](const Eigen::Vector3d& a) {  // R a
    return Eigen::Vector3d(c * a.x() - s * a.y(), s * a.x() + c * a.y(), a.z());
  };
  const Eigen::Vector3d clamped = q.cwiseMax(-half_).cwiseMin(half_);
  SurfaceDistance r;
  const Eigen::Vector3d out = q - clamped;
  const double d = out.norm();
  if (d > 0.0) {
    r.distance = d;
    r.witness = center_ + turn(clamped);
    r.gradient = turn(out / d);
    return r;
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
  Eigen::Vector3d w = q;
  w[axis] = sign * half_[axis];
  r.distance = best;
  r.witness = center_ + turn(w);
  r.gradient = rotation_.col(axis) * sign;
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
