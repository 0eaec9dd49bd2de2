// Convex polytopes: planes, signed distance and inside test (thesis 5.4).

#include "vleader/scene/polytope.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/triangle.hpp"

namespace vleader {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Polytope::Polytope(std::vector<Eigen::Vector3d> points, const std::vector<std::array<int, 3>>& faces)
    : vertices(std::move(points)) {
  if (vertices.empty()) return;
  min = max = vertices.front();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) {
    min = min.cwiseMin(v);
    max = max.cwiseMax(v);
    sum += v;
  }
  // Volume as tetrahedra from the centroid to each face: every term is positive for a convex hull.
  const Eigen::Vector3d centroid = sum / double(vertices.size());
  for (const auto& t : faces) {
    const Eigen::Vector3d& a = vertices[t[0]];
    const Eigen::Vector3d n = (vertices[t[1]] - a).cross(vertices[t[2]] - a);
    const double twice_area = n.norm();
    if (twice_area == 0.0) continue;  // a sliver (fanned coplanar points) carries no half-space
    triangles.push_back(t);
    normals.push_back(n / twice_area);
    offsets.push_back(normals.back().dot(a));
    area += 0.5 * twice_area;
    volume += (a - centroid).dot(normals.back()) * 0.5 * twice_area / 3.0;
  }
}

Polytope::Polytope(const ConvexHull& hull) : Polytope(hull.vertices, hull.triangles) {}

std::pair<std::size_t, double> Polytope::farthestPlane(const Eigen::Vector3d& p) const {
  std::size_t face = 0;
  double s = -kInf;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double si = normals[i].dot(p) - offsets[i];
    if (si > s) {
      s = si;
      face = i;
    }
  }
  return {face, s};
}

SurfaceDistance Polytope::signedDistance(const Eigen::Vector3d& p) const {
  const auto [face, s] = farthestPlane(p);
  SurfaceDistance r;
  if (normals.empty()) return r;
  if (s <= 0.0) {
    r.distance = s;
    r.witness = p - s * normals[face];
    r.gradient = normals[face];
    return r;
  }
  double best2 = kInf;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (normals[i].dot(p) - offsets[i] <= 0.0) continue;
    const auto& t = triangles[i];
    const Eigen::Vector3d w = closestPointOnTriangle(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    const double d2 = (p - w).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      r.witness = w;
    }
  }
  r.distance = std::sqrt(best2);
  const Eigen::Vector3d v = p - r.witness;
  r.gradient = r.distance > kDirectionFloor ? Eigen::Vector3d(v / r.distance) : normals[face];
  return r;
}

// The feature the witness lies on, from the distinct face planes through it (coplanar triangles
// of one face count once): 1 a face, 2 an edge along n1 × n2, 3 or more a vertex.
Eigen::Matrix3d Polytope::distanceHessian(const Eigen::Vector3d& p, const SurfaceDistance& at) const {
  (void)p;
  if (!(at.distance > kDirectionFloor)) return Eigen::Matrix3d::Zero();
  constexpr double kParallel = 1e-9;  // 1 − cos(angle) below which two normals are one plane
  const Eigen::Vector3d* n1 = nullptr;
  const Eigen::Vector3d* n2 = nullptr;
  bool vertex = false;
  for (std::size_t i = 0; i < normals.size() && !vertex; ++i) {
    const Eigen::Vector3d& n = normals[i];
    if (std::abs(n.dot(at.witness) - offsets[i]) > kOnFeature) continue;
    if (!n1 || 1.0 - n.dot(*n1) < kParallel) {
      if (!n1) n1 = &n;
    } else if (!n2 || 1.0 - n.dot(*n2) < kParallel) {
      if (!n2) n2 = &n;
    } else {
      vertex = true;
    }
  }
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  if (!vertex && n1 && !n2) return W;  // a face: the distance is its plane's, linear
  if (!vertex && n1 && n2) {
    const Eigen::Vector3d t = n1->cross(*n2).normalized();
    W = t * t.transpose();
  }
  return outsideDistanceHessian(at.gradient, W, at.distance);
}

double Polytope::distance(const Eigen::Vector3d& p) const {
  return std::max(0.0, signedDistance(p).distance);
}

bool Polytope::contains(const Eigen::Vector3d& p, double tolerance) const {
  return !normals.empty() && planeDistance(p) <= tolerance;
}

}  // namespace vleader
