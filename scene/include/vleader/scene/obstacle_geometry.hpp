#pragma once
// One obstacle's solid prepared for distance queries: the table from an obstacle's shape to the
// class that measures it (thesis 5.4.1: the obstacle terms need the signed distance and its
// gradient). A new shape is one class (box.hpp, ball.hpp, cylinder.hpp, polytope.hpp) and one entry here.

#include <Eigen/Core>
#include <variant>

#include "vleader/scene/ball.hpp"
#include "vleader/scene/box.hpp"
#include "vleader/scene/cylinder.hpp"
#include "vleader/scene/obstacle.hpp"
#include "vleader/scene/polytope.hpp"
#include "vleader/scene/surface_distance.hpp"

namespace vleader {

class ObstacleGeometry {
 public:
  /// Throws std::invalid_argument for non-finite or non-positive dimensions and for points whose
  /// hull has no volume (a convex obstacle's hull is computed here).
  explicit ObstacleGeometry(const Obstacle& o);
  /// A convex obstacle whose hull the caller has already computed.
  explicit ObstacleGeometry(Polytope hull) : solid_(std::move(hull)) {}

  SurfaceDistance signedDistance(const Eigen::Vector3d& p) const;
  /// The signed distance's Hessian at p given its result `at` there (each solid's distanceHessian).
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

  /// The hull of a convex obstacle; nullptr for the other shapes.
  const Polytope* polytope() const { return std::get_if<Polytope>(&solid_); }
  /// The box of a box obstacle; nullptr for the other shapes.
  const OrientedBox* box() const { return std::get_if<OrientedBox>(&solid_); }

 private:
  std::variant<Polytope, OrientedBox, Ball, UprightCylinder> solid_;
};

}  // namespace vleader
