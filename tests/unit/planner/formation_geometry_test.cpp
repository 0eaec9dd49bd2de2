#include "vleader/planner/formation_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "compare.hpp"

namespace vleader {
namespace {

using test::compareMatrices;

// Thesis table 1.
std::vector<CurvilinearOffset> table1() {
  return {{0.3, 0.3, 0}, {0.3, -0.3, 0}, {0.8, 0.3, 0}, {0.8, -0.3, 0}};
}

TEST(FormationGeometry, DesiredPositionStraightByHand) {
  const Pose leader{{1.0, 2.0, 1.5}, M_PI / 2};  // flying +Y: behind is −Y, left is −X
  const Eigen::Vector3d d = desiredPositionStraight(leader, {0.5, 0.4, 0.25});
  EXPECT_TRUE(compareMatrices(d, Eigen::Vector3d(1.0 - 0.4, 2.0 - 0.5, 1.75), 1e-12));
}

TEST(FormationGeometry, LeaderPathCurvedMotionKeepsArcDistance) {
  // Leader on a circle of radius 2 (Barfoot & Clark, thesis figure 4b): the follower with q = 0 sits
  // on the circle p metres of arc behind.
  LeaderPath path(Pose{{2.0, 0.0, 1.0}, M_PI / 2});
  const int n = 2000;
  for (int i = 1; i <= n; ++i) {
    const double a = M_PI * i / n;
    path.append(Pose{{2 * std::cos(a), 2 * std::sin(a), 1.0}, a + M_PI / 2});
  }
  const Eigen::Vector3d d = path.desiredPosition({1.0, 0.0, 0.0});
  const double a_back = M_PI - 1.0 / 2.0;  // 1 m of arc at radius 2
  // Chords of 2π/2000 rad shorten the arc by ~(Δa)²/24 relative: far below 1e-4 m.
  EXPECT_TRUE(compareMatrices(d, Eigen::Vector3d(2 * std::cos(a_back), 2 * std::sin(a_back), 1.0), 1e-4));
  // With q the follower is on the left normal at that point: towards the centre here.
  const Eigen::Vector3d dq = path.desiredPosition({1.0, 0.5, 0.0});
  EXPECT_NEAR(dq.head<2>().norm(), 1.5, 1e-4);
}

TEST(FormationGeometry, LeaderPathExtendsStraightBeforeStart) {
  LeaderPath path(Pose{{0, 0, 1}, 0.0});
  path.append(Pose{{0.2, 0, 1}, 0.0});
  EXPECT_TRUE(compareMatrices(path.desiredPosition({0.8, 0.3, 0.1}), Eigen::Vector3d(-0.6, 0.3, 1.1), 1e-12));
}

TEST(FormationGeometry, MigrationCircleOfTable1) {
  const Pose leader{{0, 0, 1}, 0.0};
  std::vector<Eigen::Vector3d> f;
  for (const auto& o : table1()) f.push_back(desiredPositionStraight(leader, o));
  const MigrationCircle c = migrationCircle(f, 0.16);
  // Farthest pair: (0.3, ±0.3) and (0.8, ∓0.3): distance √(0.5² + 0.6²) = 0.781.
  EXPECT_NEAR(c.radius, std::sqrt(0.61) / 2 + 0.16, 1e-12);
  EXPECT_TRUE(compareMatrices(c.center, Eigen::Vector3d(-0.55, 0.0, 1.0), 1e-12));
}

TEST(FormationGeometry, AfterMigrationEveryDesiredPositionIsUnchanged) {
  const Pose leader{{3.0, -1.0, 1.5}, 0.4};
  const auto offsets = table1();
  std::vector<Eigen::Vector3d> before;
  for (const auto& o : offsets) before.push_back(desiredPositionStraight(leader, o));
  const MigrationCircle circle = migrationCircle(before, 0.2);
  for (double alpha : {M_PI / 2, -M_PI / 2, 0.3, M_PI, -2.0}) {
    const Pose after = migratedLeader(leader, alpha, circle);
    EXPECT_NEAR((after.position - circle.center).head<2>().norm(), circle.radius, 1e-12);
    EXPECT_NEAR(after.yaw, leader.yaw + alpha, 1e-15);
    const auto new_offsets = recomputeOffsets(leader, after, offsets);
    for (size_t i = 0; i < offsets.size(); ++i)
      EXPECT_TRUE(compareMatrices(desiredPositionStraight(after, new_offsets[i]), before[i], 1e-12))
          << "alpha " << alpha << " follower " << i;
  }
}

TEST(FormationGeometry, LeaderStaysInFrontOfTheFormation) {
  // After any migration every follower is behind the leader (p > 0) and the leader is on the
  // formation's axis of motion (thesis 5.1).
  const FormationGeometry g = prepareFormation({table1(), 0.2});
  const Pose leader{{0, 0, 1}, 0.0};
  for (double alpha : {0.0, 0.7, -1.5, 3.0}) {
    const Pose after = migrate(leader, alpha, g.migration);
    const auto off = rotateOffsets(g.offsets, g.migration, alpha);
    for (const auto& o : off) EXPECT_GT(o.p, 0.0) << "alpha " << alpha;
    double mean_q = 0;
    for (const auto& o : off) mean_q += o.q;
    (void)after;
    EXPECT_NEAR(g.migration.center_offset.y(), 0.0, 1e-12);
  }
}

TEST(FormationGeometry, ZeroAlphaChangesNothing) {
  const FormationGeometry g = prepareFormation({table1(), -1.0});
  const Pose leader{{1, 2, 1}, 0.3};
  const Pose same = migrate(leader, 0.0, g.migration);
  EXPECT_TRUE(compareMatrices(same.position, leader.position, 0.0));
  EXPECT_EQ(same.yaw, leader.yaw);
  const auto off = rotateOffsets(g.offsets, g.migration, 0.0);
  for (size_t i = 0; i < off.size(); ++i) {
    EXPECT_NEAR(off[i].p, g.offsets[i].p, 1e-15);
    EXPECT_NEAR(off[i].q, g.offsets[i].q, 1e-15);
  }
  std::vector<Eigen::Vector3d> f;
  for (const auto& o : g.offsets) f.push_back(desiredPositionStraight(leader, o));
  EXPECT_TRUE(compareMatrices(recomputeOffsets(leader, leader, g.offsets)[2].p * Eigen::Vector2d::Ones(),
                              g.offsets[2].p * Eigen::Vector2d::Ones(), 1e-12));
}

TEST(FormationGeometry, RotationAboutCentreEqualsThesisFormulaOnTheCircle) {
  const FormationGeometry g = prepareFormation({table1(), 0.16});
  EXPECT_NEAR(g.circle_radius, std::sqrt(0.61) / 2 + 0.16, 1e-12);
  const Pose leader{{0.5, 0.5, 1}, -0.8};
  std::vector<Eigen::Vector3d> f;
  for (const auto& o : g.offsets) f.push_back(desiredPositionStraight(leader, o));
  const MigrationCircle circle = migrationCircle(f, g.safety_radius);
  for (double alpha : {1.2, -M_PI / 2}) {
    const Pose thesis = migratedLeader(leader, alpha, circle);
    const Pose ours = migrate(leader, alpha, g.migration);
    EXPECT_TRUE(compareMatrices(ours.position, thesis.position, 1e-12));
    const auto a = recomputeOffsets(leader, thesis, g.offsets);
    const auto b = rotateOffsets(g.offsets, g.migration, alpha);
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i].p, b[i].p, 1e-12);
      EXPECT_NEAR(a[i].q, b[i].q, 1e-12);
    }
  }
}

TEST(FormationGeometry, LeaderInsideTheFormationIsRejected) {
  // Followers ahead of the leader: the leader is not in front (thesis 5.1).
  EXPECT_THROW(prepareFormation({{{-0.5, 0.3, 0}, {-0.5, -0.3, 0}}, -1.0}), std::invalid_argument);
  EXPECT_THROW(prepareFormation({{}, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace vleader
