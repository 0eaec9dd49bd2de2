// Cylinder obstacles: the distance field's exact distance against the analytic one (outside
// radially, above, at the rim corner, inside), gradients, bounds, validation and discovery.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "vleader/scene/distance_field.hpp"
#include "vleader/scene/obstacle.hpp"

namespace vleader {
namespace {

// Closed form in the library too: only rounding separates it from the reference at ~10 m.
constexpr double kExact = 1e-12;

// Radius 0.5, length 2 (z from 0 to 2), centred at (3, -1, 1).
const Eigen::Vector3d kCenter(3, -1, 1);
Obstacle pillar() { return makeCylinder("pillar", kCenter, 0.5, 2.0); }

TEST(Cylinder, NameBoundsAndNoVertices) {
  const Obstacle c = pillar();
  EXPECT_STREQ(toString(ObstacleShape::Cylinder), "cylinder");
  EXPECT_EQ(c.shape, ObstacleShape::Cylinder);
  EXPECT_TRUE(c.vertices().empty());
  const Aabb b = bounds(c);
  EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d(2.5, -1.5, 0.0)));
  EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(3.5, -0.5, 2.0)));
}

TEST(Cylinder, OutsideRadially) {
  const DistanceField f({pillar()});
  // 1.2 m from the axis along (3, 4)/5, at mid height: 0.7 m from the side.
  const Eigen::Vector3d dir(0.6, 0.8, 0.0);
  const DistanceResult r = f.query(kCenter + 1.2 * dir);
  EXPECT_EQ(r.obstacle, 0);
  EXPECT_NEAR(r.distance, 0.7, kExact);
  EXPECT_LT((r.witness - (kCenter + 0.5 * dir)).norm(), kExact);
  EXPECT_LT((r.gradient - dir).norm(), kExact);
}

TEST(Cylinder, AboveAndBelowTheCaps) {
  const DistanceField f({pillar()});
  const DistanceResult above = f.query({3.2, -0.9, 2.75});
  EXPECT_NEAR(above.distance, 0.75, kExact);
  EXPECT_LT((above.witness - Eigen::Vector3d(3.2, -0.9, 2.0)).norm(), kExact);
  EXPECT_LT((above.gradient - Eigen::Vector3d::UnitZ()).norm(), kExact);
  const DistanceResult below = f.query({3.0, -1.0, -0.4});
  EXPECT_NEAR(below.distance, 0.4, kExact);
  EXPECT_LT((below.gradient + Eigen::Vector3d::UnitZ()).norm(), kExact);
}

TEST(Cylinder, AtTheRimCorner) {
  const DistanceField f({pillar()});
  // 0.3 m beyond the side and 0.4 m above the top: 0.5 m from the rim, along (0.3, 0.4)/0.5.
  const DistanceResult r = f.query({3.8, -1.0, 2.4});
  EXPECT_NEAR(r.distance, 0.5, kExact);
  EXPECT_LT((r.witness - Eigen::Vector3d(3.5, -1.0, 2.0)).norm(), kExact);
  EXPECT_LT((r.gradient - Eigen::Vector3d(0.6, 0.0, 0.8)).norm(), kExact);
  // Exactly on the rim: distance 0.
  EXPECT_NEAR(f.query({3.5, -1.0, 2.0}).distance, 0.0, kExact);
}

TEST(Cylinder, InsideIsNegative) {
  const DistanceField f({pillar()});
  // Near the side: 0.1 m in from it (the caps are 0.9 m away).
  const DistanceResult side = f.query({3.4, -1.0, 1.1});
  EXPECT_NEAR(side.distance, -0.1, kExact);
  EXPECT_LT((side.gradient - Eigen::Vector3d::UnitX()).norm(), kExact);
  EXPECT_LT((side.witness - Eigen::Vector3d(3.5, -1.0, 1.1)).norm(), kExact);
  // Near the bottom: 0.05 m above it (the side is 0.3 m away).
  const DistanceResult cap = f.query({3.2, -1.0, 0.05});
  EXPECT_NEAR(cap.distance, -0.05, kExact);
  EXPECT_LT((cap.gradient + Eigen::Vector3d::UnitZ()).norm(), kExact);
  // On the axis at mid height: the side (0.5 m) is nearer than the caps (1 m).
  EXPECT_NEAR(f.query(kCenter).distance, -0.5, kExact);
}

TEST(Cylinder, SphereQuerySubtractsRadius) {
  const DistanceField f({pillar()});
  EXPECT_NEAR(f.query(kCenter + Eigen::Vector3d(1.2, 0, 0), 0.2).distance, 0.5, kExact);
}

// Brute force: the distance to the solid is the minimum over a fine sampling of its surface
// (outside), which bounds the exact answer from above within the sampling's spacing.
TEST(Cylinder, RandomPointsMatchTheAnalyticDistance) {
  const DistanceField f({pillar()});
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q = p - kCenter;
    const double side = std::hypot(q.x(), q.y()) - 0.5, cap = std::abs(q.z()) - 1.0;
    const double analytic =
        (side > 0 || cap > 0) ? std::hypot(std::max(side, 0.0), std::max(cap, 0.0)) : std::max(side, cap);
    const DistanceResult r = f.query(p);
    ASSERT_NEAR(r.distance, analytic, 1e-12) << p.transpose();
    EXPECT_NEAR(r.gradient.norm(), 1.0, 1e-12);
    // The witness lies on the surface: its own distance is 0.
    EXPECT_NEAR(f.queryOne(0, r.witness).distance, 0.0, 1e-12) << p.transpose();
  }
}

TEST(Cylinder, GradientMatchesCentralDifferences) {
  const DistanceField f({pillar()});
  const double h = 1e-5;
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p = kCenter + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const DistanceResult r = f.query(p);
    Eigen::Vector3d fd, fwd, bwd;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * h;
      const double dp = f.query(p + e).distance, dm = f.query(p - e).distance;
      fd[k] = (dp - dm) / (2 * h);
      fwd[k] = (dp - r.distance) / h;
      bwd[k] = (r.distance - dm) / h;
    }
    if ((fwd - bwd).norm() > 1e-3) continue;  // inside, at the kink between side and cap
    ++checked;
    EXPECT_LT((fd - r.gradient).norm(), 1e-4) << p.transpose();
  }
  EXPECT_GT(checked, 350);
}

TEST(Cylinder, NearestAmongOtherShapes) {
  const DistanceField f({makeBox("b", {0, 0, 1}, {1, 1, 2}), pillar(), makeSphere("s", {0, 5, 1}, 0.5)});
  EXPECT_EQ(f.query({3.0, 0.0, 1.0}).obstacle, 1);
  EXPECT_NEAR(f.query({3.0, 0.0, 1.0}).distance, 0.5, kExact);
}

TEST(Cylinder, BadDimensionsThrow) {
  EXPECT_THROW(makeCylinder("c", {0, 0, 0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(makeCylinder("c", {0, 0, 0}, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(makeCylinder("c", {0, 0, NAN}, 1.0, 1.0), std::invalid_argument);
  Obstacle bad = pillar();
  bad.length = 0.0;  // set directly, without makeCylinder: the field refuses it
  EXPECT_THROW(DistanceField({bad}), std::invalid_argument);
}

TEST(Cylinder, DiscoveredWithinItsSensingRange) {
  Obstacle c = pillar();
  c.discovered_within = 1.0;
  std::vector<bool> known;
  updateDiscoveries({c}, 0.0, {{5.0, -1.0, 1.0}}, known);  // 1.5 m from the side
  EXPECT_FALSE(known[0]);
  updateDiscoveries({c}, 0.0, {{4.4, -1.0, 1.0}}, known);  // 0.9 m
  EXPECT_TRUE(known[0]);
}

}  // namespace
}  // namespace vleader
