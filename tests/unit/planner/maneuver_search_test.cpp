// Maneuvers the optimiser chooses (thesis 5.2, 5.3): turns found and flown as maneuvers, a turn
// too sharp for an arc ending as a maneuver, and the SQP's feasible-iterate mode (thesis 4.2)
// keeping every accepted iterate clear of the obstacles.

#include <gtest/gtest.h>

#include <cmath>

#include "maneuver_search.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

TEST(FindTurns, ARunOfElementsTurningOneWayIsOneTurn) {
  std::vector<ControlElement> e(6, ControlElement{0.0, 0.8, 0.0, 0.0, 0.5});
  for (int j = 2; j <= 4; ++j) e[j].omega = 0.6;  // 3 × 0.6 rad/s × 0.5 s = 0.9 rad
  const auto turns = findTurns(e, 0.1, 0.7);
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_EQ(turns[0].first, 2);
  EXPECT_EQ(turns[0].last, 4);
  EXPECT_NEAR(turns[0].heading_change, 0.9, 1e-12);
  EXPECT_TRUE(findTurns(e, 0.1, 1.0).empty());  // below the minimum change: a curve stays a curve

  const auto m = turnAsManeuver(e, turns[0]);
  EXPECT_NEAR(m[3].alpha, 0.9, 1e-12);  // at the middle element
  for (int j = 2; j <= 4; ++j) EXPECT_EQ(m[j].omega, 0.0);
  EXPECT_EQ(m[0].omega, 0.0);
}

// An L-shaped corridor 1.8 m wide (inner faces at y = ±0.9, then x = 3.1 and 4.9 going north) and
// a leader that cannot fly slower than 0.9 m/s nor turn faster than 0.18 rad/s: its tightest arc
// has a radius of 5 m. An arc keeping 0.35 m (robot radius + safety distance) from the walls has
// its centre at (4.55 − R, R − 0.55) and must start at x = 4.55 − R ≥ 0 (the start): R ≤ 4.55.
// Only a rotation maneuver turns the formation there.
struct LCorner {
  DistanceField field{{makeBox("south", {2.0, -1.15, 1.5}, {9.0, 0.5, 20.0}),
                       makeBox("inner", {0.8, 2.95, 1.5}, {4.6, 4.1, 20.0}),
                       makeBox("east", {5.15, 1.85, 1.5}, {0.5, 6.3, 20.0}),
                       makeBox("west", {-1.25, 0.0, 1.5}, {0.5, 1.8, 20.0})}};
  LeaderProblemSetup setup;
  MotionLimits limits;
  LCorner() {
    limits.vt_min = 0.9;
    limits.omega_max = 0.18;
    setup.start = Pose{{0.0, 0.0, 1.5}, 0.0};
    setup.current = {0.0, 0.9, 0.0, 0.0, 0.25};
    setup.goal = {4.0, 4.0, 1.5};
    setup.field = &field;
    setup.formation = prepareFormation({{{0.3, 0.25, 0}, {0.3, -0.25, 0}}, 0.2});
    setup.limits = limits;
    setup.settings.dt = 0.25;
    setup.settings.formation_rows = true;  // the formation must fit the corner, not the leader alone
  }
  std::vector<ControlElement> guess(CornerStyle corners) {
    WaypointOptions w;
    w.corners = corners;
    w.speed = 0.9;
    w.arc_radius = 5.0;
    const auto legs = legsThroughWaypoints(setup.start, {{4.0, 0.0, 1.5}, {4.0, 4.0, 1.5}},
                                           setup.formation.migration, w);
    int M = 0;
    auto e = layOutExtendedVector(legs, setup.settings, limits, &M);
    setup.variable_elements = M;
    return e;
  }
};

TEST(InsertManeuvers, ATurnTooSharpForAnArcEndsAsAManeuverAtTheTurn) {
  LCorner c;
  const std::vector<ControlElement> arc = c.guess(CornerStyle::Arc);
  ASSERT_EQ(countManeuvers(arc), 0);
  ASSERT_FALSE(LeaderPlanner::judge(c.setup, arc).feasible) << "the arc must not fit the corner";
  LeaderPlanner planner;
  const LeaderPlan plan = planner.solve(c.setup, arc, false);
  ASSERT_TRUE(plan.feasible) << plan.summary.message << ", clearance " << plan.clearance.min_clearance;
  // The converged plan (a KKT point, not an iteration cap) turns the formation left by one
  // maneuver, at the corner: the leader is within the corner square (x ∈ [3.1, 4.9],
  // y ∈ [−0.9, 0.9]) when it starts. The maneuver takes what the arcs of ω_max = 0.18 rad/s cannot
  // (about 25° here); the rest of the 90° is curved. (Until its rows covered the leader's start
  // after a migration, this plan's converged form passed 8 cm inside the safety distance just
  // after the maneuver, and the test relied on the iteration cap to stop at a 85° one.)
  EXPECT_TRUE(usable(plan.summary.status)) << plan.summary.message;
  int at_corner = 0, elsewhere = 0;
  Pose p = c.setup.start;
  for (const auto& e : plan.elements) {
    if (std::abs(e.alpha) > kManeuverThreshold) {
      const bool corner = p.position.x() > 3.1 && p.position.x() < 4.9 && std::abs(p.position.y()) < 0.9;
      (corner && e.alpha > 0.0 ? at_corner : elsewhere)++;
    }
    p = endPose(p, {e}, c.setup.formation.migration);
  }
  EXPECT_EQ(at_corner, 1) << plan.summary.message;
  EXPECT_EQ(elsewhere, 0) << plan.summary.message;
}

// From the maneuver guess (feasible), every accepted SQP iterate satisfies every obstacle and
// formation row (thesis 4.2); the rows are checked on the iterates themselves.
TEST(FeasibleIterates, EveryAcceptedIterateKeepsTheObstacleRows) {
  LCorner c;
  c.limits.vt_min = 0.0;
  c.limits.omega_max = 1.0;
  c.setup.current.vt = 0.6;
  c.setup.limits = c.limits;
  const std::vector<ControlElement> guess = c.guess(CornerStyle::Maneuver);
  LeaderProblemSetup st = c.setup;
  st.alpha_free.assign(guess.size(), true);
  st.alpha_fixed.assign(guess.size(), 0.0);
  const LeaderProblem problem(st, guess);
  NlpEvaluation e0;
  problem.evaluate(packElements(guess), false, e0);
  Eigen::VectorXd xl, xu, gl, gu;
  problem.bounds(xl, xu, gl, gu);
  auto minRowSlack = [&](const NlpEvaluation& e) {
    double m = 1e300;
    for (int i = 0; i < problem.numObstacleConstraints(); ++i) m = std::min(m, e.g[i] - gl[i]);
    for (int i = 0; i < problem.numFormationConstraints(); ++i) {
      const int r = problem.formationConstraintIndex() + i;
      m = std::min(m, e.g[r] - gl[r]);
    }
    return m;
  };
  ASSERT_GE(minRowSlack(e0), 0.0) << "the guess must be feasible";

  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  o.feasible_iterates = true;
  o.constraint_tolerance = 1e-4;
  o.max_iterations = 60;
  o.max_step.setZero(problem.numVariables());
  for (int j = 0; j < problem.numElements(); ++j) o.max_step[kElementVars * j + kAlpha] = 0.25;
  int iterates = 0;
  double worst = 1e300, moved = 0.0;
  o.on_iterate = [&](int, const Eigen::VectorXd& x, const NlpEvaluation& e) {
    ++iterates;
    worst = std::min(worst, minRowSlack(e));
    moved = std::max(moved, (x - packElements(guess)).lpNorm<Eigen::Infinity>());
  };
  NlpSolver solver(o);
  const SolveSummary s = solver.solve(problem, packElements(guess));
  EXPECT_GT(iterates, 5) << s.message;  // the test must see the solver move
  EXPECT_GT(moved, 0.1);
  EXPECT_GE(worst, -o.constraint_tolerance) << s.message;
  NlpEvaluation ef;
  problem.evaluate(s.x, false, ef);
  EXPECT_LT(ef.f, e0.f);  // and improve the plan
}

}  // namespace
}  // namespace vleader
