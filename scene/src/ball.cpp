// Balls: the closed-form signed distance.

#include "vleader/scene/ball.hpp"

namespace vleader {

SurfaceDistance Ball::signedDistance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d v = p - center_;
  const double n = v.norm();
  SurfaceDistance r;
  // At the centre every direction is a least-penetration direction; +Z is as good as any.
  r.gradient = n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitZ();
  r.distance = n - radius_;
  r.witness = center_ + radius_ * r.gradient;
  return r;
}

Eigen::Matrix3d Ball::distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const {
  const double n = (p - center_).norm();
  if (n == 0.0) return Eigen::Matrix3d::Zero();
  return (Eigen::Matrix3d::Identity() - at.gradient * at.gradient.transpose()) / n;
}

}  // namespace vleader
