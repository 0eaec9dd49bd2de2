#pragma once
// Internal: convex polytopes (hull, planes, distances) used by the pipeline and the coverage check.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "vleader/scene/triangle.hpp"

namespace vleader::importers_detail {

struct Polytope {
  std::vector<Eigen::Vector3d> vertices;      ///< hull vertices
  std::vector<std::array<int, 3>> triangles;  ///< outward oriented
  std::vector<Eigen::Vector4d> planes;        ///< (n, -n·p0), n unit and outward, one per triangle
  Eigen::Vector3d min, max;                   ///< bounding box
  double area = 0.0;
  double volume = 0.0;

  /// Max signed plane distance: <= 0 inside; a lower bound of the distance outside.
  double planeDistance(const Eigen::Vector3d& p) const;
  /// Euclidean distance to the solid (0 inside).
  double distance(const Eigen::Vector3d& p) const;
};

/// The hull (CGAL convex_hull_3); nullopt when the points span less than 3 dimensions
/// (thinner than `flat_tolerance`).
std::optional<Polytope> convexHull(const std::vector<Eigen::Vector3d>& points, double flat_tolerance = 1e-9);

using vleader::closestPointOnTriangle;  // scene/triangle.hpp

}  // namespace vleader::importers_detail
