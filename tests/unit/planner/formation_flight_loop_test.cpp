// The closed loop's phases one at a time (thesis 4.1, 5.2): a real formation of three followers
// beside a box, the real leader planner and follower solver (SLSQP), the real distance field.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formation_flight_loop.hpp"
#include "vleader/planner/initial_trajectory.hpp"

namespace vleader {
namespace {

constexpr double kDt = 0.25;
constexpr double kPi = 3.14159265358979323846;

int countEvents(const FlightResult& r, EventType type, const std::string& robot = "") {
  int c = 0;
  for (const auto& e : r.events)
    if (e.type == type && (robot.empty() || e.robot == robot)) ++c;
  return c;
}

// Three followers (two abreast, one behind) of a leader at (0, 0, 1.5) heading east, and a box
// whose face is 0.55 m left of the left follower's place.
FlightSetup smallSetup(const Eigen::Vector3d& goal) {
  FlightSetup s;
  s.start = Pose{{0.0, 0.0, 1.5}, 0.0};
  s.goal = goal;
  s.formation = prepareFormation({{{0.4, 0.3, 0.0}, {0.4, -0.3, 0.0}, {0.8, 0.0, 0.0}}, 0.2});
  const Eigen::Vector3d left = desiredPositionStraight(s.start, s.formation.offsets[0]);
  s.obstacles = {makeBox("block", {left.x(), left.y() + 1.05, 1.5}, {1.0, 1.0, 3.0})};
  s.leader.dt = kDt;
  s.max_time = 30.0;
  return s;
}

// The leader's initial extended vector: straight to the goal (thesis 4.4).
void straightInitial(FlightSetup& s) {
  const auto legs = legsThroughWaypoints(s.start, {s.goal}, s.formation.migration, WaypointOptions{});
  s.initial = layOutExtendedVector(legs, s.leader, s.limits, &s.variable_elements);
}

// A plan whose first element asks for a rotation maneuver by α (thesis 5.2), then flies on at
// 0.5 m/s: N fixed elements and 4 variable ones of 1 s.
void maneuverInitial(FlightSetup& s, double alpha) {
  s.initial.assign(s.leader.horizon_fixed, ControlElement{0.0, 0.5, 0.0, 0.0, kDt});
  s.initial[0].alpha = alpha;
  for (int j = 0; j < 4; ++j) s.initial.push_back({0.0, 0.5, 0.0, 0.0, 1.0});
  s.variable_elements = 4;
}

// Hover elements only: a leader that is already at its goal never flies them.
void hoverInitial(FlightSetup& s) {
  s.initial.assign(s.leader.horizon_fixed, ControlElement{0.0, 0.0, 0.0, 0.0, kDt});
  s.variable_elements = 0;
}

// The small setup flying east to (6, 0, 1.5) along its straight initial trajectory, begun.
class StraightFlight : public ::testing::Test {
 protected:
  static FlightSetup straightSetup() {
    FlightSetup s = smallSetup({6.0, 0.0, 1.5});
    straightInitial(s);
    return s;
  }
  StraightFlight() : s(straightSetup()), flight(s), N(s.follower.horizon) { flight.begin(); }

  const FlightSetup s;
  FormationFlight flight;
  const int N;
};

double angleOf(const Eigen::Vector3d& v) { return std::atan2(v.y(), v.x()); }

double wrapped(double a) { return std::remainder(a, 2.0 * kPi); }

// 5.2.1–5.2.3: a plan whose first element asks for α = 1.2 rad. The formation hovers for the
// migration time (it starts at rest in place, so settled at t = 0), the leader moves on the
// circle by α, every heading turns by α and the desired positions stay where they were.
TEST(FormationFlightLoop, RotationManeuverMigratesOnTheCircleByTheAskedAngle) {
  FlightSetup s = smallSetup({-3.0, 6.0, 1.5});
  const double alpha = 1.2;
  maneuverInitial(s, alpha);
  FormationFlight flight(s);
  flight.begin();
  // t = 0 and t = 0.25: hovering, not yet the migration time (0.5 s) since settling at t = 0.
  ASSERT_TRUE(flight.step());
  ASSERT_TRUE(flight.step());
  ASSERT_EQ(flight.result().rotation_maneuvers, 0);
  EXPECT_NEAR(flight.time(), 2 * kDt, 1e-12);

  const Pose before = flight.leaderPose();
  const FormationGeometry old_formation = flight.formationGeometry();
  std::vector<Eigen::Vector3d> desired_before;
  std::vector<double> yaw_before;
  std::vector<Eigen::Vector3d> at_hover;
  for (int i = 0; i < 3; ++i) {
    at_hover.push_back(flight.followerStates()[i].pose.position);
    desired_before.push_back(flight.leaderPath().desiredPosition(old_formation.offsets[i]));
    yaw_before.push_back(flight.followerStates()[i].pose.yaw);
  }
  flight.refreshKnown();
  ASSERT_FALSE(flight.hoverForManeuver());  // migrated: no longer hovering

  const FlightResult& r = flight.result();
  ASSERT_EQ(r.rotation_maneuvers, 1);
  ASSERT_EQ(countEvents(r, EventType::RotationManeuver), 1);
  const Event& e = r.events.back();
  ASSERT_EQ(e.type, EventType::RotationManeuver);
  EXPECT_DOUBLE_EQ(e.alpha, alpha);
  // Hover from t = 0 to t = 0.5: the migration time exactly (sums of Δt = 0.25, exact in binary).
  EXPECT_DOUBLE_EQ(e.hover_time, s.leader.migration_time);
  // The circle is where the followers are (5.2.2): centred on the midpoint of the farthest pair
  // (f1 and f2, 0.6 m apart; f3 is 0.5 m from each) at the leader's height. They hovered at rest
  // in their places, drifting by well under a centimetre, so the radius is the formation's own
  // d_max/2 + r_s (never less: thesis 5.1).
  const Eigen::Vector3d mid = 0.5 * (at_hover[0] + at_hover[1]);
  EXPECT_LT((e.center.head<2>() - mid.head<2>()).norm(), 1e-12);
  EXPECT_NEAR(e.center.z(), before.position.z(), 1e-12);
  EXPECT_GE(e.radius, s.formation.circle_radius - 1e-12);
  EXPECT_NEAR(e.radius, s.formation.circle_radius, 0.01);

  // On the circle at the old heading's angle plus α (5.2.2's formula: exact up to rounding).
  const Pose& after = flight.leaderPose();
  EXPECT_NEAR((after.position - e.center).norm(), e.radius, 1e-9);
  EXPECT_NEAR(wrapped(angleOf(after.position - e.center) - before.yaw - alpha), 0.0, 1e-9);
  EXPECT_NEAR(wrapped(after.yaw - before.yaw - alpha), 0.0, 1e-12);
  EXPECT_NEAR(after.position.z(), before.position.z(), 1e-12);

  // 5.2.3: new offsets, whose desired positions behind the migrated leader are the old ones.
  const FormationGeometry& now = flight.formationGeometry();
  double moved = 0.0;
  for (int i = 0; i < 3; ++i) {
    moved = std::max(moved, std::hypot(now.offsets[i].p - old_formation.offsets[i].p,
                                       now.offsets[i].q - old_formation.offsets[i].q));
    EXPECT_LT((flight.leaderPath().desiredPosition(now.offsets[i]) - desired_before[i]).norm(), 1e-9) << i;
    EXPECT_NEAR(wrapped(flight.followerStates()[i].pose.yaw - yaw_before[i] - alpha), 0.0, 1e-12) << i;
  }
  EXPECT_GT(moved, 0.1);  // a 69° turn moves offsets of 0.3–0.8 m by decimetres
  // The plan's maneuver is done: its first element no longer asks for one.
  EXPECT_EQ(flight.leaderPlan()[0].alpha, 0.0);
}

// Thesis 5.2.1's complete hover needs every follower stopped at its place; one that cannot get
// there (held 0.3 m behind it, more than half the deviation bound) must not stall the flight:
// after max_hover_time the leader migrates anyway, and the event says the hover did not settle.
TEST(FormationFlightLoop, HoverThatDoesNotSettleMigratesAtTheTimeout) {
  FlightSetup s = smallSetup({-3.0, 6.0, 1.5});
  maneuverInitial(s, 1.2);
  s.max_hover_time = 0.75;
  FormationFlight flight(s);
  flight.begin();
  auto holdBack = [&flight] {
    FormationFlight::Follower& f = flight.followerState(2);
    f.pose.position = flight.leaderPath().desiredPosition(flight.formationGeometry().offsets[2]) -
                      Eigen::Vector3d(0.3, 0.0, 0.0);
    f.control = ControlElement{0.0, 0.0, 0.0, 0.0, kDt};
  };
  holdBack();
  for (int k = 0; k < 3; ++k) {  // t = 0, 0.25, 0.5: hovering
    ASSERT_TRUE(flight.step()) << k;
    ASSERT_EQ(flight.result().rotation_maneuvers, 0) << k;
    holdBack();
  }
  ASSERT_TRUE(flight.step());  // t = 0.75: the timeout
  const FlightResult& r = flight.result();
  ASSERT_EQ(r.rotation_maneuvers, 1);
  ASSERT_EQ(countEvents(r, EventType::RotationManeuver), 1);
  for (const auto& e : r.events)
    if (e.type == EventType::RotationManeuver) {
      EXPECT_DOUBLE_EQ(e.t, 0.75);
      EXPECT_DOUBLE_EQ(e.hover_time, 0.75);
      EXPECT_EQ(e.message, "hover did not settle within max_hover_time");
    }
}

// The goal rule (thesis 4.4 with the settle rule of FlightSetup): the leader within tolerance is
// not enough, the followers must be in place and stopped; until the settle time runs out.
TEST(FormationFlightLoop, GoalCountsOnlyWithTheLeaderThereAndTheFollowersSettled) {
  {  // Followers at rest in place, the leader 1 m short of the goal: not reached.
    FlightSetup s = smallSetup({1.0, 0.0, 1.5});
    straightInitial(s);
    FormationFlight flight(s);
    flight.begin();
    EXPECT_FALSE(flight.goalReached());
    EXPECT_FALSE(flight.atGoal());
  }
  // The leader on its goal, follower 1 in place but moving at 0.6 m/s: not yet.
  FlightSetup s = smallSetup({0.1, 0.0, 1.5});
  hoverInitial(s);
  FormationFlight flight(s);
  flight.begin();
  flight.followerState(0).control = ControlElement{0.0, 0.6, 0.0, 0.0, kDt};
  EXPECT_FALSE(flight.goalReached());
  EXPECT_TRUE(flight.atGoal());
  // The leader hovers on the goal; the follower brakes (1 m/s²: 0.6 s) and holds its place, and
  // the flight ends reached at the first step where it has.
  while (flight.step()) ASSERT_LE(flight.time(), s.settle_time);
  const FlightResult& r = flight.result();
  EXPECT_EQ(r.status, FlightStatus::ReachedGoal);
  EXPECT_GE(flight.time(), 0.5);  // 0.6 m/s cannot drop to 0.05 m/s in fewer than 3 elements
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::hypot(flight.followerStates()[i].control.vt, flight.followerStates()[i].control.vn),
              s.settle_speed) << i;
    EXPECT_LE(flight.deviation(i), s.follower.max_deviation) << i;
  }
  EXPECT_LE((flight.leaderPose().position - s.goal).norm(), s.goal_tolerance);
}

// When the settle time runs out: a follower still moving ends the flight not settled, one not in
// place ends it formation_broken (the leader alone at the goal is not the formation there).
TEST(FormationFlightLoop, SettleTimeoutEndsNotSettledOrBroken) {
  {
    FlightSetup s = smallSetup({0.1, 0.0, 1.5});
    hoverInitial(s);
    s.settle_time = 0.0;
    FormationFlight flight(s);
    flight.begin();
    flight.followerState(0).control = ControlElement{0.0, 0.6, 0.0, 0.0, kDt};
    ASSERT_TRUE(flight.step());  // t = 0: the settle time has not yet run out (0 ≤ 0)
    // One element of braking leaves at least 0.6 − 0.25 m/s: moving; 0.15 m on: in place.
    ASSERT_FALSE(flight.step());
    EXPECT_DOUBLE_EQ(flight.time(), kDt);
    EXPECT_EQ(flight.result().status, FlightStatus::NotSettled);
    EXPECT_NE(flight.result().status_message.find("still moving"), std::string::npos);
  }
  FlightSetup s = smallSetup({0.1, 0.0, 1.5});
  hoverInitial(s);
  s.settle_time = 0.3;
  FormationFlight flight(s);
  flight.begin();
  // 0.8 m behind its place (beyond the 0.5 m bound, within the 1 m break distance); from rest at
  // 1 m/s² it covers at most 0.125 m by t = 0.5, the first step after the settle time.
  flight.followerState(2).pose.position.x() -= 0.8;
  ASSERT_TRUE(flight.step());
  ASSERT_TRUE(flight.step());
  ASSERT_FALSE(flight.step());
  EXPECT_DOUBLE_EQ(flight.time(), 2 * kDt);
  EXPECT_EQ(flight.result().status, FlightStatus::FormationBroken);
  EXPECT_NE(flight.result().status_message.find("not in place"), std::string::npos);
  EXPECT_GT(flight.deviation(2), s.follower.max_deviation);
}

// Thesis 4.5's fallback: follower 1 pushed to 0.2 m (centre) from the box, inside the clearance
// its problem requires (robot radius + safety distance + margin = 0.38 m) and unable to leave it
// within one element (1 m/s² from rest: 3 cm), so no plan is feasible. It flies the plan that
// keeps clearance best, never closer to the box than it is; the failure is logged and counted and
// the other followers are not affected.
TEST_F(StraightFlight, InfeasibleFollowerFliesTheSafestPlanAndTheFailureIsLogged) {
  const Eigen::Vector3d place = flight.followerStates()[0].pose.position;
  flight.followerState(0).pose.position.y() = place.y() + 0.55 - 0.2;  // the box face is 0.55 m left
  const double now = flight.knownField().query(flight.followerStates()[0].pose.position, s.robot_radius).distance;
  ASSERT_NEAR(now, 0.2 - s.robot_radius, 1e-9);

  const bool hovering = flight.leaderStep();
  flight.predictLeader(hovering);
  flight.solveFollowers();

  const FlightResult& r = flight.result();
  EXPECT_EQ(countEvents(r, EventType::SolverFailure, "f1"), 1);
  EXPECT_EQ(r.follower_solver_failures, 1);
  EXPECT_EQ(r.follower_fallbacks, 1);
  for (const char* other : {"f2", "f3"}) {
    EXPECT_EQ(countEvents(r, EventType::SolverFailure, other), 0) << other;
    EXPECT_EQ(countEvents(r, EventType::Fallback, other), 0) << other;
  }
  // Every follower's solve is logged, the failed one too.
  EXPECT_EQ(r.follower_solve_ms.size(), 3u);
  EXPECT_EQ(r.objectives.size(), 4u);  // the leader's re-plan and three followers

  // The plan flown keeps it at least as far from the box as it is at every element end (staying
  // put, the braking plan, is one of the candidates), and within the acceleration limits up to
  // what the solver's tolerance leaves (the safest candidate may be its infeasible last iterate:
  // a few mm/s).
  const auto& f = flight.followerStates()[0];
  ASSERT_EQ(static_cast<int>(f.plan.size()), s.follower.horizon);
  Pose p = f.pose;
  ControlElement prev = f.control;
  for (const auto& c : f.plan) {
    EXPECT_LE(std::abs(c.vt - prev.vt), s.limits.accel_max * kDt + 0.01);
    EXPECT_LE(std::abs(c.vn - prev.vn), s.limits.accel_max * kDt + 0.01);
    p = propagate(p, c.vt, c.vn, c.omega, c.dt);
    EXPECT_GE(flight.knownField().query(p.position, s.robot_radius).distance, now - 1e-9);
    prev = c;
  }
}

// The broad phase of mutual avoidance drops only robots that cannot matter this step: follower 1
// can move at most kΔt·hypot(v_t,max, v_n,max) by element k, and another robot counts only within
// the penalty range 2r + D (1.3 m here, beyond the 0.34 m separation rows). A robot just beyond
// that at every k is dropped, and putting it back changes neither the objective nor any
// violation of any plan within the control bounds; one that comes within reach at the last
// element only is kept.
TEST_F(StraightFlight, BroadPhaseDropsOnlyRobotsThatCannotMatter) {
  const Eigen::Vector3d here = flight.followerStates()[0].pose.position;
  const double speed = std::hypot(s.limits.vt_max, s.limits.vn_max);
  const double range = 2.0 * s.robot_radius + s.follower.detection_distance;
  ASSERT_GT(range, s.min_separation + flight::kFollowerSeparationMargin);
  std::vector<Eigen::Vector3d> far(N), near(N);
  for (int k = 0; k < N; ++k)  // south of it, 5 cm out of reach at every element end
    far[k] = here - Eigen::Vector3d(0.0, range + (k + 1) * kDt * speed + 0.05, 0.0);
  near = far;
  near[N - 1].y() += 0.1;
  FormationFlight::Predictions predicted{far, far, near};
  FollowerReference ref;
  for (int k = 1; k <= N; ++k) {
    ref.desired.push_back(here + Eigen::Vector3d(0.25 * k, 0.0, 0.0));
    ref.controls.push_back({0.0, 1.0, 0.0, 0.0, kDt});
  }
  const FollowerProblemSetup fs = flight.followerSetup(0, ref, predicted);
  ASSERT_EQ(fs.others.size(), 1u);
  EXPECT_EQ(fs.others[0].back(), near.back());

  FollowerProblemSetup with = fs;
  with.others.push_back(far);
  const FollowerProblem dropped(fs), kept(with);
  int plans = 0;
  for (double vt : {s.limits.vt_min, s.limits.vt_max})
    for (double vn : {-s.limits.vn_max, 0.0, s.limits.vn_max})
      for (double omega : {-s.limits.omega_max, 0.0, s.limits.omega_max}) {
        const std::vector<ControlElement> plan(N, ControlElement{0.0, vt, vn, omega, kDt});
        const Eigen::VectorXd x = dropped.pack(plan);
        EXPECT_EQ(dropped.terms(x).total, kept.terms(x).total) << vt << " " << vn << " " << omega;
        EXPECT_EQ(maxViolation(dropped, x), maxViolation(kept, x)) << vt << " " << vn << " " << omega;
        ++plans;
      }
  EXPECT_EQ(plans, 18);
}

// Jacobi plans keep their separation from the others' previous plans only. Follower 2, turned
// north, is handed a plan that flies through follower 1 (hovering at its place 0.6 m north):
// that plan is solved again against follower 1's new plan (the real solver) and keeps the
// separation the rows ask for at every element end; the followers without a conflict keep
// their plans, and the predictions end as the final plans.
TEST_F(StraightFlight, PlansInConflictAreSolvedAgainstTheEarlierFollowersNewPlans) {
  flight.followerState(1).pose.yaw = kPi / 2;
  flight.predictLeader(flight.leaderStep());
  const FormationFlight::StepPath step = flight.stepPath();
  FormationFlight::Predictions predicted = flight.predictFollowers();
  std::vector<FormationFlight::FollowerOutcome> outcomes(3);
  const std::vector<ControlElement> hover(N, ControlElement{0.0, 0.0, 0.0, 0.0, kDt});
  const std::vector<ControlElement> north(N, ControlElement{0.0, 0.25, 0.0, 0.0, kDt});
  outcomes[0].plan = hover;
  outcomes[1].plan = north;
  outcomes[2].plan = hover;
  // Check the set-up: follower 2's plan comes within the separation of follower 1's.
  auto track = [&](int i, const std::vector<ControlElement>& plan) {
    std::vector<Eigen::Vector3d> out;
    Pose p = flight.followerStates()[i].pose;
    for (const auto& c : plan) out.push_back((p = propagate(p, c.vt, c.vn, c.omega, c.dt)).position);
    return out;
  };
  const double sep = s.min_separation + flight::kFollowerSeparationMargin;
  auto closest = [&](const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
    double d = 1e300;
    for (int k = 0; k < N; ++k) d = std::min(d, (a[k] - b[k]).norm());
    return d;
  };
  ASSERT_LT(closest(track(0, hover), track(1, north)), sep - 0.1);

  flight.resolveConflicts(step, predicted, outcomes);
  EXPECT_EQ(outcomes[0].plan[0].vt, 0.0);  // no earlier follower: never re-solved
  EXPECT_EQ(outcomes[2].plan[0].vt, 0.0);  // f3 is 0.5 m from both: no conflict
  ASSERT_EQ(static_cast<int>(outcomes[1].plan.size()), N);
  EXPECT_NE(outcomes[1].plan[N - 1].vt, 0.25);
  // sep² − 1e-4 is what the rows accept as feasible: sep − 1.5e-4 m.
  EXPECT_GE(closest(track(0, outcomes[0].plan), track(1, outcomes[1].plan)), sep - 2e-4);
  for (int i = 0; i < 3; ++i) {
    const auto final_track = track(i, outcomes[i].plan);
    for (int k = 0; k < N; ++k) EXPECT_LT((predicted[i][k] - final_track[k]).norm(), 1e-12) << i << " " << k;
  }
}

// The bounded horizon (LeaderSettings::max_variable_elements): a 40 m flight whose straight
// initial trajectory has far more variable elements than a window of 4. At every step the plan
// holds at most N + 4 elements (each re-plan's problem stays that size), the reserved elements
// join as the first are flown, and the formation still reaches the goal.
TEST(FormationFlightLoop, ALongFlightIsPlannedInABoundedWindow) {
  FlightSetup s = smallSetup({40.0, 0.0, 1.5});
  s.obstacles.clear();
  s.leader.dt_max = 2.0;
  s.leader.max_variable_elements = 4;
  s.max_time = 120.0;
  straightInitial(s);
  ASSERT_GT(s.variable_elements, 12);  // 40 m at ≤ 2 s per element: at least three windows' worth
  FormationFlight flight(s);
  flight.begin();
  const std::size_t window = static_cast<std::size_t>(s.leader.horizon_fixed + 4);
  std::size_t largest = 0;
  while (flight.step()) largest = std::max(largest, flight.leaderPlan().size());
  const FlightResult r = flight.finish();
  EXPECT_LE(largest, window);
  EXPECT_EQ(largest, window);  // the window is used, not only bounded
  EXPECT_EQ(r.status, FlightStatus::ReachedGoal) << r.status_message;
  EXPECT_LE((flight.leaderPose().position - s.goal).norm(), s.goal_tolerance + 1e-9);
}

}  // namespace
}  // namespace vleader
