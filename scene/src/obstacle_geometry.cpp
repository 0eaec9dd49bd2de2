// The table from an obstacle's shape to the solid that measures it.

#include "vleader/scene/obstacle_geometry.hpp"

#include "obstacle_validation.hpp"
#include "vleader/scene/convex_hull.hpp"

namespace vleader {
namespace {

std::variant<Polytope, OrientedBox, Ball, UprightCylinder> solidOf(const Obstacle& o) {
  scene_detail::validate(o);
  switch (o.shape) {
    case ObstacleShape::Box:
      return OrientedBox(o.center, o.size, o.yaw);
    case ObstacleShape::Sphere:
      return Ball(o.center, o.radius);
    case ObstacleShape::Cylinder:
      return UprightCylinder(o.center, o.radius, o.length);
    case ObstacleShape::Convex:
      break;
  }
  return Polytope(computeConvexHull(o.points));
}

}  // namespace

ObstacleGeometry::ObstacleGeometry(const Obstacle& o) : solid_(solidOf(o)) {}

SurfaceDistance ObstacleGeometry::signedDistance(const Eigen::Vector3d& p) const {
  return std::visit([&p](const auto& solid) { return solid.signedDistance(p); }, solid_);
}

Eigen::Matrix3d ObstacleGeometry::distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const {
  return std::visit([&](const auto& solid) { return solid.distanceHessian(p, at); }, solid_);
}

}  // namespace vleader
