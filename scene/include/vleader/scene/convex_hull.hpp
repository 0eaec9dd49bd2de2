#pragma once
// Convex hull of a point set (CGAL convex_hull_3 behind this header).

#include <Eigen/Core>
#include <array>
#include <vector>

namespace vleader {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;        ///< hull vertices only
  std::vector<std::array<int, 3>> triangles;    ///< outward-oriented (counter-clockwise seen from outside)
  double volume() const;  ///< its planes, distance and inside test: Polytope (polytope.hpp)
};

/// Throws InputError-free std::invalid_argument when the points are fewer than 4 or (nearly)
/// coplanar/collinear: callers that read files wrap it with the file and key.
ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace vleader
