// 2D convex hulls and polygon areas.

#include <gtest/gtest.h>

#include "vleader/scene/polygon.hpp"

namespace vleader {
namespace {

TEST(Polygon, HullDropsInnerAndCollinearPointsCounterClockwise) {
  const auto h = convexHull2d({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {1, 2}});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(h[1], Eigen::Vector2d(2, 0));
  EXPECT_EQ(h[2], Eigen::Vector2d(2, 2));
  EXPECT_EQ(h[3], Eigen::Vector2d(0, 2));
  EXPECT_DOUBLE_EQ(polygonArea(h), 4.0);
}

TEST(Polygon, FewPointsAndDegenerateSets) {
  EXPECT_EQ(convexHull2d({{1, 0}, {0, 0}}).front(), Eigen::Vector2d(0, 0));  // sorted
  EXPECT_EQ(polygonArea(convexHull2d({{0, 0}, {1, 1}, {2, 2}})), 0.0);      // collinear
  EXPECT_EQ(polygonArea({}), 0.0);
  // A triangle given clockwise: the area is positive all the same.
  EXPECT_DOUBLE_EQ(polygonArea({{0, 0}, {0, 3}, {4, 0}}), 6.0);
}

}  // namespace
}  // namespace vleader
