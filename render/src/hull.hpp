#pragma once
// A small incremental 3D convex hull for drawing obstacles (render must not wait for, or depend
// on, the scene module's CGAL hull: its other triangulation of coplanar faces reorders the
// translucent faces and changes every 3D figure, up to 87 of 255 per channel in the office's):
// triangles plus the "feature" edges between non-coplanar faces, so a box shows its 12 edges and
// no triangulation diagonals. Boxes' corners come from the scene's OrientedBox.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "vleader/scene/obstacle.hpp"

namespace vleader::render::detail {

struct DrawHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< outward (counter-clockwise seen from outside)
  std::vector<Eigen::Vector3d> normals;       ///< per triangle, unit
  struct Edge {
    int a, b;                 ///< vertex indices
    int face0, face1;         ///< adjacent triangles
    bool silhouette = false;  ///< on a round surface: drawn only where it outlines it (one face seen)
  };
  std::vector<Edge> edges;  ///< feature edges (and a round solid's silhouette candidates) only
};

/// Hull of a point set; empty when the points span no volume.
DrawHull convexHull(const std::vector<Eigen::Vector3d>& points);

/// The drawable hull of an obstacle: box corners from centre/size/yaw, convex point sets, spheres
/// as a tessellated ball (`segments` around), cylinders as a prism of 2 × `segments` sides whose
/// rims are edges and whose side edges are silhouettes.
DrawHull obstacleHull(const Obstacle& o, int segments = 24);

}  // namespace vleader::render::detail
