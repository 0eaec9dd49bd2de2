// Obstacles: names, box corners with yaw, bounds, validation.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "vleader/scene/obstacle.hpp"

namespace vleader {
namespace {

// Corners come from sin/cos and a few additions: a few ulps of 10 m.
constexpr double kTol = 1e-12;

TEST(Obstacle, ShapeNames) {
  EXPECT_STREQ(toString(ObstacleShape::Convex), "convex");
  EXPECT_STREQ(toString(ObstacleShape::Box), "box");
  EXPECT_STREQ(toString(ObstacleShape::Sphere), "sphere");
}

TEST(Obstacle, AxisAlignedBoxCorners) {
  const Obstacle b = makeBox("b", {1, 2, 3}, {2, 4, 6});
  EXPECT_EQ(b.shape, ObstacleShape::Box);
  EXPECT_EQ(b.name, "b");
  EXPECT_TRUE(b.knownFromStart());
  const auto v = b.vertices();
  ASSERT_EQ(v.size(), 8u);
  for (const auto& c : v) {
    EXPECT_NEAR(std::abs(c.x() - 1), 1.0, kTol);
    EXPECT_NEAR(std::abs(c.y() - 2), 2.0, kTol);
    EXPECT_NEAR(std::abs(c.z() - 3), 3.0, kTol);
  }
  // All eight sign patterns appear once.
  int seen = 0;
  for (const auto& c : v) seen |= 1 << ((c.x() > 1) + 2 * (c.y() > 2) + 4 * (c.z() > 3));
  EXPECT_EQ(seen, 255);
}

TEST(Obstacle, YawRotatesCornersAboutZ) {
  const double yaw = 0.5;
  const Obstacle b = makeBox("b", {10, -5, 2}, {4, 2, 1}, yaw);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (const auto& c : b.vertices()) {
    const Eigen::Vector3d local = r.transpose() * (c - b.center);
    EXPECT_NEAR(std::abs(local.x()), 2.0, kTol);
    EXPECT_NEAR(std::abs(local.y()), 1.0, kTol);
    EXPECT_NEAR(std::abs(local.z()), 0.5, kTol);
  }
  // Quarter turn: x and y extents swap in the bounds.
  const Aabb q = bounds(makeBox("q", {0, 0, 0}, {4, 2, 1}, M_PI / 2));
  EXPECT_NEAR(q.min.x(), -1.0, kTol);
  EXPECT_NEAR(q.max.x(), 1.0, kTol);
  EXPECT_NEAR(q.min.y(), -2.0, kTol);
  EXPECT_NEAR(q.max.y(), 2.0, kTol);
}

TEST(Obstacle, BoundsOfRotatedBoxSphereAndConvex) {
  const Aabb b = bounds(makeBox("b", {0, 0, 0}, {2, 2, 2}, M_PI / 4));
  EXPECT_NEAR(b.max.x(), std::sqrt(2.0), kTol);
  EXPECT_NEAR(b.min.y(), -std::sqrt(2.0), kTol);
  EXPECT_NEAR(b.max.z(), 1.0, kTol);

  const Aabb s = bounds(makeSphere("s", {1, 2, 3}, 0.5));
  EXPECT_EQ(s.min, Eigen::Vector3d(0.5, 1.5, 2.5));
  EXPECT_EQ(s.max, Eigen::Vector3d(1.5, 2.5, 3.5));

  const Aabb c = bounds(makeConvex("c", {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}}));
  EXPECT_EQ(c.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(c.max, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(c.empty());
  EXPECT_TRUE(Aabb{}.empty());
}

TEST(Obstacle, ConvexVerticesAreHullVertices) {
  // The centre point is interior and must not be a vertex.
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}};
  const auto v = makeConvex("t", pts).vertices();
  EXPECT_EQ(v.size(), 4u);
  for (const auto& p : v) EXPECT_GT((p - Eigen::Vector3d(0.1, 0.1, 0.1)).norm(), 0.1);
  EXPECT_TRUE(makeSphere("s", {0, 0, 0}, 1).vertices().empty());
}

TEST(Obstacle, InvalidDimensionsThrow) {
  EXPECT_THROW(makeBox("b", {0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(makeBox("b", {0, 0, 0}, {1, -1, 1}), std::invalid_argument);
  EXPECT_THROW(makeBox("b", {0, NAN, 0}, {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(makeSphere("s", {0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(makeSphere("s", {0, 0, 0}, INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace vleader
