#include "section.hpp"

#include <algorithm>
#include <cmath>

#include "vleader/common/constants.hpp"
#include "vleader/scene/polygon.hpp"

namespace vleader::render::detail {
namespace {

using V = Eigen::Vector3d;

// The points where the hull's triangle edges cross the plane x[dim] = v (triangle diagonals cross
// inside a face, so their points lie in the section too and change nothing).
std::vector<V> crossings(const DrawHull& h, int dim, double v) {
  std::vector<V> out;
  for (const auto& t : h.triangles)
    for (int k = 0; k < 3; ++k) {
      const V& a = h.vertices[t[k]];
      const V& b = h.vertices[t[(k + 1) % 3]];
      const double da = a[dim] - v, db = b[dim] - v;
      if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
  return out;
}

// One face of the box: keeps the side with sign * (x[dim] - v) <= 0.
DrawHull clipPlane(const DrawHull& h, int dim, double v, double sign) {
  bool any_out = false, any_in = false;
  for (const auto& p : h.vertices) (sign * (p[dim] - v) > 0 ? any_out : any_in) = true;
  if (!any_out) return h;
  if (!any_in) return {};
  std::vector<V> pts = crossings(h, dim, v);
  for (const auto& p : h.vertices)
    if (sign * (p[dim] - v) <= 0) pts.push_back(p);
  for (auto& p : pts) p[dim] = sign * (p[dim] - v) > 0 ? v : p[dim];
  return convexHull(pts);
}

}  // namespace

DrawHull clipHull(const DrawHull& hull, const ClipBox& box) {
  DrawHull h = hull;
  for (int dim = 0; dim < 3 && !h.vertices.empty(); ++dim) {
    if (box.lo[dim] > -1e299) h = clipPlane(h, dim, box.lo[dim], -1);
    if (!h.vertices.empty() && box.hi[dim] < 1e299) h = clipPlane(h, dim, box.hi[dim], 1);
  }
  return h;
}

DrawHull clippedObstacleHull(const Obstacle& o, const DrawHull& hull, const ClipBox& box) {
  if (o.shape == ObstacleShape::Cylinder) {
    const Aabb b = bounds(o);
    const bool inside_xy = (b.min.head<2>().array() >= box.lo.head<2>().array()).all() &&
                           (b.max.head<2>().array() <= box.hi.head<2>().array()).all();
    if (inside_xy) {
      const double z0 = std::max(b.min.z(), box.lo.z()), z1 = std::min(b.max.z(), box.hi.z());
      if (z1 <= z0) return {};
      if (z0 == b.min.z() && z1 == b.max.z()) return hull;
      Obstacle cut = o;
      cut.center.z() = (z0 + z1) / 2;
      cut.length = z1 - z0;
      return obstacleHull(cut);
    }
  }
  return clipHull(hull, box);
}

std::vector<Eigen::Vector2d> bandOutline(const Obstacle& o, const DrawHull& hull, double z_lo, double z_hi) {
  const Aabb b = bounds(o);
  if (b.empty() || b.max.z() < z_lo || b.min.z() > z_hi) return {};
  if (o.shape == ObstacleShape::Sphere || o.shape == ObstacleShape::Cylinder) {
    double r = o.radius;
    if (o.shape == ObstacleShape::Sphere) {
      // The widest circle of the ball within the band: at the band's height nearest the centre.
      const double dz = std::max({0.0, z_lo - o.center.z(), o.center.z() - z_hi});
      r = std::sqrt(std::max(0.0, o.radius * o.radius - dz * dz));
    }
    std::vector<Eigen::Vector2d> c;
    for (int i = 0; i < 64; ++i) {
      const double a = 2 * kPi * i / 64;
      c.push_back(o.center.head<2>() + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return c;
  }
  std::vector<Eigen::Vector2d> pts;
  for (const auto& v : hull.vertices)
    if (v.z() >= z_lo && v.z() <= z_hi) pts.push_back(v.head<2>());
  for (const double z : {z_lo, z_hi}) {
    for (const auto& p : crossings(hull, 2, z)) pts.push_back(p.head<2>());
    if (z_lo == z_hi) break;
  }
  return convexHull2d(pts);
}

}  // namespace vleader::render::detail
