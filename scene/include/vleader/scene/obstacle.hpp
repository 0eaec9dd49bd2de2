#pragma once
// Obstacles of the map (thesis 4.6, 5.4): convex polyhedra (any point set -> its hull; the
// thesis' 8-point boxes are one case), boxes, spheres and upright cylinders. Each may be unknown
// to the planners until it is discovered (thesis 6.2). Their geometry: obstacle_geometry.hpp.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace vleader {

enum class ObstacleShape { Convex, Box, Sphere, Cylinder };

const char* toString(ObstacleShape shape);

struct Obstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::Convex;

  /// Convex: the points whose hull is the obstacle (at least 4, not coplanar).
  std::vector<Eigen::Vector3d> points;

  /// Box: centre, full edge lengths and yaw about +Z. Sphere: centre and radius. Cylinder (axis
  /// along +Z, as Gazebo's <cylinder>): the centre of its axis, radius and length (full height).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double radius = 0.0;
  double length = 0.0;

  /// Discovery (thesis 6.2): known from the start when both are empty.
  std::optional<double> discovered_at;      ///< simulated time [s]
  std::optional<double> discovered_within;  ///< sensing range [m] from any robot

  bool knownFromStart() const { return !discovered_at && !discovered_within; }

  /// The obstacle's vertices for drawing and for FCL (the 8 corners for a box). Empty for the round
  /// solids (sphere, cylinder): they have none; they are drawn and measured from their parameters.
  std::vector<Eigen::Vector3d> vertices() const;
};

Obstacle makeBox(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw = 0.0);
Obstacle makeSphere(std::string name, const Eigen::Vector3d& center, double radius);
Obstacle makeCylinder(std::string name, const Eigen::Vector3d& center, double radius, double length);
Obstacle makeConvex(std::string name, std::vector<Eigen::Vector3d> points);

/// Axis-aligned bounds of an obstacle.
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& o) {
    extend(o.min);
    extend(o.max);
  }
  bool empty() const { return (min.array() > max.array()).any(); }
};
Aabb bounds(const Obstacle& o);

}  // namespace vleader
