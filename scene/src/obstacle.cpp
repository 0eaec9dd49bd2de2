// Obstacles of the map (thesis 4.6, 5.4): constructors, vertices and bounds.

#include "vleader/scene/obstacle.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "obstacle_validation.hpp"
#include "vleader/scene/box.hpp"
#include "vleader/scene/convex_hull.hpp"

namespace vleader {

const char* toString(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::Convex:
      return "convex";
    case ObstacleShape::Box:
      return "box";
    case ObstacleShape::Sphere:
      return "sphere";
    case ObstacleShape::Cylinder:
      return "cylinder";
  }
  return "unknown";
}

namespace scene_detail {

void validate(const Obstacle& o) {
  const std::string who = std::string(toString(o.shape)) + " obstacle '" + o.name + "': ";
  switch (o.shape) {
    case ObstacleShape::Box:
      if (!o.center.allFinite() || !std::isfinite(o.yaw)) {
        throw std::invalid_argument(who + "centre and yaw must be finite");
      }
      if (!o.size.allFinite() || (o.size.array() <= 0.0).any()) {
        throw std::invalid_argument(who + "edge lengths must be finite and > 0");
      }
      break;
    case ObstacleShape::Sphere:
      if (!o.center.allFinite()) throw std::invalid_argument(who + "centre must be finite");
      if (!std::isfinite(o.radius) || o.radius <= 0.0) {
        throw std::invalid_argument(who + "radius must be finite and > 0");
      }
      break;
    case ObstacleShape::Cylinder:
      if (!o.center.allFinite()) throw std::invalid_argument(who + "centre must be finite");
      if (!std::isfinite(o.radius) || o.radius <= 0.0 || !std::isfinite(o.length) || o.length <= 0.0) {
        throw std::invalid_argument(who + "radius and length must be finite and > 0");
      }
      break;
    case ObstacleShape::Convex:
      // The hull computation reports too few, degenerate or non-finite points itself.
      break;
  }
}

}  // namespace scene_detail

std::vector<Eigen::Vector3d> Obstacle::vertices() const {
  switch (shape) {
    case ObstacleShape::Box:
      return OrientedBox(center, size, yaw).corners();
    case ObstacleShape::Convex:
      return computeConvexHull(points).vertices;
    case ObstacleShape::Sphere:
    case ObstacleShape::Cylinder:
      return {};
  }
  return {};
}

namespace {

// The fields every solid given by its centre has; the caller adds its own and validates.
Obstacle centred(std::string name, ObstacleShape shape, const Eigen::Vector3d& center, double radius = 0.0) {
  Obstacle o;
  o.name = std::move(name);
  o.shape = shape;
  o.center = center;
  o.radius = radius;
  return o;
}

}  // namespace

Obstacle makeBox(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw) {
  Obstacle o = centred(std::move(name), ObstacleShape::Box, center);
  o.size = size;
  o.yaw = yaw;
  scene_detail::validate(o);
  return o;
}

Obstacle makeSphere(std::string name, const Eigen::Vector3d& center, double radius) {
  Obstacle o = centred(std::move(name), ObstacleShape::Sphere, center, radius);
  scene_detail::validate(o);
  return o;
}

Obstacle makeCylinder(std::string name, const Eigen::Vector3d& center, double radius, double length) {
  Obstacle o = centred(std::move(name), ObstacleShape::Cylinder, center, radius);
  o.length = length;
  scene_detail::validate(o);
  return o;
}

Obstacle makeConvex(std::string name, std::vector<Eigen::Vector3d> points) {
  Obstacle o;
  o.name = std::move(name);
  o.shape = ObstacleShape::Convex;
  o.points = std::move(points);
  return o;
}

Aabb bounds(const Obstacle& o) {
  Aabb box;
  switch (o.shape) {
    case ObstacleShape::Sphere:
      box.extend(o.center - Eigen::Vector3d::Constant(o.radius));
      box.extend(o.center + Eigen::Vector3d::Constant(o.radius));
      break;
    case ObstacleShape::Cylinder:
      box.extend(o.center - Eigen::Vector3d(o.radius, o.radius, 0.5 * o.length));
      box.extend(o.center + Eigen::Vector3d(o.radius, o.radius, 0.5 * o.length));
      break;
    case ObstacleShape::Box:
      for (const auto& v : o.vertices()) box.extend(v);
      break;
    case ObstacleShape::Convex:
      // The hull's vertices are a subset of the points, so the points give the same bounds
      // without computing the hull (and without throwing on degenerate input).
      for (const auto& p : o.points) box.extend(p);
      break;
  }
  return box;
}

}  // namespace vleader
