#include "hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include "vleader/common/constants.hpp"
#include "vleader/scene/box.hpp"

namespace vleader::render::detail {
namespace {

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d n;
  double d;
  bool alive = true;
};

Face makeFace(const std::vector<Eigen::Vector3d>& p, int a, int b, int c) {
  Face f{{a, b, c}, (p[b] - p[a]).cross(p[c] - p[a]), 0.0};
  const double len = f.n.norm();
  if (len > 0) f.n /= len;
  f.d = f.n.dot(p[a]);
  return f;
}

// Points closer than eps to an earlier one dropped (the order kept, so the result is
// deterministic).
std::vector<Eigen::Vector3d> distinctPoints(const std::vector<Eigen::Vector3d>& input, double eps) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& q : input) {
    bool dup = false;
    for (const auto& r : p)
      if ((q - r).norm() <= eps) dup = true;
    if (!dup) p.push_back(q);
  }
  return p;
}

// The initial tetrahedron: two far points, the farthest from their line, the farthest from that
// plane; false when the points are (nearly) collinear or coplanar.
bool initialTetrahedron(const std::vector<Eigen::Vector3d>& p, double eps, std::array<int, 4>& t) {
  int i0 = 0, i1 = 0;
  for (int i = 0; i < int(p.size()); ++i)
    if ((p[i] - p[0]).norm() > (p[i1] - p[0]).norm()) i1 = i;
  for (int i = 0; i < int(p.size()); ++i)
    if ((p[i] - p[i1]).norm() > (p[i0] - p[i1]).norm()) i0 = i;
  const Eigen::Vector3d dir = (p[i1] - p[i0]).normalized();
  int i2 = -1;
  double best = eps * 10;
  for (int i = 0; i < int(p.size()); ++i) {
    const double dist = ((p[i] - p[i0]) - dir * dir.dot(p[i] - p[i0])).norm();
    if (dist > best) best = dist, i2 = i;
  }
  if (i2 < 0) return false;
  const Eigen::Vector3d n = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  int i3 = -1;
  best = eps * 10;
  for (int i = 0; i < int(p.size()); ++i) {
    const double dist = std::abs(n.dot(p[i] - p[i0]));
    if (dist > best) best = dist, i3 = i;
  }
  if (i3 < 0) return false;
  t = {i0, i1, i2, i3};
  return true;
}

// Incremental hull: each further point outside some face replaces the faces it sees by a fan
// from their horizon (the directed edges of visible faces whose reverse is not among them).
std::vector<Face> hullFaces(const std::vector<Eigen::Vector3d>& p, const std::array<int, 4>& t, double tol) {
  std::vector<Face> faces;
  const Eigen::Vector3d centroid = (p[t[0]] + p[t[1]] + p[t[2]] + p[t[3]]) / 4.0;
  auto add = [&](int a, int b, int c) {
    Face f = makeFace(p, a, b, c);
    if (f.n.dot(centroid) - f.d > 0) f = makeFace(p, a, c, b);
    faces.push_back(f);
  };
  add(t[0], t[1], t[2]);
  add(t[0], t[1], t[3]);
  add(t[0], t[2], t[3]);
  add(t[1], t[2], t[3]);
  for (int i = 0; i < int(p.size()); ++i) {
    if (std::find(t.begin(), t.end(), i) != t.end()) continue;
    std::vector<int> visible;
    for (int f = 0; f < int(faces.size()); ++f)
      if (faces[f].alive && faces[f].n.dot(p[i]) - faces[f].d > tol) visible.push_back(f);
    if (visible.empty()) continue;
    std::map<std::pair<int, int>, int> vis_edges;
    for (int f : visible)
      for (int k = 0; k < 3; ++k) vis_edges[{faces[f].v[k], faces[f].v[(k + 1) % 3]}] = f;
    for (int f : visible) faces[f].alive = false;
    for (const auto& [e, f] : vis_edges) {
      if (vis_edges.count({e.second, e.first})) continue;
      faces.push_back(makeFace(p, e.first, e.second, i));
    }
  }
  return faces;
}

// The live faces with only their vertices, and the feature edges between faces that are not
// coplanar (the edges a figure draws).
DrawHull compactHull(const std::vector<Eigen::Vector3d>& p, const std::vector<Face>& faces) {
  DrawHull out;
  std::vector<int> remap(p.size(), -1);
  for (const auto& f : faces) {
    if (!f.alive) continue;
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      if (remap[f.v[k]] < 0) {
        remap[f.v[k]] = int(out.vertices.size());
        out.vertices.push_back(p[f.v[k]]);
      }
      t[k] = remap[f.v[k]];
    }
    out.triangles.push_back(t);
    out.normals.push_back(f.n);
  }
  std::map<std::pair<int, int>, int> owner;
  for (int f = 0; f < int(out.triangles.size()); ++f)
    for (int k = 0; k < 3; ++k) owner[{out.triangles[f][k], out.triangles[f][(k + 1) % 3]}] = f;
  for (const auto& [e, f] : owner) {
    if (e.first > e.second) continue;
    const auto it = owner.find({e.second, e.first});
    if (it == owner.end()) continue;
    if (out.normals[f].dot(out.normals[it->second]) < 1.0 - 1e-6)
      out.edges.push_back({e.first, e.second, f, it->second});
  }
  return out;
}

DrawHull ballMesh(const Obstacle& o, int segments) {
  // A UV sphere with no feature edges: its outline comes from shading, not lines.
  DrawHull h;
  const int rings = std::max(4, segments / 2);
  h.vertices.push_back(o.center + Eigen::Vector3d(0, 0, -o.radius));
  for (int r = 1; r < rings; ++r) {
    const double phi = -kPi / 2 + kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double th = 2 * kPi * s / segments;
      h.vertices.push_back(o.center + o.radius * Eigen::Vector3d(std::cos(phi) * std::cos(th),
                                                                 std::cos(phi) * std::sin(th),
                                                                 std::sin(phi)));
    }
  }
  h.vertices.push_back(o.center + Eigen::Vector3d(0, 0, o.radius));
  const int top = int(h.vertices.size()) - 1;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) h.triangles.push_back({0, ring(1, s + 1), ring(1, s)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      h.triangles.push_back({ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
      h.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
    }
  for (int s = 0; s < segments; ++s)
    h.triangles.push_back({top, ring(rings - 1, s), ring(rings - 1, s + 1)});
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d c = (h.vertices[t[0]] + h.vertices[t[1]] + h.vertices[t[2]]) / 3.0;
    h.normals.push_back((c - o.center).normalized());
  }
  return h;
}

// An upright cylinder as an n-sided prism: side quads (two triangles, the normal of the facet's
// middle), a fan on each cap. The rims are feature edges; the side edges are drawn only where
// they outline the side, so the figure shows a round pillar, not a polygonal one.
DrawHull cylinderMesh(const Obstacle& o, int n) {
  DrawHull h;
  const double half = 0.5 * o.length;
  for (int k = 0; k < 2; ++k)
    for (int s = 0; s < n; ++s) {
      const double th = 2 * kPi * s / n;
      h.vertices.push_back(o.center + Eigen::Vector3d(o.radius * std::cos(th), o.radius * std::sin(th),
                                                      k ? half : -half));
    }
  h.vertices.push_back(o.center - Eigen::Vector3d(0, 0, half));
  h.vertices.push_back(o.center + Eigen::Vector3d(0, 0, half));
  const int bottom = 2 * n, top = 2 * n + 1;
  auto b = [n](int s) { return s % n; };
  auto t = [n](int s) { return n + s % n; };
  // Triangles 2s, 2s+1: the side quad s; 2n + s: the bottom fan; 3n + s: the top fan.
  for (int s = 0; s < n; ++s) {
    const double mid = 2 * kPi * (s + 0.5) / n;
    const Eigen::Vector3d radial(std::cos(mid), std::sin(mid), 0.0);
    h.triangles.push_back({b(s), b(s + 1), t(s + 1)});
    h.triangles.push_back({b(s), t(s + 1), t(s)});
    h.normals.insert(h.normals.end(), {radial, radial});
  }
  for (int s = 0; s < n; ++s) {
    h.triangles.push_back({bottom, b(s + 1), b(s)});
    h.normals.push_back(-Eigen::Vector3d::UnitZ());
  }
  for (int s = 0; s < n; ++s) {
    h.triangles.push_back({top, t(s), t(s + 1)});
    h.normals.push_back(Eigen::Vector3d::UnitZ());
  }
  for (int s = 0; s < n; ++s) {
    h.edges.push_back({b(s), b(s + 1), 2 * s, 2 * n + s});
    h.edges.push_back({t(s), t(s + 1), 2 * s + 1, 3 * n + s});
    h.edges.push_back({b(s), t(s), 2 * ((s + n - 1) % n), 2 * s + 1, true});
  }
  return h;
}

}  // namespace

DrawHull convexHull(const std::vector<Eigen::Vector3d>& input) {
  if (input.size() < 4) return {};
  Eigen::Vector3d lo = input[0], hi = input[0];
  for (const auto& q : input) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double eps = std::max(1e-9, 1e-9 * (hi - lo).norm());
  const std::vector<Eigen::Vector3d> p = distinctPoints(input, eps);
  std::array<int, 4> t;
  if (p.size() < 4 || !initialTetrahedron(p, eps, t)) return {};
  return compactHull(p, hullFaces(p, t, std::max(eps, 1e-7 * (hi - lo).norm())));
}

DrawHull obstacleHull(const Obstacle& o, int segments) {
  switch (o.shape) {
    case ObstacleShape::Convex:
      return convexHull(o.points);
    case ObstacleShape::Box:
      return convexHull(OrientedBox(o.center, o.size, o.yaw).corners());
    case ObstacleShape::Sphere:
      return ballMesh(o, segments);
    case ObstacleShape::Cylinder:
      return cylinderMesh(o, 2 * segments);
  }
  return {};
}

}  // namespace vleader::render::detail
