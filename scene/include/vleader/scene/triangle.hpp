#pragma once
// The nearest point of a triangle (used by the distance field's narrow phase and by the
// importers' coverage check).

#include <Eigen/Core>

namespace vleader {

/// Closest point on triangle (a, b, c) to p, by p's Voronoi region (vertex, edge or face; Ericson,
/// Real-Time Collision Detection 5.1.5). A degenerate triangle gives a.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

}  // namespace vleader
