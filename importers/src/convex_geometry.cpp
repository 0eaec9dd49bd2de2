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

  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> index(mesh.number_of_vertices(), -1);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = int(vertices.size());
    const auto& p = mesh.point(v);
    vertices.emplace_back(p.x(), p.y(), p.z());
  }
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) c += v;
  c /= double(vertices.size());
  std::vector<std::array<int, 3>> triangles;
  for (auto f : mesh.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) tri[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) continue;
    const Eigen::Vector3d &a = vertices[tri[0]], &b = vertices[tri[1]], &cc = vertices[tri[2]];
    if ((b - a).cross(cc - a).dot(a - c) < 0.0) std::swap(tri[1], tri[2]);  // outward whatever CGAL chose
    triangles.push_back(tri);
  }
  Polytope h(std::move(vertices), triangles);
  // Slivers of a decomposition: the scene (and the map loader) reject hulls this thin.
  const double diag = (h.max - h.min).norm();
  if (h.triangles.size() < 4 || !(h.volume > 1e-8 * diag * diag * diag)) return std::nullopt;
  return h;
}

}  // namespace vleader::importers_detail
