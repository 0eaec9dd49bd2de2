#pragma once
// Convex polygons in a plane: the 2D hull of a point set and its area (render's top-view outlines,
// the importers' test that a planar patch is convex).

#include <Eigen/Core>
#include <vector>

namespace vleader {

/// Andrew's monotone chain: the hull's corners counter-clockwise, collinear points dropped. Fewer
/// than 3 points come back sorted (by x, then y).
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);

/// Area of a simple polygon (shoelace formula); 0 for fewer than 3 corners.
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace vleader
