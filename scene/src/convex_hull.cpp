// Convex hull of a point set (thesis 5.4: obstacles are convex polyhedra given by points).
// CGAL convex_hull_3 with exact predicates does the combinatorics; degenerate input is rejected
// before CGAL sees it, because CGAL would return a flat (zero-volume) mesh for it.

#include <algorithm>
#include "vleader/scene/convex_hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace vleader {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Hulls thinner than this fraction of their bounding-box diagonal cubed are treated as flat:
// the planes of their faces would be ill-conditioned for the distance queries. A 1 m plate
// 1 mm thick is ~3.5e-4, far above it.
constexpr double kRelativeVolumeFloor = 1e-10;

std::string describe(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/// Indices of four affinely independent points, decided with exact predicates; throws otherwise.
void requireFullDimension(const std::vector<Point>& pts) {
  const std::size_t n = pts.size();
  std::size_t i1 = 1;
  while (i1 < n && pts[i1] == pts[0]) ++i1;
  if (i1 == n) throw std::invalid_argument("convex hull: all points coincide");
  std::size_t i2 = i1 + 1;
  while (i2 < n && CGAL::collinear(pts[0], pts[i1], pts[i2])) ++i2;
  if (i2 == n) throw std::invalid_argument("convex hull: the points are collinear (the hull has no volume)");
  std::size_t i3 = i2 + 1;
  while (i3 < n && CGAL::coplanar(pts[0], pts[i1], pts[i2], pts[i3])) ++i3;
  if (i3 == n) throw std::invalid_argument("convex hull: the points are coplanar (the hull has no volume)");
}

// CGAL's vertex and face order depends on the run (the same points gave a different order when
// only the length of an output path changed, so scene.json and figures differed): vertices are
// sorted lexicographically, each triangle starts at its smallest index (orientation kept), and
// the triangles are sorted.
void canonicalise(ConvexHull& hull) {
  const int n = static_cast<int>(hull.vertices.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  auto less = [&](int a, int b) {
    const Eigen::Vector3d& p = hull.vertices[a];
    const Eigen::Vector3d& q = hull.vertices[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rank(n);
  std::vector<Eigen::Vector3d> sorted(n);
  for (int k = 0; k < n; ++k) {
    rank[order[k]] = k;
    sorted[k] = hull.vertices[order[k]];
  }
  hull.vertices = std::move(sorted);
  for (auto& t : hull.triangles) {
    for (auto& v : t) v = rank[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(hull.triangles.begin(), hull.triangles.end());
}

}  // namespace

ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw std::invalid_argument("convex hull: needs at least 4 points, got " + std::to_string(points.size()));
  }
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("convex hull: point " + std::to_string(i) + " is not finite " +
                                  describe(points[i]));
    }
    pts.emplace_back(points[i].x(), points[i].y(), points[i].z());
  }
  requireFullDimension(pts);

  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);

  ConvexHull hull;
  std::unordered_map<std::uint32_t, int> index;  // mesh vertex -> hull vertex
  hull.vertices.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    index[static_cast<std::uint32_t>(v)] = static_cast<int>(hull.vertices.size());
    hull.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  // CGAL orients the faces of the hull outward, counter-clockwise seen from outside; faces with
  // more than three vertices (coplanar input points) are fanned, which keeps that orientation.
  hull.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::vector<int> ring;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      ring.push_back(index.at(static_cast<std::uint32_t>(v)));
    }
    for (std::size_t k = 1; k + 1 < ring.size(); ++k)
      hull.triangles.push_back({ring[0], ring[k], ring[k + 1]});
  }

  canonicalise(hull);
  Eigen::Vector3d lo = hull.vertices.front(), hi = hull.vertices.front();
  for (const auto& v : hull.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diag = (hi - lo).norm();
  const double vol = hull.volume();
  if (!(vol > kRelativeVolumeFloor * diag * diag * diag)) {
    throw std::invalid_argument("convex hull: the points are nearly coplanar (volume " + std::to_string(vol) +
                                " m^3 for a bounding-box diagonal of " + std::to_string(diag) + " m)");
  }
  return hull;
}

double ConvexHull::volume() const {
  if (vertices.empty()) return 0.0;
  // Sum of tetrahedra (o, a, b, c) over the outward triangles; o = a vertex keeps the terms small.
  const Eigen::Vector3d& o = vertices.front();
  double six_v = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]] - o, b = vertices[t[1]] - o, c = vertices[t[2]] - o;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace vleader
