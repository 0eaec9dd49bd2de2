#pragma once
// Internal: the importers' hull of a point set (CGAL, with their own flatness and sliver rules);
// its planes, distances and inside test are the scene's Polytope.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "vleader/scene/polytope.hpp"
#include "vleader/scene/triangle.hpp"

namespace vleader::importers_detail {

using vleader::Polytope;  // scene/polytope.hpp

/// The hull (CGAL convex_hull_3); nullopt when the points span less than 3 dimensions
/// (thinner than `flat_tolerance`).
std::optional<Polytope> convexHull(const std::vector<Eigen::Vector3d>& points, double flat_tolerance = 1e-9);

using vleader::closestPointOnTriangle;  // scene/triangle.hpp

}  // namespace vleader::importers_detail
