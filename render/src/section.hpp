#pragma once
// Sections of the drawn obstacles: a hull cut to a box (the 3D view's cutaway above a flight and
// its frame around it) and the outline of a hull within a height band seen from above (top views
// at flight height, the map slice), so lintels, floors and ceilings outside the band neither hide
// a door nor cover the view.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "hull.hpp"

namespace vleader::render::detail {

/// An axis-aligned box; an infinite bound leaves that side open.
struct ClipBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(1e300);
};

/// The hull cut to `box` (convex ∩ box is convex: the hull of the corners inside and of the
/// edges' crossings of each face plane). The hull itself when it lies inside; empty (no vertices)
/// when nothing of it is.
DrawHull clipHull(const DrawHull& hull, const ClipBox& box);

/// The obstacle's drawable hull cut to `box`; an upright cylinder cut only in height stays a
/// cylinder (its round side keeps silhouette edges, not 48 feature lines). Empty when outside.
DrawHull clippedObstacleHull(const Obstacle& o, const DrawHull& hull, const ClipBox& box);

/// Counter-clockwise outline, seen from above, of the part of an obstacle with
/// z_lo <= z <= z_hi (z_lo == z_hi: the section with that plane). Empty when no part is.
std::vector<Eigen::Vector2d> bandOutline(const Obstacle& o, const DrawHull& hull, double z_lo, double z_hi);

}  // namespace vleader::render::detail
