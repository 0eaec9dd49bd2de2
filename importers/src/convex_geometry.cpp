#include "convex_geometry.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Dense>
#include <limits>

namespace vleader::importers_detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
}  // namespace

double Polytope::planeDistance(const Eigen::Vector3d& p) const {
  double d = -std::numeric_limits<double>::infinity();
  for (const auto& pl : planes) d = std::max(d, pl.head<3>().dot(p) + pl[3]);
  return d;
}

double Polytope::distance(const Eigen::Vector3d& p) const {
  if (planeDistance(p) <= 0.0) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : triangles) {
    const Eigen::Vector3d q = closestPointOnTriangle(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    best = std::min(best, (q - p).squaredNorm());
  }
  return std::sqrt(best);
}

std::optional<Polytope> convexHull(const std::vector<Eigen::Vector3d>& points, double flat_tolerance) {
  if (points.size() < 4) return std::nullopt;
  // Thickness along the smallest principal direction: CGAL would return a flat polygon for
  // coplanar points, which is no volume to fly around.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d axis = es.eigenvectors().col(0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : points) {
    const double s = axis.dot(p - mean);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  if (hi - lo <= flat_tolerance) return std::nullopt;

  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  Mesh mesh;
  CGAL::convex_hull_3(pts.begin(), pts.end(), mesh);
  if (mesh.number_of_faces() < 4) return std::nullopt;

  Polytope h;
  std::vector<int> index(mesh.number_of_vertices(), -1);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = int(h.vertices.size());
    const auto& p = mesh.point(v);
    h.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  const Eigen::Vector3d c = [&] {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (const auto& v : h.vertices) s += v;
    return Eigen::Vector3d(s / double(h.vertices.size()));
  }();
  h.min = h.max = h.vertices[0];
  for (const auto& v : h.vertices) {
    h.min = h.min.cwiseMin(v);
    h.max = h.max.cwiseMax(v);
  }
  for (auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) tri[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) continue;
    const Eigen::Vector3d &a = h.vertices[tri[0]], &b = h.vertices[tri[1]], &cc = h.vertices[tri[2]];
    Eigen::Vector3d n = (b - a).cross(cc - a);
    const double twice_area = n.norm();
    if (twice_area <= 0.0) continue;
    n /= twice_area;
    if (n.dot(a - c) < 0.0) {  // orient outward whatever CGAL chose
      n = -n;
      std::swap(tri[1], tri[2]);
    }
    h.area += 0.5 * twice_area;
    h.volume += (a - c).dot(n) * 0.5 * twice_area / 3.0;
    h.triangles.push_back(tri);
    h.planes.emplace_back(n.x(), n.y(), n.z(), -n.dot(a));
  }
  // Slivers of a decomposition: the scene (and the map loader) reject hulls this thin.
  const double diag = (h.max - h.min).norm();
  if (h.triangles.size() < 4 || !(h.volume > 1e-8 * diag * diag * diag)) return std::nullopt;
  return h;
}

}  // namespace vleader::importers_detail
