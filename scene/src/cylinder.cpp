// Upright cylinders: the closed-form signed distance (exact; FCL's GJK would only approximate the
// round side to its tolerance, thesis 5.4.1 uses GJK for polyhedra).

#include "vleader/scene/cylinder.hpp"

#include <algorithm>
#include <cmath>

namespace vleader {

UprightCylinder::UprightCylinder(const Eigen::Vector3d& center, double radius, double length)
    : center_(center), radius_(radius), half_length_(0.5 * length) {}

// In the half-plane through the axis and p, the cylinder is the rectangle [0, r] x [-h, h] of
// (radial distance, height): its distance is the 2D box distance, mapped back along the radial
// direction u. On the axis every radial direction is as near; +X is taken.
SurfaceDistance UprightCylinder::signedDistance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = p - center_;
  const double rho = std::hypot(q.x(), q.y());
  const Eigen::Vector3d u =
      rho > 0.0 ? Eigen::Vector3d(q.x() / rho, q.y() / rho, 0.0) : Eigen::Vector3d::UnitX();
  const double side = rho - radius_;                  // > 0: beyond the round side
  const double cap = std::abs(q.z()) - half_length_;  // > 0: above the top or below the bottom
  const double zsign = q.z() >= 0.0 ? 1.0 : -1.0;
  SurfaceDistance r;
  if (side > 0.0 || cap > 0.0) {
    const double dr = std::max(side, 0.0), dz = std::max(cap, 0.0);
    r.distance = std::hypot(dr, dz);
    const double wr = std::min(rho, radius_);
    const double wz = std::clamp(q.z(), -half_length_, half_length_);
    r.witness = center_ + wr * u + Eigen::Vector3d(0.0, 0.0, wz);
    r.gradient = (dr * u + Eigen::Vector3d(0.0, 0.0, zsign * dz)) / r.distance;
    return r;
  }
  // Inside: the nearer of the side and the cap on p's side (the larger of two negative numbers).
  if (side >= cap) {
    r.distance = side;
    r.witness = center_ + radius_ * u + Eigen::Vector3d(0.0, 0.0, q.z());
    r.gradient = u;
  } else {
    r.distance = cap;
    r.witness = Eigen::Vector3d(p.x(), p.y(), center_.z() + zsign * half_length_);
    r.gradient = Eigen::Vector3d(0.0, 0.0, zsign);
  }
  return r;
}

// By the region signedDistance took (the same tests): u the radial direction, ρ the radial
// distance. The side, inside or out: d = ρ − r, whose Hessian is the horizontal (I − u uᵀ)/ρ. A
// cap, inside or out: 0. The rim (beyond side and cap): the nearest point c + r u + h ẑ moves with
// p as r ∂u/∂p = r (I − u uᵀ)/ρ horizontally (outsideDistanceHessian).
Eigen::Matrix3d UprightCylinder::distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const {
  const Eigen::Vector3d q = p - center_;
  const double rho = std::hypot(q.x(), q.y());
  const double side = rho - radius_, cap = std::abs(q.z()) - half_length_;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  if (rho == 0.0) return H;  // on the axis: no radial direction is the nearest
  const Eigen::Vector2d u(q.x() / rho, q.y() / rho);
  const Eigen::Matrix2d radial = Eigen::Matrix2d::Identity() - u * u.transpose();
  const bool outside = side > 0.0 || cap > 0.0;
  if (outside && side > 0.0 && cap > 0.0) {
    Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
    W.topLeftCorner<2, 2>() = radius_ / rho * radial;
    return outsideDistanceHessian(at.gradient, W, at.distance);
  }
  const bool on_side = outside ? side > 0.0 : side >= cap;
  if (on_side) H.topLeftCorner<2, 2>() = radial / rho;
  return H;
}

}  // namespace vleader
