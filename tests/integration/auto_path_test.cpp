// findFormationPath (OMPL RRT-Connect + shortcutting): finds a way through a gap, keeps the
// clearance along every segment, is deterministic for a seed, and says so when there is no way.

#include <gtest/gtest.h>

#include <chrono>

#include "vleader/importers/mesh_import.hpp"
#include "vleader/planner/auto_path.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

Aabb box(Eigen::Vector3d lo, Eigen::Vector3d hi) {
  Aabb b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

// A wall across x = 0 from y = -5 to 5 with a 2 m gap at y in [2, 4].
std::vector<Obstacle> wallWithGap() {
  return {makeBox("lower", {0, -1.5, 1.5}, {0.2, 7.0, 3.0}),
          makeBox("upper", {0, 4.5, 1.5}, {0.2, 1.0, 3.0})};
}

void expectClear(const DistanceField& f, const std::vector<Eigen::Vector3d>& path, double r) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (int k = 0; k <= 200; ++k) {
      const Eigen::Vector3d p = path[i] + (path[i + 1] - path[i]) * (k / 200.0);
      EXPECT_GT(f.query(p, r).distance, 0.0) << "segment " << i << " at " << p.transpose();
    }
  }
}

TEST(AutoPath, StraightLineWhenFree) {
  DistanceField f(wallWithGap());
  const auto p = findFormationPath(f, {-3, 3, 1.5}, {3, 3, 1.5}, 0.5, box({-5, -5, 0}, {5, 5, 3}), 1.0, 7);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->size(), 2u);
}

TEST(AutoPath, ThroughTheGapWithClearance) {
  DistanceField f(wallWithGap());
  const Eigen::Vector3d start(-3, -3, 1.5), goal(3, -3, 1.5);
  const double r = 0.6;
  const auto p = findFormationPath(f, start, goal, r, box({-5, -5, 0.5}, {5, 5, 2.5}), 5.0, 42);
  ASSERT_TRUE(p);
  ASSERT_GE(p->size(), 3u);
  EXPECT_EQ(p->front(), start);
  EXPECT_EQ(p->back(), goal);
  expectClear(f, *p, r);
  bool through_gap = false;
  for (const auto& q : *p) through_gap |= q.y() > 1.5;
  EXPECT_TRUE(through_gap);
  // Shortcutting leaves a short path: two legs through the gap are ~ 2 * 7.2 m.
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < p->size(); ++i) length += ((*p)[i + 1] - (*p)[i]).norm();
  EXPECT_LT(length, 17.0);
}

TEST(AutoPath, DeterministicForASeed) {
  DistanceField f(wallWithGap());
  const auto b = box({-5, -5, 0.5}, {5, 5, 2.5});
  const auto p1 = findFormationPath(f, {-3, -3, 1.5}, {3, -3, 1.5}, 0.6, b, 5.0, 11);
  const auto p2 = findFormationPath(f, {-3, -3, 1.5}, {3, -3, 1.5}, 0.6, b, 5.0, 11);
  ASSERT_TRUE(p1 && p2);
  ASSERT_EQ(p1->size(), p2->size());
  for (std::size_t i = 0; i < p1->size(); ++i) EXPECT_EQ((*p1)[i], (*p2)[i]);
}

TEST(AutoPath, NoPathWithinTheTimeLimit) {
  // The gap is 2 m wide: a sphere of radius 1.2 cannot pass.
  DistanceField f(wallWithGap());
  const auto t0 = std::chrono::steady_clock::now();
  const auto p =
      findFormationPath(f, {-3, -3, 1.5}, {3, -3, 1.5}, 1.2, box({-5, -5, 1.4}, {5, 5, 1.6}), 0.3, 3);
  EXPECT_FALSE(p);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(AutoPath, StartInCollisionOrOutOfBounds) {
  DistanceField f(wallWithGap());
  const auto b = box({-5, -5, 0}, {5, 5, 3});
  EXPECT_FALSE(findFormationPath(f, {0, 0, 1.5}, {3, -3, 1.5}, 0.3, b, 1.0, 1));
  EXPECT_FALSE(findFormationPath(f, {-3, -3, 1.5}, {30, -3, 1.5}, 0.3, b, 1.0, 1));
}

TEST(AutoPath, ThroughTheImportedOffice) {
  ImportOptions o;
  const ImportResult r = importMesh(std::string(VLEADER_TEST_DATA) + "/meshes/osrf_first_office.dae", o);
  DistanceField f(r.obstacles);
  Aabb b = r.map_bounds;
  // Find two free points inside the building at flight height, far apart in x.
  std::vector<Eigen::Vector3d> free;
  for (double x = b.min.x() + 1; x < b.max.x() - 1; x += 1.0)
    for (double y = b.min.y() + 1; y < b.max.y() - 1; y += 1.0) {
      const Eigen::Vector3d p(x, y, 1.5);
      if (f.query(p, 0.4).distance > 0.0) free.push_back(p);
    }
  ASSERT_GE(free.size(), 2u);
  const Eigen::Vector3d start = free.front(), goal = free.back();
  b.min.z() = 0.5;
  b.max.z() = 2.5;
  const auto p = findFormationPath(f, start, goal, 0.3, b, 10.0, 5);
  ASSERT_TRUE(p) << start.transpose() << " -> " << goal.transpose();
  expectClear(f, *p, 0.3);
}

// planFormationPath (docs/scenario-format.md `initial`): a wall across x = 0 with a door of
// `width` at y in [−w/2, w/2]. The nominal formation's sphere (1.48 m) passes no such door.
std::vector<Obstacle> wallWithDoor(double width) {
  const double h = width / 2;
  return {makeBox("south", {0, -(h + 5.0) / 2, 1.5}, {0.1, 5.0 - h, 3.0}),
          makeBox("north", {0, (h + 5.0) / 2, 1.5}, {0.1, 5.0 - h, 3.0})};
}

TEST(FormationPath, SqueezedThroughADoorAndDownItsMiddle) {
  DistanceField f(wallWithDoor(1.2));
  const PathClearance c{0.45, 1.48, 0.0};
  const FormationPathPlan plan =
      planFormationPath(f, {-3, -2, 1.5}, {3, 2, 1.5}, c, 0.3, box({-5, -5, 0.5}, {5, 5, 2.5}), 5.0, 3);
  ASSERT_TRUE(plan.found());
  EXPECT_EQ(plan.clearance, 0.45);
  expectClear(f, plan.path, 0.45);
  // Widened to the middle: the narrowest point is the door's, 0.6 m from both jambs within 1 cm
  // (the band's last step), not 0.45 m from one of them.
  EXPECT_NEAR(plan.narrowest, 0.6, 0.01);
  EXPECT_NEAR(plan.narrowest_at.x(), 0.0, 0.06);
}

TEST(FormationPath, NoPathSaysWhereAndHowWide) {
  DistanceField f(wallWithDoor(0.8));  // 0.4 m half-width: less than the squeezed 0.45 m
  const PathClearance c{0.45, 1.48, 0.0};
  const FormationPathPlan plan =
      planFormationPath(f, {-3, -2, 1.5}, {3, 2, 1.5}, c, 0.3, box({-5, -5, 0.5}, {5, 5, 2.5}), 1.0, 3);
  ASSERT_FALSE(plan.found());
  EXPECT_LT(plan.nearest_approach.x(), 0.0);  // the search stayed on the start's side
  EXPECT_GT(plan.nearest_goal_distance, 2.5);
  // A single robot gets through; the narrowest gap on its way is the door (0.4 m to each jamb).
  EXPECT_NEAR(plan.widest_available, 0.4, 0.01);
  EXPECT_NEAR(plan.widest_narrowest_at.x(), 0.0, 0.06);
  EXPECT_NEAR(plan.widest_narrowest_at.y(), 0.0, 0.05);
}

}  // namespace
}  // namespace vleader
