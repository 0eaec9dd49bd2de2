#pragma once
// A convex polytope given by its hull: vertices, outward triangles and their planes (thesis 5.4:
// obstacles are convex polyhedra). The one place where a hull's planes, its signed distance and
// its inside test are computed; the hull itself comes from convex_hull.hpp (or, in the importers,
// from their own CGAL call).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "vleader/scene/surface_distance.hpp"

namespace vleader {

struct ConvexHull;

struct Polytope {
  /// [m] below this separation the direction (p - witness) is noise: the gradient is then the face
  /// normal (the distance field's GJK branch uses the same rule).
  static constexpr double kDirectionFloor = 1e-12;

  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< outward; triangles of zero area are dropped
  std::vector<Eigen::Vector3d> normals;       ///< unit, outward, one per triangle
  std::vector<double> offsets;                ///< n . x <= offset inside, one per triangle
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  ///< bounding box
  double area = 0.0;
  double volume = 0.0;

  Polytope() = default;
  /// `triangles` must be oriented outward (counter-clockwise seen from outside).
  Polytope(std::vector<Eigen::Vector3d> vertices, const std::vector<std::array<int, 3>>& triangles);
  explicit Polytope(const ConvexHull& hull);

  /// The face plane p is farthest in front of (inside: the least penetrated) and that signed
  /// plane distance: <= 0 inside, a lower bound of the distance outside.
  std::pair<std::size_t, double> farthestPlane(const Eigen::Vector3d& p) const;
  double planeDistance(const Eigen::Vector3d& p) const { return farthestPlane(p).second; }

  /// Exact signed distance. Inside, the least penetrated plane (exact for a convex solid);
  /// outside, the nearest point of the faces p is in front of (the nearest point of a convex
  /// solid lies on one of them). Cost: one pass over the planes, one over the visible triangles.
  SurfaceDistance signedDistance(const Eigen::Vector3d& p) const;

  /// d²(signed distance)/dp² at p, `at` = signedDistance(p) (or any exact nearest point): inside 0
  /// (the least penetrated plane); outside by the feature the witness lies on, from the face planes
  /// through it (within kOnFeature): one plane 0, two an edge, three or more a vertex
  /// (outsideDistanceHessian). A witness within kOnFeature of an edge counts as on it: there the
  /// distance is C¹ but not C² (the face's 0 meets the edge's curvature), either side is one-sided.
  static constexpr double kOnFeature = 1e-9;  // [m]
  Eigen::Matrix3d distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const;

  /// Euclidean distance to the solid (0 inside).
  double distance(const Eigen::Vector3d& p) const;

  /// p is inside or within `tolerance` of every face plane.
  bool contains(const Eigen::Vector3d& p, double tolerance = 0.0) const;
};

}  // namespace vleader
