// A follower's place along the leader's path (thesis 4.5), re-timed when it fell behind, and the
// offsets after a migration from the desired positions (thesis 5.2.3).

#include <gtest/gtest.h>

#include <cmath>

#include "compare.hpp"
#include "vleader/planner/formation_geometry.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

using test::compareMatrices;

constexpr double kDt = 0.25;

// The leader along +x from the origin, poses every 5 cm up to `length`.
LeaderPath straightPath(double length) {
  LeaderPath path(Pose{{0, 0, 1}, 0.0});
  for (int i = 1; i * 0.05 <= length + 1e-9; ++i) path.append(Pose{{i * 0.05, 0, 1}, 0.0});
  return path;
}

// Arcs of a leader flying at `speed` from arc s0: s0 + kΔt·speed, k = 0..N.
std::vector<double> leaderArcs(double s0, double speed, int n) {
  std::vector<double> a;
  for (int k = 0; k <= n; ++k) a.push_back(s0 + k * kDt * speed);
  return a;
}

TEST(FollowerReference, NearestArcFindsWhereTheFollowerIsAlongItsPlace) {
  const LeaderPath path = straightPath(3.0);
  const CurvilinearOffset o{0.5, 0.3, 0.0};
  const Eigen::Vector3d at = path.desiredPositionAt(1.2, o) + Eigen::Vector3d(0, 0.1, 0);  // 0.1 m aside
  // Sampled every 2 cm: within half a sample of the arc it was placed at.
  EXPECT_NEAR(path.nearestArc(at, o, 0.0, 3.0), 1.2, 0.01 + 1e-9);
  // Never before `from` and never past `to` (the leader's arc): ahead of its place it is at `to`.
  EXPECT_DOUBLE_EQ(path.nearestArc(at, o, 1.5, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(path.nearestArc(path.desiredPositionAt(2.9, o), o, 0.0, 2.0), 2.0);
}

TEST(FollowerReference, InPlaceTheReferenceIsTheLeadersTiming) {
  const LeaderPath path = straightPath(4.0);
  const CurvilinearOffset o{0.8, -0.3, 0.25};
  const auto arcs = leaderArcs(2.0, 0.8, 6);
  const FollowerReference r = followerReference(path, arcs, 2.0, o, kDt, 1.0);
  ASSERT_EQ(r.desired.size(), 6u);
  ASSERT_EQ(r.controls.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(r.arcs[k + 1], arcs[k + 1]);
    EXPECT_TRUE(compareMatrices(r.desired[k], path.desiredPositionAt(arcs[k + 1], o), 1e-12));
    // Straight and level: the leader's speed, no turn, no climb.
    EXPECT_NEAR(r.controls[k].vt, 0.8, 1e-12);
    EXPECT_NEAR(r.controls[k].omega, 0.0, 1e-12);
    EXPECT_NEAR(r.controls[k].vn, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(r.controls[k].dt, kDt);
  }
}

TEST(FollowerReference, BehindItsPlaceTheFollowerIsLedBackAlongThePath) {
  const LeaderPath path = straightPath(6.0);
  const CurvilinearOffset o{0.5, 0.4, 0.0};
  // The leader at arc 5 flying 1 m/s; the follower's place 3 m behind; it may catch up at 1.2 m/s.
  const FollowerReference r = followerReference(path, leaderArcs(5.0, 1.0, 6), 2.0, o, kDt, 1.2);
  for (int k = 0; k <= 6; ++k) EXPECT_NEAR(r.arcs[k], 2.0 + 1.2 * kDt * k, 1e-12) << k;
  // Its desired positions start where it is, not 3 m ahead where the leader's timing would put them.
  EXPECT_TRUE(compareMatrices(r.desired[0], Eigen::Vector3d(2.0 + 0.3 - 0.5, 0.4, 1.0), 1e-12));
  for (const auto& c : r.controls) EXPECT_NEAR(c.vt, 1.2, 1e-12);
  // Once the place reaches the leader's timing it keeps it (never ahead of the leader).
  const FollowerReference near = followerReference(path, leaderArcs(5.0, 1.0, 6), 4.8, o, kDt, 1.2);
  EXPECT_DOUBLE_EQ(near.arcs.back(), 5.0 + 6 * kDt);
}

TEST(FollowerReference, ControlsAreTheLeadersOfPBehindWithTheOffsetOnTheCurve) {
  // 2 m straight along +x, then a left quarter circle of radius 1 (κ = 1).
  LeaderPath path(Pose{{0, 0, 1}, 0.0});
  for (int i = 1; i <= 40; ++i) path.append(Pose{{i * 0.05, 0, 1}, 0.0});
  const int n = 400;
  for (int i = 1; i <= n; ++i) {
    const double a = 0.5 * M_PI * i / n;
    path.append(Pose{{2.0 + std::sin(a), 1.0 - std::cos(a), 1.0}, a});
  }
  const CurvilinearOffset o{0.5, 0.2, 0.0};
  // The leader has just turned into the curve (arc 2.0 → 2.25); the place p = 0.5 m behind it is
  // still on the straight: thesis 4.5's control of p/v earlier is straight flight.
  const FollowerReference entering = followerReference(path, leaderArcs(2.0, 1.0, 1), 2.0, o, kDt, 1.0);
  EXPECT_NEAR(entering.controls[0].omega, 0.0, 1e-12);
  EXPECT_NEAR(entering.controls[0].vt, 1.0, 1e-12);
  // Half a metre later the place is on the curve: ω = vκ, and q on the inside flies v(1 − qκ).
  // Chords of (π/2)/400 rad: yaw interpolation and arc lengths agree to ~1e-5.
  const FollowerReference on = followerReference(path, leaderArcs(2.75, 1.0, 1), 2.75, o, kDt, 1.0);
  EXPECT_NEAR(on.controls[0].omega, 1.0, 1e-4);
  EXPECT_NEAR(on.controls[0].vt, 1.0 * (1.0 - 0.2 * 1.0), 1e-4);
}

TEST(FollowerReference, PlacesInsideAnObstacleMoveTowardTheLeadersPath) {
  const LeaderPath path = straightPath(6.0);
  const CurvilinearOffset o{0.5, 0.8, 0.0};
  FollowerReference r = followerReference(path, leaderArcs(2.0, 1.0, 6), 2.0, o, kDt, 1.0);
  const FollowerReference before = r;
  // A wall from x = 2.4 on, its face at y = 0.5: the places from x = 2.4 (leader arc 2.9) are in it.
  const DistanceField field({makeBox("wall", {4.4, 1.5, 1.0}, {4.0, 2.0, 3.0})});
  const double clearance = 0.35;  // robot radius + safety distance
  deformAroundObstacles(path, o, field, clearance, r);
  for (size_t k = 0; k < r.desired.size(); ++k) {
    const bool blocked = field.query(before.desired[k]).distance < clearance;
    if (!blocked) {
      EXPECT_TRUE(compareMatrices(r.desired[k], before.desired[k], 0.0)) << k;
      continue;
    }
    // Same place along the path, on its normal toward the path (−y here), just clear: 1/64 of q
    // farther out it is not (the bisection's step).
    EXPECT_DOUBLE_EQ(r.desired[k].x(), before.desired[k].x()) << k;
    EXPECT_LT(r.desired[k].y(), before.desired[k].y()) << k;
    EXPECT_GE(field.query(r.desired[k]).distance, clearance) << k;
    EXPECT_LT(field.query(r.desired[k] + Eigen::Vector3d(0, 0.8 / 64, 0)).distance, clearance) << k;
    // Beside the wall's face (past its end at x = 2.4): at most its clearance from the face.
    if (r.desired[k].x() >= 2.4) {
      EXPECT_LE(r.desired[k].y(), 0.5 - clearance + 1e-12) << k;
    }
  }
  EXPECT_LT(field.query(before.desired.back()).distance, clearance);  // the test does reach the wall
}

TEST(FollowerReference, OffsetsFromDesiredPositionsPutThemThere) {
  const std::vector<CurvilinearOffset> offsets = {{0.3, 0.3, 0.1}, {0.8, -0.3, -0.1}};
  const Pose before{{1.0, 2.0, 1.5}, 0.3}, after{{0.4, 2.6, 1.5}, 0.3 + M_PI / 2};
  // Thesis 5.2.3 from the straight-line desired positions: the same as recomputeOffsets.
  std::vector<Eigen::Vector3d> desired;
  for (const auto& o : offsets) desired.push_back(desiredPositionStraight(before, o));
  const auto from = offsetsFromDesired(after, desired, offsets);
  const auto expected = recomputeOffsets(before, after, offsets);
  for (size_t i = 0; i < offsets.size(); ++i) {
    EXPECT_NEAR(from[i].p, expected[i].p, 1e-12);
    EXPECT_NEAR(from[i].q, expected[i].q, 1e-12);
    EXPECT_DOUBLE_EQ(from[i].r, offsets[i].r);
    EXPECT_TRUE(
        compareMatrices(desiredPositionStraight(after, from[i]).head<2>(), desired[i].head<2>(), 1e-12));
  }
}

TEST(FollowerReference, ReshapedFormationKeepsItsCircleUnderAMigration) {
  const FormationGeometry g =
      prepareFormation({{{0.3, 0.3, 0}, {0.3, -0.3, 0}, {0.8, 0.3, 0}, {0.8, -0.3, 0}}, 0.2});
  // A migration about the formation's own centre: the new offsets have the same circle.
  const FormationGeometry r = reshapeFormation(g, rotateOffsets(g.offsets, g.migration, M_PI / 2));
  EXPECT_TRUE(compareMatrices(r.migration.center_offset, g.migration.center_offset, 1e-12));
  EXPECT_NEAR(r.safety_radius, 0.2, 1e-12);
  EXPECT_NEAR(r.circle_radius, g.circle_radius, 1e-12);
  // Offsets 0.1 m farther behind: the centre 0.1 m farther behind, r_s 0.1 m larger.
  auto back = g.offsets;
  for (auto& o : back) o.p += 0.1;
  const FormationGeometry b = reshapeFormation(g, back);
  EXPECT_NEAR(b.migration.center_offset.x(), g.migration.center_offset.x() - 0.1, 1e-12);
  EXPECT_NEAR(b.safety_radius, 0.3, 1e-12);
}

}  // namespace
}  // namespace vleader
