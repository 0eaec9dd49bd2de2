#include "vleader/planner/formation_flight.hpp"

#include "formation_flight_loop.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <exception>
#include <memory>
#include <system_error>
#include <thread>

#include "vleader/common/constants.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/results/robot_name.hpp"

namespace vleader {

const char* toString(FlightStatus s) {
  switch (s) {
    case FlightStatus::ReachedGoal:
      return "reached_goal";
    case FlightStatus::MaxTime:
      return "max_time";
    case FlightStatus::Collision:
      return "collision";
    case FlightStatus::FormationBroken:
      return "formation_broken";
    case FlightStatus::NotSettled:
      return "not_settled";
  }
  return "max_time";
}

using namespace flight;

namespace {

std::vector<ControlElement> hoverPlan(int n, double dt) {
  std::vector<ControlElement> p(n);
  for (auto& e : p) e.dt = dt;
  return p;
}

ControlElement hoverElement(double dt) { return ControlElement{0, 0, 0, 0, dt}; }

std::vector<Eigen::Vector3d> predict(const Pose& start, const std::vector<ControlElement>& plan, int n) {
  std::vector<Eigen::Vector3d> out;
  Pose p = start;
  for (int k = 0; k < n; ++k) {
    if (k < static_cast<int>(plan.size()))
      p = propagate(p, plan[k].vt, plan[k].vn, plan[k].omega, plan[k].dt);
    out.push_back(p.position);
  }
  return out;
}

std::vector<ControlElement> shifted(const std::vector<ControlElement>& plan, double dt) {
  std::vector<ControlElement> out(plan.begin() + (plan.empty() ? 0 : 1), plan.end());
  ControlElement last = plan.empty() ? ControlElement{} : plan.back();
  last.alpha = 0.0;
  last.dt = dt;
  out.push_back(last);
  return out;
}

double speed(const ControlElement& c) { return std::hypot(c.vt, c.vn); }

Event event(EventType type, double t, int robot, std::string message) {
  Event e;
  e.type = type;
  e.t = t;
  if (robot > 0) e.robot = robotName(robot);
  e.message = std::move(message);
  return e;
}

NlpSolverOptions followerSolverOptions(const FollowerSettings& f) {
  NlpSolverOptions o;
  o.algorithm = f.algorithm;
  // A failed follower step flies the shifted last plan (solveFollower). An Ipopt retry of an
  // SLSQP failure costs ~30–100 ms, and the steps that fail are infeasible ones (the desired
  // positions out of reach after a maneuver or a replan), where Ipopt fails too.
  o.sqp_retry = false;
  o.max_iterations = f.max_iterations;
  o.warm_start = true;
  o.tolerance = kFollowerTolerance;
  return o;
}

// The follower threads of a flight: FlightSetup::threads (0: every core), at most one per
// follower; one with Ipopt followers (Ipopt and MUMPS are not thread-safe).
int followerThreadCount(const FlightSetup& setup) {
  if (setup.follower.algorithm == NlpAlgorithm::InteriorPoint) return 1;
  int threads = setup.threads > 0 ? setup.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::min(threads, static_cast<int>(setup.formation.offsets.size()));
  return std::max(threads, 1);
}

// task(i, worker) for every i in 0..count−1, each once, on `workers` threads (the caller is worker
// 0, the others are started here and joined before it returns). Which worker takes which i is
// not fixed; the tasks write only their own slots. An exception of a task is rethrown here, the
// lowest i's first, after every thread has joined.
template <class Task>
void forEachParallel(int count, int workers, const Task& task) {
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto work = [&](int worker) {
    for (int i = next++; i < count; i = next++) {
      try {
        task(i, worker);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(work, w);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: fewer workers take the same tasks, with the same results
    }
  }
  work(0);
  for (auto& th : pool) th.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

FormationFlight::FormationFlight(const FlightSetup& setup)
    : S(setup),
      dt(setup.leader.dt),
      n(static_cast<int>(setup.formation.offsets.size())),
      Nf(setup.follower.horizon),
      n_obs(static_cast<int>(setup.obstacles.size())),
      leader(setup.start),
      plan(setup.initial),
      M(setup.variable_elements),
      formation(setup.formation),
      path(setup.start),
      followers(n),
      known(n_obs, false),
      all_field(setup.obstacles),
      follower_solvers(followerThreadCount(setup)) {
  for (auto& solver : follower_solvers)
    solver = std::make_unique<NlpSolver>(followerSolverOptions(setup.follower));
  // A long initial trajectory is planned in a window of max_variable_elements; the rest waits,
  // each element with the point of the initial trajectory it ends at (the window's goal).
  const int N = setup.leader.horizon_fixed, W = std::max(1, setup.leader.max_variable_elements);
  if (M > W) {
    Pose end = setup.start;
    for (std::size_t k = 0; k < plan.size(); ++k) {
      end = endPose(end, {plan[k]}, formation.migration);
      if (static_cast<int>(k) == N + W - 1) window_goal = end.position;
      if (static_cast<int>(k) >= N + W) {
        reserved.push_back(plan[k]);
        reserved_ends.push_back(end.position);
      }
    }
    plan.resize(N + W);
    M = W;
  }
  R.discovered_at.assign(n_obs, INFINITY);
  R.follower_max_deviation.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    followers[i].pose.position = path.desiredPosition(formation.offsets[i]);
    followers[i].pose.yaw = leader.yaw;
    followers[i].plan = hoverPlan(Nf, dt);
  }
}

std::vector<Eigen::Vector3d> FormationFlight::positions() const {
  std::vector<Eigen::Vector3d> p{leader.position};
  for (const auto& f : followers) p.push_back(f.pose.position);
  return p;
}

// Obstacles become known by time or proximity (docs/architecture.md); true when the known set changed.
bool FormationFlight::refreshKnown() {
  const std::vector<bool> before = known;
  updateDiscoveries(S.obstacles, t, positions(), known);
  bool changed = !field;
  for (int i = 0; i < n_obs; ++i)
    if (known[i] && !before[i]) {
      changed = true;
      R.discovered_at[i] = t;
      if (!S.obstacles[i].knownFromStart() && t > 0.0) {
        Event e = event(EventType::Discovery, t, 0, "obstacle '" + S.obstacles[i].name + "' discovered");
        e.obstacle = S.obstacles[i].name;
        R.events.push_back(e);
      }
    }
  if (changed) {
    std::vector<Obstacle> known_list;
    for (int i = 0; i < n_obs; ++i)
      if (known[i]) known_list.push_back(S.obstacles[i]);
    field = std::make_unique<DistanceField>(known_list);
  }
  return changed;
}

// The distance of follower i from its desired position (thesis 4.5): its place behind the leader.
double FormationFlight::deviation(int i) const {
  return (followers[i].pose.position - path.desiredPosition(formation.offsets[i])).norm();
}

// Every follower's deviation now: the largest per follower, the soft deviation bound's violations
// as events, and the break rule. True when the formation broke.
bool FormationFlight::measureFormation() {
  for (int i = 0; i < n; ++i) {
    Follower& f = followers[i];
    const double dev = deviation(i);
    R.follower_max_deviation[i] = std::max(R.follower_max_deviation[i], dev);
    R.max_deviation = std::max(R.max_deviation, dev);
    trackDeviation(i, dev);
    if (dev <= S.break_distance) {
      f.far_since = -1.0;
      continue;
    }
    if (f.far_since < 0.0) f.far_since = t;
    if (t - f.far_since < S.break_time - kTimeSlack) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "f%d farther than %.2f m from its desired position for %.2f s (now %.2f m)", i + 1,
                  S.break_distance, t - f.far_since, dev);
    Event e = event(EventType::FormationBroken, t, i + 1, buf);
    e.distance = dev;
    e.bound = S.break_distance;
    e.duration = t - f.far_since;
    R.events.push_back(e);
    R.status = FlightStatus::FormationBroken;
    R.status_message = buf;
    return true;
  }
  return false;
}

// The deviation bound is soft (solveFollower retries without it; the formation deforms through
// gaps, thesis 6.2): every episode beyond it is one event, with its largest distance and duration.
void FormationFlight::trackDeviation(int i, double dev) {
  Follower& f = followers[i];
  if (f.deviation_event >= 0) {
    Event& e = R.events[f.deviation_event];
    e.duration = t - e.t;
    e.distance = std::max(e.distance, dev);
  }
  if (dev <= S.follower.max_deviation) {
    f.deviation_event = -1;
    return;
  }
  if (f.deviation_event >= 0) return;
  f.deviation_event = static_cast<int>(R.events.size());
  Event e = event(EventType::Deviation, t, i + 1, "");
  e.distance = dev;
  e.bound = S.follower.max_deviation;
  R.events.push_back(e);
}

// Leader within tolerance (thesis 4.4), then the followers settle in place within the settle
// time; the leader alone at the goal is not the formation at the goal. True when the flight ends.
bool FormationFlight::goalReached() {
  if (!at_goal && (leader.position - S.goal).norm() <= S.goal_tolerance) {
    at_goal = true;
    at_goal_since = t;
  }
  if (!at_goal) return false;
  bool settled = true, in_place = true;
  for (int i = 0; i < n; ++i) {
    settled = settled && speed(followers[i].control) <= S.settle_speed;
    in_place = in_place && deviation(i) <= S.follower.max_deviation;
  }
  if (settled && in_place) {
    R.status = FlightStatus::ReachedGoal;
    return true;
  }
  if (t - at_goal_since <= S.settle_time) return false;
  R.status = in_place ? FlightStatus::NotSettled : FlightStatus::FormationBroken;
  char buf[200];
  std::snprintf(buf, sizeof buf, "the leader is at the goal but the followers %s within %.2f s",
                in_place ? "are still moving" : "are not in place", S.settle_time);
  R.status_message = buf;
  return true;
}

// The leader's move of this step (thesis 4.4, 5.2); true while the formation hovers.
bool FormationFlight::leaderStep() {
  bool hovering = false;
  if (at_goal) {
    leader_control = hoverElement(dt);
    hovering = true;
  } else {
    tryWithoutSmallManeuver();
    if (!plan.empty() && std::abs(plan[0].alpha) > kManeuverThreshold) hovering = hoverForManeuver();
  }
  if (!hovering) {
    if (force_replan || steps_flown % std::max(1, S.leader_replan_every) == 0) replanLeader();
    leader_control = plan[0];
    leader_control.alpha = 0.0;
    plan = shiftExtendedVector(plan, S.leader.horizon_fixed, M, S.leader);
    extendWindow();
  }
  return hovering;
}

// The bounded horizon: as the plan's variable elements are flown, the next reserved elements of
// the initial trajectory join it and the window's goal moves to where the last of them ends.
void FormationFlight::extendWindow() {
  while (next_reserved < reserved.size() && M < std::max(1, S.leader.max_variable_elements)) {
    plan.push_back(reserved[next_reserved]);
    window_goal = reserved_ends[next_reserved];
    ++next_reserved;
    ++M;  // the next periodic re-plan optimises it; until then it is flown as laid out
  }
}

// The goal of the leader's plan: the scenario's, or the window's while elements are reserved.
const Eigen::Vector3d& FormationFlight::plannedGoal() const {
  return next_reserved < reserved.size() ? window_goal : S.goal;
}

// 5.2.1: bring the formation to a hover before the element with α is used; migrate once it has
// settled for the migration time (or the hover timed out). True while still hovering.
bool FormationFlight::hoverForManeuver() {
  leader_control = hoverElement(dt);
  if (hover_started < 0) hover_started = t;
  bool settled = true;
  // A complete hover (5.2.1): every follower stopped at its place, since the migration circle is
  // found from where the followers are (5.2.2).
  for (int i = 0; i < n; ++i)
    settled = settled && speed(followers[i].control) <= S.settle_speed &&
              deviation(i) <= kHoverPlaceShare * S.follower.max_deviation;
  if (settled && hover_settled_at < 0) hover_settled_at = t;
  const bool timed_out = t - hover_started >= S.max_hover_time;
  if ((hover_settled_at >= 0 && t - hover_settled_at >= S.leader.migration_time - kTimeSlack) || timed_out) {
    migrateLeader(timed_out);
    return false;
  }
  return true;
}

// 5.2.2: migrate on the circle of the followers' actual positions at the hover (centre: the
// midpoint of the two farthest apart, radius d_max/2 + r_s; horizontal, at the leader's height);
// 5.2.3: the offsets from the desired positions, which stay where they were.
void FormationFlight::migrateLeader(bool timed_out) {
  const double alpha = plan[0].alpha;
  std::vector<Eigen::Vector3d> actual;
  for (const auto& f : followers)
    actual.emplace_back(f.pose.position.x(), f.pose.position.y(), leader.position.z());
  MigrationCircle circle = migrationCircle(actual, formation.safety_radius);
  // A formation squeezed at the hover (a narrow passage) must not pull the leader in: the radius is
  // never below the formation's own d_max/2 + r_s, so the leader stays in front of it (thesis 5.1).
  circle.radius = std::max(circle.radius, S.formation.circle_radius);
  Event e = event(EventType::RotationManeuver, t, 0, "");
  e.alpha = alpha;
  e.center = circle.center;
  e.radius = circle.radius;
  e.leader_before = leader.position;
  leader = migratedLeader(leader, alpha, circle);
  e.leader_after = leader.position;
  e.hover_time = t - hover_started;
  if (timed_out && hover_settled_at < 0) e.message = "hover did not settle within max_hover_time";
  // 5.2.3 from the desired positions the followers are tracking (on the leader's path, which may
  // have curved before the hover); the planner's model of the next migrations is the circle of
  // the new desired positions.
  std::vector<Eigen::Vector3d> desired;
  for (const auto& o : formation.offsets) desired.push_back(path.desiredPosition(o));
  formation = reshapeFormation(formation, offsetsFromDesired(leader, desired, formation.offsets));
  path.restart(leader);
  for (int i = 0; i < n; ++i) {
    Follower& f = followers[i];
    f.pose.yaw = rotatedHeading(f.pose.yaw, alpha);
    // Where it is along the new path, which extends straight back from the leader: no farther
    // behind than it is from its place.
    f.place_arc = path.nearestArc(f.pose.position, formation.offsets[i], -deviation(i), 0.0);
  }
  plan[0].alpha = 0.0;
  R.events.push_back(e);
  ++R.rotation_maneuvers;
  hover_started = hover_settled_at = -1.0;
  force_replan = true;
}

// The receding-horizon leader solve (thesis 4.1, 4.4), warm-started from the shifted plan; the
// new plan replaces the current one only when it is feasible and no worse. A re-plan after a
// discovery also tries the plan's sharp turns as maneuvers (planner.insert_maneuvers).
void FormationFlight::replanLeader() {
  const LeaderProblemSetup ls = leaderSetup();
  const LeaderPlan lp = leader_planner.solve(ls, plan, true, discovered);
  R.leader_solve_ms.push_back(lp.summary.solve_ms);
  const LeaderPlan current = LeaderPlanner::judge(ls, plan);
  const bool adopted = lp.feasible && (!current.feasible || lp.terms.total <= current.terms.total + kNoWorse);
  if (adopted) {
    if (force_replan)
      R.events.push_back(
          event(EventType::Replan, t, 0, std::string("leader re-planned: ") + toString(lp.summary.status)));
    plan = lp.elements;
  } else if (!current.feasible && current.clearance.min_clearance < S.safety_distance) {
    R.events.push_back(event(
        EventType::Fallback, t, 0, "leader plan infeasible and re-plan failed (" + lp.summary.message + "): hover"));
    ++R.leader_fallbacks;
    // Hover: stop here and try again next step, as the re-plan it was (after a discovery, with
    // the maneuver search; logged when it succeeds).
    plan.insert(plan.begin(), hoverElement(dt));
    if (static_cast<int>(plan.size()) > S.leader.horizon_fixed + M)
      plan.erase(plan.begin() + S.leader.horizon_fixed);
    // Re-plans from the same infeasible plan fail alike: after a few, the next starts afresh.
    if (++failed_replans >= kFreshPlanAfter) restartPlanFromHere();
    force_replan = true;
    return logLeaderObjective(current.terms);
  }
  failed_replans = 0;
  force_replan = discovered = false;
  logLeaderObjective(adopted ? lp.terms : current.terms);
}

// The leader's MPC problem from where it is now (thesis 4.4), warm-started by the caller.
LeaderProblemSetup FormationFlight::leaderSetup() const {
  LeaderProblemSetup ls;
  ls.start = leader;
  ls.current = leader_control;
  ls.goal = plannedGoal();
  ls.goal_tolerance = S.goal_tolerance;
  ls.fixed_elements = S.leader.horizon_fixed;
  ls.variable_elements = M;
  ls.field = field.get();
  ls.formation = formation;
  ls.settings = S.leader;
  ls.settings.max_iterations = S.leader_mpc_iterations;
  ls.limits = S.limits;
  ls.robot_radius = S.robot_radius;
  ls.safety_distance = S.safety_distance;
  ls.flight_volume = S.flight_volume;
  return ls;
}

// Thesis 5.3: inside (−α_min, α_min) the rotation penalty's funnel makes a maneuver a poor way to
// turn (the formation stops and migrates for a small heading change), yet a warm re-plan capped
// at leader_mpc_iterations can leave one on the element about to be flown. Before the formation
// stops for it, the plan without it is solved (that α fixed at 0, everything else re-optimised);
// it replaces the plan when feasible and no costlier, as any re-plan does (replanLeader). With
// optimize_maneuvers off the user's maneuvers are flown as given.
void FormationFlight::tryWithoutSmallManeuver() {
  if (!S.leader.optimize_maneuvers || hover_started >= 0 || plan.empty()) return;
  const double a = std::abs(plan[0].alpha);
  if (a <= kManeuverThreshold || a >= S.leader.rotation_penalty.alpha_min) return;
  const LeaderProblemSetup ls = leaderSetup();
  LeaderProblemSetup without = ls;
  without.alpha_free.assign(plan.size(), true);
  without.alpha_fixed.assign(plan.size(), 0.0);
  without.alpha_free[0] = false;
  std::vector<ControlElement> guess = plan;
  guess[0].alpha = 0.0;
  const LeaderPlan lp = leader_planner.solve(without, guess, true, false);
  R.leader_solve_ms.push_back(lp.summary.solve_ms);
  const LeaderPlan current = LeaderPlanner::judge(ls, plan);
  if (!lp.feasible || (current.feasible && lp.terms.total > current.terms.total + kNoWorse)) return;
  R.events.push_back(event(EventType::Replan, t, 0, "leader re-planned without a maneuver inside the rotation penalty's funnel"));
  plan = lp.elements;
  logLeaderObjective(lp.terms);
}

// A fresh plan from the hovering leader: a straight leg to the goal, turned to by a maneuver at
// rest, laid out as the extended vector as the initial trajectory is (thesis 4.4). It need not be
// feasible; it is a new start for the re-plan, away from the local minimum the failed ones shared.
void FormationFlight::restartPlanFromHere() {
  WaypointOptions o;
  o.speed = kFreshLegSpeedShare * S.limits.vt_max;
  o.limits = S.limits;
  o.dt_min = S.leader.dt_min;
  const auto legs = legsThroughWaypoints(leader, {plannedGoal()}, formation.migration, o);
  if (legs.empty()) return;
  int variable = 0;
  plan = layOutExtendedVector(legs, S.leader, S.limits, &variable);
  M = variable;
  failed_replans = 0;
  R.events.push_back(event(EventType::Replan, t, 0, "leader re-plans from a fresh straight leg to the goal"));
}

// The objective of the plan the leader flies on, at every re-plan (thesis figure 21).
void FormationFlight::logLeaderObjective(const LeaderTerms& lt) {
  R.objectives.push_back({t, robotName(0), lt.total, lt.obstacle, 0.0, lt.curvature, 0.0, 0.0});
}

// Predicted leader poses at t + kΔt (k = 1..Nf) along its plan.
void FormationFlight::predictLeader(bool hovering) {
  lead_pred.clear();
  Pose p = leader;
  const ControlElement c = leader_control;
  lead_pred.push_back(hovering ? leader : propagate(p, c.vt, c.vn, c.omega, dt));
  p = lead_pred.back();
  double tau = 0.0;
  size_t j = 0;
  for (int k = 1; k < Nf; ++k) {
    ControlElement cur{};
    if (!hovering && j < plan.size() && std::abs(plan[j].alpha) <= kManeuverThreshold) cur = plan[j];
    p = propagate(p, cur.vt, cur.vn, cur.omega, dt);
    lead_pred.push_back(p);
    tau += dt;
    while (j < plan.size() && tau >= plan[j].dt - kTimeSlack) {
      tau -= plan[j].dt;
      ++j;
    }
  }
}

// Followers (thesis 4.5), Jacobi: every follower's problem sees the others' shifted previous
// plans, never a plan solved this step, so the followers are independent problems, solved in
// parallel. Two of them may then have moved towards each other; resolveConflicts re-solves those
// in follower order. Outcomes are merged in follower order: the flight does not depend on the
// threads. Each one's reference is its place along the leader's flown and predicted path, re-timed
// when it fell behind (followerReference).
void FormationFlight::solveFollowers() {
  Predictions predicted = predictFollowers();
  const StepPath step = stepPath();
  std::vector<FollowerOutcome> outcomes(n);
  forEachParallel(n, followerThreads(), [&](int i, int worker) {
    outcomes[i] = solveFollower(i, step, predicted, *follower_solvers[worker]);
  });
  resolveConflicts(step, predicted, outcomes);
  for (int i = 0; i < n; ++i) mergeFollower(i, outcomes[i]);
}

// Each Jacobi plan keeps its separation from the others' previous plans only, not from their new
// ones. In follower order, a new plan that comes closer to an earlier follower's final plan than
// the separation rows allow is solved again against the earlier ones' final plans (and the later
// ones' previous plans): Gauss–Seidel for that follower, so every pair keeps the guarantee the
// rows give, and only the followers in conflict pay a second solve. Serial, in a fixed order:
// the result does not depend on the threads. On return predicted[i] is follower i's final plan.
void FormationFlight::resolveConflicts(const StepPath& step, Predictions& predicted,
                                       std::vector<FollowerOutcome>& outcomes) const {
  const double sep = S.min_separation + kFollowerSeparationMargin;
  const double min_d2 = sep * sep - kFeasibleViolation;  // as the rows |P − O|² − d² ≥ 0 judge it
  for (int i = 0; i < n; ++i) {
    std::vector<Eigen::Vector3d> mine = predict(followers[i].pose, outcomes[i].plan, Nf);
    bool conflict = false;
    for (int o = 0; o < i && !conflict; ++o)
      for (int k = 0; k < Nf && !conflict; ++k) conflict = (mine[k] - predicted[o][k]).squaredNorm() < min_d2;
    if (conflict) {
      const double jacobi_ms = outcomes[i].solve_ms;
      outcomes[i] = solveFollower(i, step, predicted, *follower_solvers[0]);
      outcomes[i].solve_ms += jacobi_ms;  // both solves were paid for
      mine = predict(followers[i].pose, outcomes[i].plan, Nf);
    }
    predicted[i] = std::move(mine);
  }
}

FormationFlight::Predictions FormationFlight::predictFollowers() const {
  Predictions predicted(n);
  for (int i = 0; i < n; ++i) predicted[i] = predict(followers[i].pose, shifted(followers[i].plan, dt), Nf);
  return predicted;
}

FormationFlight::StepPath FormationFlight::stepPath() const {
  StepPath sp{path, {path.length()}, 0.0};
  for (int k = 0; k < Nf; ++k) {
    sp.future.append(lead_pred[k]);
    sp.leader_arcs.push_back(sp.future.length());
  }
  // A place that lags may run ahead of the follower's own top speed by no more than the deviation
  // bound over the horizon: a follower on its re-timed place can still meet every desired position.
  sp.catch_up_speed = S.limits.vt_max + S.follower.max_deviation / (Nf * dt);
  return sp;
}

// Mutual avoidance only with the robots that can come within reach this step, so a step costs
// about linearly in the followers. Conservative: another robot enters follower i's problem only
// through its separation rows (|P_k − O_k|² ≥ d_sep², thesis 4.5) and its penalty points (zero
// beyond a clearance of the detection distance, i.e. a centre distance of 2·r + D), both at the
// element ends t + kΔt, k = 1..N. Its controls are bounded (|v_t| ≤ max(|v_t,min|, v_t,max),
// |v_n| ≤ v_n,max), so by t + kΔt follower i is within kΔt·hypot(v_t, v_n) of where it is now
// (thesis 4.3's kinematics: that speed along a curve, the chord no longer than the arc). When
// every O_k is farther than that plus both ranges, no plan within the bounds makes a row active
// or a penalty nonzero: dropping the robot changes neither the feasible set nor the objective.
bool FormationFlight::withinReach(int i, const std::vector<Eigen::Vector3d>& other) const {
  const MotionLimits& L = S.limits;
  const double speed = std::hypot(std::max(std::abs(L.vt_min), std::abs(L.vt_max)), L.vn_max);
  const double range = std::max(S.min_separation + kFollowerSeparationMargin,
                                2.0 * S.robot_radius + S.follower.detection_distance);
  const Eigen::Vector3d& here = followers[i].pose.position;
  for (size_t k = 0; k < other.size(); ++k)
    if ((other[k] - here).norm() <= range + static_cast<double>(k + 1) * dt * speed + kReachSlack) return true;
  return false;
}

FollowerProblemSetup FormationFlight::followerSetup(int i, const FollowerReference& reference,
                                                    const Predictions& predicted) const {
  const Follower& f = followers[i];
  FollowerProblemSetup fs;
  fs.start = f.pose;
  fs.current = f.control;
  fs.horizon = Nf;
  fs.dt = dt;
  fs.desired = reference.desired;
  fs.reference = reference.controls;
  fs.field = field.get();
  for (int o = 0; o < n; ++o)
    if (o != i && withinReach(i, predicted[o])) fs.others.push_back(predicted[o]);
  fs.settings = S.follower;
  fs.limits = S.limits;
  fs.robot_radius = S.robot_radius;
  fs.safety_distance = S.safety_distance + kFollowerSafetyMargin;
  fs.min_separation = S.min_separation + kFollowerSeparationMargin;
  fs.flight_volume = S.flight_volume;
  return fs;
}

// One follower's MPC step: its reference, then the plan it flies (solved, shifted previous, or
// best effort), with what the flight logs of it.
FormationFlight::FollowerOutcome FormationFlight::solveFollower(int i, const StepPath& step,
                                                                const Predictions& predicted,
                                                                NlpSolver& solver) const {
  const Follower& f = followers[i];
  const CurvilinearOffset& o = formation.offsets[i];
  FollowerOutcome out;
  out.place_arc = path.nearestArc(f.pose.position, o, f.place_arc, path.length());
  FollowerReference ref =
      followerReference(step.future, step.leader_arcs, out.place_arc, o, dt, step.catch_up_speed);
  deformAroundObstacles(step.future, o, *field, S.safety_distance + S.robot_radius, ref);
  FollowerProblemSetup fs = followerSetup(i, ref, predicted);
  const std::vector<ControlElement> guess = shifted(f.plan, dt);
  auto problem = std::make_unique<const FollowerProblem>(fs);
  SolveSummary sum = solver.solve(*problem, problem->pack(guess));
  out.solve_ms = sum.solve_ms;
  // The deviation bound is what lets the formation deform (thesis 6.2), not a safety
  // rule: when a desired position comes near an obstacle the bound and the clearance rows can
  // exclude each other, so one retry drops it (the formation term still pulls; measureFormation
  // logs every violation) before the follower falls back.
  if (!usable(sum.status) && sum.max_violation >= kFeasibleViolation) {
    fs.settings.max_deviation = kNoDeviationBound;
    problem = std::make_unique<const FollowerProblem>(fs);
    sum = solver.solve(*problem, problem->pack(guess));
    out.solve_ms += sum.solve_ms;
  }
  const FollowerProblem& fp = *problem;
  if (usable(sum.status) || sum.max_violation < kFeasibleViolation) {
    out.plan = fp.elements(sum.x);
  } else if (maxViolation(fp, fp.pack(guess)) < kFeasibleViolation) {
    out.plan = guess;
    out.fallbacks = 1;
    out.events.push_back(event(EventType::Fallback, t, i + 1,
                               "follower solve " + std::string(toString(sum.status)) + ": shifted previous plan"));
  } else {
    out.plan = safestPlan(fp, {fp.elements(sum.x), guess, brakingPlan(f.control, S.limits, Nf, dt)});
    out.fallbacks = out.solver_failures = 1;
    out.events.push_back(event(EventType::SolverFailure, t, i + 1,
                               "follower solve " + std::string(toString(sum.status)) + ", violation " +
                                   std::to_string(sum.max_violation)));
  }
  const FollowerTerms ft = fp.terms(fp.pack(out.plan));
  out.deviation = deviation(i);
  out.objective = {t, robotName(i + 1), ft.total, ft.obstacle, ft.formation, ft.curvature, ft.control, out.deviation};
  return out;
}

// Follower i's outcome into the flight, in follower order.
void FormationFlight::mergeFollower(int i, FollowerOutcome& outcome) {
  Follower& f = followers[i];
  f.plan = std::move(outcome.plan);
  f.place_arc = outcome.place_arc;
  R.follower_solve_ms.push_back(outcome.solve_ms);
  for (auto& e : outcome.events) R.events.push_back(std::move(e));
  R.follower_fallbacks += outcome.fallbacks;
  R.follower_solver_failures += outcome.solver_failures;
  R.objectives.push_back(outcome.objective);
  // The deviation the follower starts this step from counts too: after a migration the leader's
  // path, and with it the desired position, has moved since the last measurement.
  R.follower_max_deviation[i] = std::max(R.follower_max_deviation[i], outcome.deviation);
  R.max_deviation = std::max(R.max_deviation, outcome.deviation);
}

// Apply the first elements; measure clearance and separation on the way (every Δt/10).
void FormationFlight::apply(bool hovering) {
  const Pose leader_before = leader;
  const ControlElement lc = hovering ? hoverElement(dt) : leader_control;
  std::vector<Pose> fbefore(n);
  for (int i = 0; i < n; ++i) fbefore[i] = followers[i].pose;
  step_clearance = 1e300;
  for (int sub = 1; sub <= kMeasureSubsteps; ++sub) {
    const double tau = dt * sub / static_cast<double>(kMeasureSubsteps);
    const Pose lp = propagate(leader_before, lc.vt, lc.vn, lc.omega, tau);
    R.min_leader_obstacle_distance =
        std::min(R.min_leader_obstacle_distance, all_field.query(lp.position, S.robot_radius).distance);
    std::vector<Eigen::Vector3d> fp(n);
    for (int i = 0; i < n; ++i) {
      const ControlElement& c = followers[i].plan[0];
      fp[i] = propagate(fbefore[i], c.vt, c.vn, c.omega, tau).position;
      step_clearance = std::min(step_clearance, all_field.query(fp[i], S.robot_radius).distance);
    }
    R.min_obstacle_distance = std::min(R.min_obstacle_distance, step_clearance);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        R.min_inter_robot_distance = std::min(R.min_inter_robot_distance, (fp[a] - fp[b]).norm());
  }
  leader = propagate(leader_before, lc.vt, lc.vn, lc.omega, dt);
  R.curvature += std::abs(lc.omega) * dt;
  path.append(leader);
  for (int i = 0; i < n; ++i) {
    Follower& f = followers[i];
    f.control = f.plan[0];
    f.pose = propagate(f.pose, f.control.vt, f.control.vn, f.control.omega, dt);
  }
}

void FormationFlight::log() {
  R.rows.push_back(
      {t, robotName(0), leader.position, leader.yaw, leader_control.vt, leader_control.vn, leader_control.omega});
  for (int i = 0; i < n; ++i) {
    const auto& f = followers[i];
    R.rows.push_back(
        {t, robotName(i + 1), f.pose.position, f.pose.yaw, f.control.vt, f.control.vn, f.control.omega});
  }
}

// The final distances to the goal (metrics.json).
FlightResult FormationFlight::finish() {
  R.steps = steps_flown;
  R.time_of_flight = t;
  if (R.min_obstacle_distance < 0.0 || R.min_leader_obstacle_distance < 0.0)
    R.status = FlightStatus::Collision;
  const Eigen::Vector3d to_goal = S.goal - leader.position;
  R.final_leader_goal_distance = to_goal.norm();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d place = path.desiredPosition(formation.offsets[i]) + to_goal;
    R.final_formation_goal_distance =
        std::max(R.final_formation_goal_distance, (followers[i].pose.position - place).norm());
  }
  if (R.status == FlightStatus::MaxTime) R.status_message = maxTimeMessage();
  return R;
}

// How far from the goal a flight that ran out of time ended, and since when the leader came no
// nearer to it (by more than a centimetre): a formation held off its goal (by an obstacle term, a
// follower that cannot reach its place) shows a long stall, a slow one none.
std::string FormationFlight::maxTimeMessage() const {
  constexpr double kProgress = 0.01;  // [m]
  double best = std::numeric_limits<double>::infinity(), since = 0.0;
  for (const auto& row : R.rows) {
    if (row.robot != "leader") continue;
    const double d = (S.goal - row.position).norm();
    if (d < best - kProgress) {
      best = d;
      since = row.t;
    }
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "the formation did not reach the goal within the maximum time (%.1f s): the leader ended %.3f m from "
                "the goal (tolerance %.3f m), the farthest follower %.3f m from its place there; the leader came no "
                "nearer than %.3f m after t = %.1f s (stalled for %.1f s)",
                S.max_time, R.final_leader_goal_distance, S.goal_tolerance, R.final_formation_goal_distance,
                std::min(best, R.final_leader_goal_distance), since, t - since);
  std::string message = buf;
  // A flight that ends no closer to the goal than it began (by less than the goal tolerance)
  // made no progress: say so, with both distances, rather than only that time ran out.
  const double at_start = (S.goal - S.start.position).norm();
  if (at_start - R.final_leader_goal_distance < S.goal_tolerance) {
    std::snprintf(buf, sizeof buf, "; it made no progress: the leader ended %.3g m from the goal, %.3g m at the start",
                  R.final_leader_goal_distance, at_start);
    message += buf;
  }
  return message;
}

void FormationFlight::begin() {
  refreshKnown();
  log();
}

// One MPC step of thesis 4.1: what is known, whether the flight ends, the leader, its prediction,
// the followers, then the first elements applied and logged.
bool FormationFlight::step() {
  if (refreshKnown() && t > 0.0) force_replan = discovered = true;
  if (measureFormation() || goalReached() || t >= S.max_time - kTimeSlack) return false;
  const bool hovering = leaderStep();
  predictLeader(hovering);
  solveFollowers();
  apply(hovering);
  t += dt;
  ++steps_flown;
  log();
  return true;
}

FlightResult FormationFlight::run() {
  begin();
  std::size_t leader_solves = 0, follower_solves = 0;
  while (step()) {
    if (!S.on_step) continue;
    FlightProgress p;
    p.step = steps_flown;
    p.t = t;
    p.max_time = S.max_time;
    for (; leader_solves < R.leader_solve_ms.size(); ++leader_solves)
      p.leader_solve_ms += R.leader_solve_ms[leader_solves];
    for (; follower_solves < R.follower_solve_ms.size(); ++follower_solves)
      p.followers_solve_ms += R.follower_solve_ms[follower_solves];
    p.min_clearance = step_clearance;
    p.goal_distance = (S.goal - leader.position).norm();
    S.on_step(p);
  }
  return finish();
}

FlightResult flyFormation(const FlightSetup& setup) { return FormationFlight(setup).run(); }

}  // namespace vleader
