// The geometry core on its own: a polytope's planes, signed distance and inside test against
// brute force, a box's corners and distance against its hull's, and the shape table.

#include <gtest/gtest.h>

#include <random>

#include "vleader/scene/box.hpp"
#include "vleader/scene/convex_hull.hpp"
#include "vleader/scene/obstacle_geometry.hpp"
#include "vleader/scene/polytope.hpp"
#include "vleader/scene/triangle.hpp"

namespace vleader {
namespace {

// A box's closed form and its hull's face pass differ by rounding only.
constexpr double kExact = 1e-12;

TEST(Polytope, PlanesAreOutwardUnitAndHoldEveryVertex) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 60; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
  const Polytope p(computeConvexHull(pts));
  ASSERT_EQ(p.normals.size(), p.triangles.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& v : p.vertices) centroid += v;
  centroid /= double(p.vertices.size());
  for (std::size_t i = 0; i < p.normals.size(); ++i) {
    EXPECT_NEAR(p.normals[i].norm(), 1.0, 1e-12);
    EXPECT_LT(p.normals[i].dot(centroid) - p.offsets[i], 0.0);
  }
  for (const auto& q : pts) EXPECT_TRUE(p.contains(q, 1e-9));
  EXPECT_GT(p.volume, 0.0);
  EXPECT_GT(p.area, 0.0);
}

TEST(Polytope, SignedDistanceMatchesBruteForce) {
  const Polytope p(computeConvexHull({{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}, {1, 1, 1}}));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 5.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    double best = 1e300;
    for (const auto& t : p.triangles)
      best = std::min(
          best, (closestPointOnTriangle(q, p.vertices[t[0]], p.vertices[t[1]], p.vertices[t[2]]) - q).norm());
    const SurfaceDistance d = p.signedDistance(q);
    EXPECT_NEAR(std::abs(d.distance), best, 1e-12) << q.transpose();
    EXPECT_EQ(d.distance < 0.0, p.planeDistance(q) < 0.0);
    EXPECT_NEAR(p.distance(q), std::max(0.0, d.distance), 0.0);
    EXPECT_NEAR((q - d.witness).norm(), best, 1e-12);
  }
}

TEST(OrientedBox, CornersAndDistanceAgreeWithItsHull) {
  const OrientedBox box({1, -2, 0.5}, {2, 1, 3}, 0.7);
  const std::vector<Eigen::Vector3d> corners = box.corners();
  ASSERT_EQ(corners.size(), 8u);
  // Corner 7 is (+x, +y, +z) in the box frame.
  EXPECT_LT(
      (corners[7] - (Eigen::Vector3d(1, -2, 0.5) + yawRotation(0.7) * Eigen::Vector3d(1, 0.5, 1.5))).norm(),
      kExact);
  const Polytope hull(computeConvexHull(corners));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    EXPECT_NEAR(box.signedDistance(q).distance, hull.signedDistance(q).distance, 1e-9) << q.transpose();
  }
}

TEST(ObstacleGeometry, EveryShapeThroughTheTable) {
  const Eigen::Vector3d p(0, 0, 5);
  EXPECT_NEAR(ObstacleGeometry(makeBox("b", {0, 0, 0}, {2, 2, 2})).signedDistance(p).distance, 4.0, kExact);
  EXPECT_NEAR(ObstacleGeometry(makeSphere("s", {0, 0, 0}, 1)).signedDistance(p).distance, 4.0, kExact);
  EXPECT_NEAR(ObstacleGeometry(makeCylinder("c", {0, 0, 0}, 1, 2)).signedDistance(p).distance, 4.0, kExact);
  const ObstacleGeometry convex(makeConvex("h", {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}));
  ASSERT_NE(convex.polytope(), nullptr);
  EXPECT_NEAR(convex.signedDistance({-1, -1, 5}).distance, 4.0, kExact);
  EXPECT_EQ(ObstacleGeometry(makeSphere("s", {0, 0, 0}, 1)).polytope(), nullptr);
  EXPECT_THROW(ObstacleGeometry(makeConvex("flat", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}})),
               std::invalid_argument);
}

}  // namespace
}  // namespace vleader
