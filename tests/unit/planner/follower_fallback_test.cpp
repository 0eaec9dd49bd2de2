// What a follower flies when its problem has no feasible point: a braking plan within the
// acceleration limits, and the candidate that keeps clearance best (thesis 4.5, 5.2.1).

#include <gtest/gtest.h>

#include <cmath>

#include "vleader/planner/follower_problem.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

constexpr double kDt = 0.25;

TEST(FollowerFallback, BrakingPlanStopsAsFastAsTheLimitsAllow) {
  MotionLimits lim;  // 1 m/s² for v_t and v_n, 2 rad/s² for ω
  const auto p = brakingPlan({0.0, 0.8, -0.3, 0.5, kDt}, lim, 5, kDt);
  ASSERT_EQ(p.size(), 5u);
  const double vt[5] = {0.55, 0.30, 0.05, 0.0, 0.0};
  const double vn[5] = {-0.05, 0.0, 0.0, 0.0, 0.0};
  for (int j = 0; j < 5; ++j) {
    // Sums of multiples of 0.25: exact up to rounding of the differences.
    EXPECT_NEAR(p[j].vt, vt[j], 1e-12) << j;
    EXPECT_NEAR(p[j].vn, vn[j], 1e-12) << j;
    EXPECT_NEAR(p[j].omega, 0.0, 1e-12) << j;  // 0.5 rad/s − 2 rad/s² · 0.25 s
    EXPECT_DOUBLE_EQ(p[j].alpha, 0.0);
    EXPECT_DOUBLE_EQ(p[j].dt, kDt);
  }
}

// A follower 0.9 m before a wall, its desired positions 3 m ahead beyond reach of the deviation
// bound: no plan is feasible.
FollowerProblemSetup blockedFollower(const DistanceField& field) {
  FollowerProblemSetup s;
  s.start = Pose{{0.0, 0.0, 1.0}, 0.0};
  s.current = {0.0, 0.8, 0.0, 0.0, kDt};
  s.horizon = 4;
  s.dt = kDt;
  s.field = &field;
  for (int k = 1; k <= 4; ++k) {
    s.desired.emplace_back(3.0 + 0.25 * k, 0.0, 1.0);
    s.reference.push_back({0.0, 1.0, 0.0, 0.0, kDt});
  }
  return s;
}

std::vector<ControlElement> cruise(double vt) {
  return std::vector<ControlElement>(4, {0.0, vt, 0.0, 0.0, kDt});
}

TEST(FollowerFallback, SafestPlanKeepsClearanceBeforeAnythingElse) {
  const DistanceField field({makeBox("wall", {1.4, 0.0, 1.0}, {1.0, 4.0, 3.0})});  // face at x = 0.9
  const FollowerProblem fp(blockedFollower(field));
  const auto brake = brakingPlan(fp.setup().current, fp.setup().limits, 4, kDt);
  // Flying on at 1 m/s reaches x = 1.0: into the wall. It is closer to the desired positions (a
  // smaller violation of the deviation rows) but the braking plan keeps clearance.
  ASSERT_LT(fp.clearanceMargin(fp.pack(cruise(1.0))), 0.0);
  ASSERT_GE(fp.clearanceMargin(fp.pack(brake)), 0.0);
  ASSERT_GT(maxViolation(fp, fp.pack(brake)),
            1e-4);  // infeasible too: the desired positions are out of reach
  EXPECT_EQ(safestPlan(fp, {cruise(1.0), brake})[0].vt, brake[0].vt);
  // Among plans that keep clearance, the one closer to feasible: cruising at 0.3 m/s ends 0.3 m on,
  // braking 0.225 m, so the last desired position (x = 4) is (3.7)² − 0.5² vs (3.775)² − 0.5² away
  // in the deviation rows, the largest violation of both.
  const auto slow = cruise(0.3);
  ASSERT_GE(fp.clearanceMargin(fp.pack(slow)), 0.0);
  EXPECT_LT(maxViolation(fp, fp.pack(slow)), maxViolation(fp, fp.pack(brake)));
  EXPECT_EQ(safestPlan(fp, {brake, slow})[0].vt, slow[0].vt);
  EXPECT_EQ(safestPlan(fp, {slow, brake})[0].vt, slow[0].vt);
}

}  // namespace
}  // namespace vleader
