// Signed distance to the known obstacles (thesis 5.4.1: GJK; docs/architecture.md).
//
// Broad phase: FCL's dynamic AABB tree over every obstacle. Narrow phase per obstacle:
//  - box, sphere and cylinder: closed form (exact, and cheaper than GJK);
//  - convex hull, query point outside: for hulls of up to kExactFaceLimit triangles, the nearest
//    point of the faces visible from the point (exact, ~5× faster than GJK for the 12-triangle slabs
//    of imported maps); for larger hulls FCL GJK (libccd) against a probe sphere of negligible radius;
//  - convex hull, query point inside: the least-penetrated face plane, which is exact for a point
//    in a convex polytope and avoids EPA (slow, ~1e-3 m error at FCL's default tolerance, and the
//    Debian libfcl assert trap on overlap, docs/dependencies.md).
// A sphere of radius r is the point's Minkowski sum with a ball, so its signed surface distance is
// the centre's signed distance minus r, with the same witness and gradient.

#include "vleader/scene/distance_field.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "vleader/scene/box.hpp"
#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/obstacle_geometry.hpp"
#include "vleader/scene/polytope.hpp"

namespace vleader {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Radius of the probe sphere FCL's GJK sees for a point; added back to its distance. Small
// against the 1e-6 m accuracy target, large enough for libccd's support function.
constexpr double kProbeRadius = 1e-9;

// GJK stopping tolerance: FCL's default 1e-6 gives sphere-convex errors up to ~1e-3 m with
// libccd, 1e-9 gives ~1e-6 m for ~30 % more time (docs/dependencies.md).
constexpr double kGjkTolerance = 1e-9;

// Hulls with at most this many triangles are measured face by face (exact); larger ones by GJK,
// whose cost grows with the number of vertices more slowly.
constexpr std::size_t kExactFaceLimit = 48;

/// One obstacle prepared for queries: its solid, and its FCL object for the broad phase (and
/// for GJK on large hulls).
struct Body {
  ObstacleGeometry geometry;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

// GJK's distance is accurate to ~1e-9 m but its witness can slide ~4e-6 m along the surface (libccd's
// barycentric step), which would show in the gradient. The exact witness is the projection of p onto
// the face or edge GJK landed on: take the planes through the GJK witness and, when they are one or two
// distinct planes, project onto them. The projection is kept only if it is on the hull and not
// farther than GJK's answer, so a wrong guess can never make the result worse.
void polishWitness(const Polytope& b, const Eigen::Vector3d& p, SurfaceDistance& r) {
  constexpr double kOnPlane = 1e-7;   // the GJK witness is on its planes to ~1e-14 m
  constexpr double kParallel = 1e-9;  // 1 - cos(angle) below which two face normals are one plane
  constexpr double kOnHull = 1e-9;
  const Eigen::Vector3d* n1 = nullptr;
  const Eigen::Vector3d* n2 = nullptr;
  double d1 = 0.0, d2 = 0.0;
  for (std::size_t i = 0; i < b.normals.size(); ++i) {
    const Eigen::Vector3d& n = b.normals[i];
    if (std::abs(n.dot(r.witness) - b.offsets[i]) > kOnPlane) continue;
    if (!n1 || 1.0 - n.dot(*n1) < kParallel) {
      if (!n1) n1 = &n, d1 = b.offsets[i];
      continue;
    }
    if (!n2 || 1.0 - n.dot(*n2) < kParallel) {
      if (!n2) n2 = &n, d2 = b.offsets[i];
      continue;
    }
    return;  // three or more planes: a vertex, where GJK's answer is already exact enough
  }
  if (!n1) return;
  Eigen::Vector3d w;
  if (!n2) {
    w = p - (n1->dot(p) - d1) * *n1;
  } else {
    // Nearest point to p on the line {n1.x = d1, n2.x = d2}: p minus a combination of n1, n2.
    const double c = n1->dot(*n2);
    const double det = 1.0 - c * c;
    if (det < 1e-12) return;
    const double e1 = n1->dot(p) - d1, e2 = n2->dot(p) - d2;
    const double a1 = (e1 - c * e2) / det, a2 = (e2 - c * e1) / det;
    w = p - a1 * *n1 - a2 * *n2;
  }
  for (std::size_t i = 0; i < b.normals.size(); ++i) {
    if (b.normals[i].dot(w) - b.offsets[i] > kOnHull) return;
  }
  const double d = (p - w).norm();
  if (d > r.distance + kOnHull) return;
  r.witness = w;
  r.distance = d;
}

// A hull with more than kExactFaceLimit triangles and p outside it: FCL GJK against a probe sphere.
SurfaceDistance gjkDistance(const Body& b, const Polytope& hull, std::size_t face, const Eigen::Vector3d& p) {
  SurfaceDistance r;
  // Outside: GJK between the hull and a probe sphere. The probe is a local object, so concurrent
  // queries share nothing mutable; the solver is created inside fcl::distance per call.
  static const auto probe = std::make_shared<fcl::Sphered>(kProbeRadius);
  const fcl::CollisionObjectd query(probe, fcl::Transform3d(Eigen::Translation3d(p)));
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = true;  // the probe may touch the surface: never GST_INDEP on overlap
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = kGjkTolerance;
  fcl::DistanceResultd result;
  fcl::distance(b.object.get(), &query, request, result);

  r.witness = result.nearest_points[0];
  r.distance = result.min_distance + kProbeRadius;
  polishWitness(hull, p, r);
  const Eigen::Vector3d v = p - r.witness;
  const double n = v.norm();
  r.gradient = n > Polytope::kDirectionFloor ? Eigen::Vector3d(v / n) : hull.normals[face];
  return r;
}

// Closed forms and small hulls: the solid's own exact distance; large hulls outside: GJK, whose
// cost grows with the number of vertices more slowly than the face pass.
SurfaceDistance pointDistance(const Body& b, const Eigen::Vector3d& p) {
  const Polytope* hull = b.geometry.polytope();
  if (!hull || hull->triangles.size() <= kExactFaceLimit) return b.geometry.signedDistance(p);
  const auto [face, s] = hull->farthestPlane(p);
  if (s <= 0.0) return hull->signedDistance(p);
  return gjkDistance(b, *hull, face, p);
}

// FCL's copy of a hull, every triangle kept (GJK walks the vertices, the faces only bound it).
std::shared_ptr<fcl::Convexd> fclConvex(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(hull.triangles.size() * 4);
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
}

// The solid and the FCL geometry that bounds it in the broad phase (closed forms for boxes,
// spheres and cylinders; the hull for GJK).
Body makeBody(const Obstacle& o, int index) {
  std::optional<ObstacleGeometry> geometry;
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  try {
    switch (o.shape) {
      case ObstacleShape::Box:
        shape = std::make_shared<fcl::Boxd>(o.size);
        pose.linear() = yawRotation(o.yaw);
        pose.translation() = o.center;
        break;
      case ObstacleShape::Sphere:
        shape = std::make_shared<fcl::Sphered>(o.radius);
        pose.translation() = o.center;
        break;
      case ObstacleShape::Cylinder:  // FCL's cylinder is centred, its axis along local +Z
        shape = std::make_shared<fcl::Cylinderd>(o.radius, o.length);
        pose.translation() = o.center;
        break;
      case ObstacleShape::Convex: {
        const ConvexHull hull = computeConvexHull(o.points);
        shape = fclConvex(hull);
        geometry.emplace(Polytope(hull));
        break;
      }
    }
    if (!geometry) geometry.emplace(o);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("obstacle " + std::to_string(index) + " '" + o.name + "': " + e.what());
  }
  shape->computeLocalAABB();
  Body b{std::move(*geometry), std::make_unique<fcl::CollisionObjectd>(shape, pose)};
  b.object->computeAABB();
  // The index rides in the user-data pointer; nothing dereferences it.
  b.object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(index)));
  return b;
}

void checkIndex(int obstacle, std::size_t count) {
  if (obstacle < 0 || obstacle >= static_cast<int>(count)) {
    throw std::out_of_range("distance query: obstacle index " + std::to_string(obstacle) + " out of range [0, " +
                            std::to_string(count) + ")");
  }
}

DistanceResult toResult(const SurfaceDistance& pd, double radius, int index) {
  DistanceResult r;
  r.distance = pd.distance - radius;
  r.witness = pd.witness;
  r.gradient = pd.gradient;
  r.obstacle = index;
  return r;
}

}  // namespace

struct DistanceField::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<Body> bodies;  // never resized after construction: the tree holds pointers into it
  fcl::DynamicAABBTreeCollisionManagerd tree;
};

namespace {

struct BroadPhaseData {
  const std::vector<Body>* bodies = nullptr;
  const fcl::CollisionObjectd* query = nullptr;
  Eigen::Vector3d center;
  double radius = 0.0;
  DistanceResult best;
};

// Called by the tree for each leaf whose AABB is nearer than `bound`; returns false to go on.
bool broadPhaseCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata, double& bound) {
  auto* data = static_cast<BroadPhaseData*>(cdata);
  const fcl::CollisionObjectd* obj = (o1 == data->query) ? o2 : o1;
  const int index = static_cast<int>(reinterpret_cast<std::intptr_t>(obj->getUserData()));
  const SurfaceDistance pd = pointDistance((*data->bodies)[index], data->center);
  if (pd.distance - data->radius < data->best.distance) data->best = toResult(pd, data->radius, index);
  // The tree prunes subtrees whose AABB distance is not below `bound`. AABB distances are >= 0 and
  // exactly 0 for every obstacle the sphere may penetrate, so a negative best distance must not
  // reach the tree: a tiny positive bound still visits the overlapping obstacles, where a deeper
  // penetration may be.
  bound = std::max(data->best.distance, std::numeric_limits<double>::min());
  return false;
}

}  // namespace

namespace {
void checkExtent(const Obstacle& o) {
  const Aabb box = bounds(o);
  const double reach = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  if (reach <= DistanceField::kMaxExtent) return;
  char buf[128];
  std::snprintf(buf, sizeof buf, "' reaches %g m from the origin, beyond the supported %g m", reach,
                DistanceField::kMaxExtent);
  throw std::invalid_argument("distance field: obstacle '" + o.name + buf);
}
}  // namespace

DistanceField::DistanceField(std::vector<Obstacle> obstacles) : impl_(std::make_unique<Impl>()) {
  for (const auto& o : obstacles) checkExtent(o);
  impl_->obstacles = std::move(obstacles);
  impl_->bodies.reserve(impl_->obstacles.size());
  std::vector<fcl::CollisionObjectd*> objects;
  for (std::size_t i = 0; i < impl_->obstacles.size(); ++i) {
    impl_->bodies.push_back(makeBody(impl_->obstacles[i], static_cast<int>(i)));
    objects.push_back(impl_->bodies.back().object.get());
  }
  if (!objects.empty()) {
    impl_->tree.registerObjects(objects);
    impl_->tree.setup();
  }
}

DistanceField::~DistanceField() = default;
DistanceField::DistanceField(DistanceField&&) noexcept = default;
DistanceField& DistanceField::operator=(DistanceField&&) noexcept = default;

DistanceResult DistanceField::query(const Eigen::Vector3d& center, double radius) const {
  if (!center.allFinite() || !std::isfinite(radius) || radius < 0.0) {
    throw std::invalid_argument("distance query: centre must be finite and radius finite and >= 0");
  }
  DistanceResult none;
  none.distance = kInf;
  if (impl_->bodies.empty()) return none;

  // The query object only gives the tree its AABB; it is local to this call (thread safety).
  fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(radius),
                              fcl::Transform3d(Eigen::Translation3d(center)));
  BroadPhaseData data;
  data.bodies = &impl_->bodies;
  data.query = &query;
  data.center = center;
  data.radius = radius;
  data.best = none;
  impl_->tree.distance(&query, &data, &broadPhaseCallback);
  return data.best;
}

DistanceResult DistanceField::queryOne(int obstacle, const Eigen::Vector3d& center, double radius) const {
  checkIndex(obstacle, impl_->bodies.size());
  if (!center.allFinite() || !std::isfinite(radius) || radius < 0.0) {
    throw std::invalid_argument("distance query: centre must be finite and radius finite and >= 0");
  }
  return toResult(pointDistance(impl_->bodies[obstacle], center), radius, obstacle);
}

DistanceResult DistanceField::queryOne(int obstacle, const Eigen::Vector3d& center, double radius,
                                      Eigen::Matrix3d& hessian) const {
  const DistanceResult r = queryOne(obstacle, center, radius);
  SurfaceDistance at;
  at.distance = r.distance + radius;
  at.witness = r.witness;
  at.gradient = r.gradient;
  hessian = impl_->bodies[obstacle].geometry.distanceHessian(center, at);
  return r;
}

const OrientedBox* DistanceField::box(int obstacle) const {
  checkIndex(obstacle, impl_->bodies.size());
  return impl_->bodies[obstacle].geometry.box();
}

const std::vector<Obstacle>& DistanceField::obstacles() const { return impl_->obstacles; }

bool DistanceField::empty() const { return impl_->bodies.empty(); }

void updateDiscoveries(const std::vector<Obstacle>& all, double t, const std::vector<Eigen::Vector3d>& robots,
                       std::vector<bool>& known) {
  known.resize(all.size(), false);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (known[i]) continue;  // once known, always known (thesis 6.2)
    const Obstacle& o = all[i];
    if (o.knownFromStart() || (o.discovered_at && t >= *o.discovered_at)) {
      known[i] = true;
      continue;
    }
    if (!o.discovered_within || robots.empty()) continue;
    const double range = *o.discovered_within;
    // Cheap rejection by the bounds (a lower bound of the distance) before the exact distance.
    const Aabb box = bounds(o);
    bool near = false;
    for (const auto& r : robots) {
      const Eigen::Vector3d gap = (box.min - r).cwiseMax(r - box.max).cwiseMax(0.0);
      if (gap.norm() <= range) {
        near = true;
        break;
      }
    }
    if (!near) continue;
    // Sensing range is measured to the obstacle's surface (0 inside it).
    const Body b = makeBody(o, static_cast<int>(i));
    for (const auto& r : robots) {
      if (pointDistance(b, r).distance <= range) {
        known[i] = true;
        break;
      }
    }
  }
}

}  // namespace vleader
