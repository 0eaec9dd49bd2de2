#pragma once
// The closed loop of thesis 4.1 (figure 2) as a class with one method per phase, so each phase
// can be tested on its own (tests/unit/planner/formation_flight_loop_test.cpp). Internal to
// planner/: the public entry point is flyFormation (vleader/planner/formation_flight.hpp).

#include <memory>
#include <string>
#include <vector>

#include "vleader/planner/follower_problem.hpp"
#include "vleader/planner/formation_flight.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace flight {

/// A follower's solve (or a fallback plan) counts as feasible below this largest constraint
/// violation; the rows are distances and squared distances (m, m²), so 1e-4 is far below any
/// clearance that matters.
constexpr double kFeasibleViolation = 1e-4;
/// [m] farther than any flight: with it as the deviation bound the bound row never binds.
constexpr double kNoDeviationBound = 1e3;
/// Failed leader re-plans in a row (from the same infeasible plan) before a fresh plan.
constexpr int kFreshPlanAfter = 4;
/// Added to a follower's safety distance: clearance is constrained at its 2 samples per element,
/// and between them it may pass closer [m].
constexpr double kFollowerSafetyMargin = 0.03;
/// Added to the followers' minimum separation: it is constrained at element ends only, and in
/// between two followers may come closer [m].
constexpr double kFollowerSeparationMargin = 0.04;
/// Clearance and separation are measured on the executed trajectories at this many points per
/// MPC step (Δt/10: 2.5 cm at 1 m/s and Δt = 0.25 s).
constexpr int kMeasureSubsteps = 10;
/// Times are sums of Δt: comparisons of them allow this much rounding [s].
constexpr double kTimeSlack = 1e-9;
/// A re-plan replaces the current plan when its objective is no worse than this.
constexpr double kNoWorse = 1e-9;
/// Before a migration every follower must be within this share of the deviation bound of its
/// place: the migration circle is found from where the followers are (thesis 5.2.2).
constexpr double kHoverPlaceShare = 0.5;
/// A fresh plan (after kFreshPlanAfter failed re-plans) flies its straight leg at this share of
/// v_t,max: the waypoint legs' default (WaypointOptions::speed, 0.8 m/s at v_t,max = 1 m/s), a
/// start the re-plan can speed up or slow down from.
constexpr double kFreshLegSpeedShare = 0.8;
/// The broad phase's reach (withinReach) is widened by this much [m] so that rounding of the
/// distances can never drop a robot exactly at the bound.
constexpr double kReachSlack = 1e-6;
/// Convergence tolerance of a follower solve: the rows are in m and m², so 1e-5 is well below
/// the margins above.
constexpr double kFollowerTolerance = 1e-5;

}  // namespace flight

/// One flight: the state of the closed loop (leader, followers, what is known) and its phases.
/// run() is what flyFormation does: begin(), step() until the flight ends, finish(). The phases
/// are public so that tests can drive one at a time on a real setup.
class FormationFlight {
 public:
  struct Follower {
    Pose pose;
    ControlElement control;
    std::vector<ControlElement> plan;  ///< N elements, warm start
    double place_arc = 0.0;            ///< leader arc of where it is along its place's path (never back)
    double far_since = -1.0;           ///< farther than the break distance since then
    int deviation_event = -1;          ///< index of its open deviation event in FlightResult::events
  };
  using Predictions = std::vector<std::vector<Eigen::Vector3d>>;
  /// What one follower's MPC step produced (solveFollower): filled on a worker thread, merged
  /// into the flight in follower order (mergeFollower), so results do not depend on the threads.
  struct FollowerOutcome {
    std::vector<ControlElement> plan;  ///< the plan it flies (solved, shifted previous, or safest)
    double place_arc = 0.0;
    double solve_ms = 0.0;
    ObjectiveRow objective;
    std::vector<Event> events;
    int fallbacks = 0, solver_failures = 0;
    double deviation = 0.0;  ///< from its desired position at the start of the step
  };
  /// The leader's flown and predicted path of a step, which every follower's reference follows.
  struct StepPath {
    LeaderPath future;                ///< flown, then the prediction appended
    std::vector<double> leader_arcs;  ///< the leader's arc now and at t + kΔt, k = 1..N
    double catch_up_speed = 0.0;      ///< how fast a lagging place may run (followerReference)
  };

  explicit FormationFlight(const FlightSetup& setup);
  FormationFlight(const FormationFlight&) = delete;
  FormationFlight& operator=(const FormationFlight&) = delete;

  FlightResult run();

  // The loop.
  void begin();      ///< what is known at t = 0, the first log rows
  bool step();       ///< one MPC step; false (and nothing flown) when the flight has ended
  FlightResult finish();

  // The phases of a step, in order.
  bool refreshKnown();
  bool measureFormation();
  bool goalReached();
  bool leaderStep();
  bool hoverForManeuver();
  void migrateLeader(bool timed_out);
  void replanLeader();
  void tryWithoutSmallManeuver();
  void predictLeader(bool hovering);
  void solveFollowers();
  /// Every follower's position at t + kΔt (k = 1..N) along its shifted previous plan: what each
  /// follower's problem sees of the others this step (Jacobi: nobody's new plan).
  Predictions predictFollowers() const;
  StepPath stepPath() const;
  /// Follower i's step on its own: reads the flight, writes nothing but the outcome (thread-safe
  /// for distinct i with distinct solvers).
  FollowerOutcome solveFollower(int i, const StepPath& step, const Predictions& predicted,
                                NlpSolver& solver) const;
  FollowerProblemSetup followerSetup(int i, const FollowerReference& reference,
                                     const Predictions& predicted) const;
  /// The broad phase of mutual avoidance: whether another robot predicted at `other` can matter
  /// to follower i's problem this step.
  bool withinReach(int i, const std::vector<Eigen::Vector3d>& other) const;
  void resolveConflicts(const StepPath& step, Predictions& predicted,
                        std::vector<FollowerOutcome>& outcomes) const;
  void mergeFollower(int i, FollowerOutcome& outcome);
  void apply(bool hovering);
  void log();

  // The state, for tests.
  const FlightResult& result() const { return R; }
  double time() const { return t; }
  const Pose& leaderPose() const { return leader; }
  const std::vector<ControlElement>& leaderPlan() const { return plan; }
  const FormationGeometry& formationGeometry() const { return formation; }
  const LeaderPath& leaderPath() const { return path; }
  const std::vector<Pose>& leaderPrediction() const { return lead_pred; }
  const std::vector<Follower>& followerStates() const { return followers; }
  Follower& followerState(int i) { return followers[i]; }
  const DistanceField& knownField() const { return *field; }
  bool atGoal() const { return at_goal; }
  /// Threads the follower solves run on (FlightSetup::threads resolved; 1 with Ipopt followers).
  int followerThreads() const { return static_cast<int>(follower_solvers.size()); }
  /// The distance of follower i from its desired position (thesis 4.5): its place behind the leader.
  double deviation(int i) const;

 private:
  std::vector<Eigen::Vector3d> positions() const;
  void trackDeviation(int i, double dev);
  void logLeaderObjective(const LeaderTerms& lt);
  void restartPlanFromHere();
  LeaderProblemSetup leaderSetup() const;
  std::string maxTimeMessage() const;
  void extendWindow();
  const Eigen::Vector3d& plannedGoal() const;

  const FlightSetup& S;
  const double dt;
  const int n, Nf, n_obs;
  FlightResult R;

  Pose leader;
  ControlElement leader_control;
  std::vector<ControlElement> plan;  // the leader's extended vector
  int M;                             // its variable elements (the shift removes them)
  // The bounded horizon (LeaderSettings::max_variable_elements): the initial trajectory's
  // elements not yet in the plan, from `next_reserved` on, and where each of them ends.
  std::vector<ControlElement> reserved;
  std::vector<Eigen::Vector3d> reserved_ends;
  std::size_t next_reserved = 0;
  Eigen::Vector3d window_goal = Eigen::Vector3d::Zero();  // the plan's goal while elements are reserved
  FormationGeometry formation;       // offsets change at every migration (thesis 5.2.3)
  LeaderPath path;
  std::vector<Follower> followers;
  std::vector<Pose> lead_pred;  // the leader at t + kΔt, k = 1..Nf

  // What the planners know.
  std::vector<bool> known;
  std::unique_ptr<DistanceField> field;
  const DistanceField all_field;

  LeaderPlanner leader_planner;
  // One per follower thread: NlpSolver is not thread-safe, and a solve depends only on its
  // problem and start (no state carried between solves), so any follower may use any of them.
  std::vector<std::unique_ptr<NlpSolver>> follower_solvers;

  double t = 0.0;
  int steps_flown = 0;
  double step_clearance = 1e300;  // the followers' least obstacle distance in the last apply()
  bool force_replan = false;
  int failed_replans = 0;   // consecutive leader re-plans that failed (the leader hovers meanwhile)
  bool discovered = false;  // the next re-plan answers a discovery (and may insert a maneuver)
  double hover_started = -1.0, hover_settled_at = -1.0;
  bool at_goal = false;
  double at_goal_since = -1.0;
};

}  // namespace vleader
