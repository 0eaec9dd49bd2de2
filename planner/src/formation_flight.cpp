#include "vleader/planner/formation_flight.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "vleader/planner/follower_problem.hpp"
#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/leader_planner.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

const char* toString(FlightStatus s) {
  switch (s) {
    case FlightStatus::ReachedGoal:
      return "reached_goal";
    case FlightStatus::MaxTime:
      return "max_time";
    case FlightStatus::Collision:
      return "collision";
  }
  return "max_time";
}

namespace {

constexpr double kManeuver = 0.05;  // [rad] |α| above this is a maneuver (issue 3)

struct Follower {
  Pose pose;
  ControlElement control;
  std::vector<ControlElement> plan;  // N elements, warm start
};

std::vector<ControlElement> hoverPlan(int n, double dt) {
  std::vector<ControlElement> p(n);
  for (auto& e : p) e.dt = dt;
  return p;
}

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

Eigen::Vector2d rotate(double a, const Eigen::Vector2d& v) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

}  // namespace

FlightResult flyFormation(const FlightSetup& S) {
  FlightResult R;
  const double dt = S.leader.dt;
  const int n = static_cast<int>(S.formation.offsets.size());
  const int Nf = S.follower.horizon;
  const int n_obs = static_cast<int>(S.obstacles.size());
  R.discovered_at.assign(n_obs, INFINITY);

  // State.
  Pose leader = S.start;
  ControlElement leader_control;
  std::vector<ControlElement> plan = S.initial;
  int M = S.variable_elements;
  std::vector<CurvilinearOffset> offsets = S.formation.offsets;
  LeaderPath path(leader);
  std::vector<Follower> followers(n);
  for (int i = 0; i < n; ++i) {
    followers[i].pose.position = path.desiredPosition(offsets[i]);
    followers[i].pose.yaw = leader.yaw;
    followers[i].plan = hoverPlan(Nf, dt);
  }
  FormationGeometry formation = S.formation;

  // What the planners know.
  std::vector<bool> known(n_obs, false);
  std::vector<Obstacle> known_list;
  std::unique_ptr<DistanceField> field;
  const DistanceField all_field(S.obstacles);
  auto positions = [&]() {
    std::vector<Eigen::Vector3d> p{leader.position};
    for (const auto& f : followers) p.push_back(f.pose.position);
    return p;
  };
  auto refreshKnown = [&](double t) {
    const std::vector<bool> before = known;
    updateDiscoveries(S.obstacles, t, positions(), known);
    bool changed = !field;
    for (int i = 0; i < n_obs; ++i)
      if (known[i] && !before[i]) {
        changed = true;
        R.discovered_at[i] = t;
        if (!S.obstacles[i].knownFromStart() && t > 0.0) {
          FlightEvent e;
          e.type = "discovery";
          e.t = t;
          e.obstacle = S.obstacles[i].name;
          e.message = "obstacle '" + S.obstacles[i].name + "' discovered";
          R.events.push_back(e);
        }
      }
    if (changed) {
      known_list.clear();
      for (int i = 0; i < n_obs; ++i)
        if (known[i]) known_list.push_back(S.obstacles[i]);
      field = std::make_unique<DistanceField>(known_list);
    }
    return changed;
  };

  LeaderPlanner leader_planner;
  NlpSolverOptions fopt;
  fopt.algorithm = S.follower.algorithm;
  // A failed follower step flies the shifted last plan (below). An Ipopt retry of an SLSQP failure
  // costs ~30–100 ms, and the steps that fail are infeasible ones (the desired positions out of
  // reach after a maneuver or a replan), where Ipopt fails too.
  fopt.sqp_retry = false;
  fopt.max_iterations = S.follower.max_iterations;
  fopt.warm_start = true;
  fopt.tolerance = 1e-5;
  NlpSolver follower_solver(fopt);

  auto log = [&](double t) {
    R.rows.push_back({t, 0, leader, leader_control.vt, leader_control.vn, leader_control.omega});
    for (int i = 0; i < n; ++i) {
      const auto& f = followers[i];
      R.rows.push_back({t, i + 1, f.pose, f.control.vt, f.control.vn, f.control.omega});
    }
  };

  refreshKnown(0.0);
  log(0.0);
  double t = 0.0;
  int step = 0;
  bool force_replan = false;
  bool discovered = false;  // the next re-plan answers a discovery (and may insert a maneuver)
  double hover_started = -1.0;
  double hover_settled_at = -1.0;
  bool at_goal = false;
  double at_goal_since = -1.0;

  while (t < S.max_time - 1e-9) {
    if (refreshKnown(t) && t > 0.0) force_replan = discovered = true;

    // --- Goal: leader within tolerance, then wait for the followers to settle ---
    if (!at_goal && (leader.position - S.goal).norm() <= S.goal_tolerance) {
      at_goal = true;
      at_goal_since = t;
    }
    if (at_goal) {
      bool settled = true;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = path.desiredPosition(offsets[i]);
        settled = settled && speed(followers[i].control) <= S.settle_speed &&
                  (followers[i].pose.position - d).norm() <= S.follower.max_deviation;
      }
      if (settled || t - at_goal_since > 10.0) {
        R.status = FlightStatus::ReachedGoal;
        break;
      }
    }

    // --- Leader (thesis 4.4, 5.2) ---
    bool hovering = false;
    if (at_goal) {
      leader_control = ControlElement{0, 0, 0, 0, dt};
      hovering = true;
    } else if (!plan.empty() && std::abs(plan[0].alpha) > kManeuver) {
      // 5.2.1: bring the formation to a hover before the element with α is used.
      hovering = true;
      leader_control = ControlElement{0, 0, 0, 0, dt};
      if (hover_started < 0) hover_started = t;
      bool settled = true;
      for (const auto& f : followers) settled = settled && speed(f.control) <= S.settle_speed;
      if (settled && hover_settled_at < 0) hover_settled_at = t;
      const bool timed_out = t - hover_started >= S.max_hover_time;
      if ((hover_settled_at >= 0 && t - hover_settled_at >= S.leader.migration_time - 1e-9) || timed_out) {
        // 5.2.2: migrate on the circle; 5.2.3: offsets from the desired positions.
        FlightEvent e;
        e.type = "rotation_maneuver";
        e.t = t;
        e.alpha = plan[0].alpha;
        const Eigen::Vector2d c2 = rotate(leader.yaw, formation.migration.center_offset);
        e.center = leader.position + Eigen::Vector3d(c2.x(), c2.y(), 0.0);
        e.radius = formation.migration.center_offset.norm();
        e.leader_before = leader.position;
        leader = migrate(leader, plan[0].alpha, formation.migration);
        e.leader_after = leader.position;
        e.hover_time = t - hover_started;
        if (timed_out && hover_settled_at < 0) e.message = "hover did not settle within max_hover_time";
        offsets = rotateOffsets(offsets, formation.migration, plan[0].alpha);
        formation.offsets = offsets;
        path.restart(leader);
        for (auto& f : followers) f.pose.yaw = rotatedHeading(f.pose.yaw, plan[0].alpha);
        plan[0].alpha = 0.0;
        R.events.push_back(e);
        ++R.rotation_maneuvers;
        hover_started = hover_settled_at = -1.0;
        force_replan = true;
        hovering = false;
      }
    }
    if (!hovering) {
      if (force_replan || step % std::max(1, S.leader_replan_every) == 0) {
        LeaderProblemSetup ls;
        ls.start = leader;
        ls.current = leader_control;
        ls.goal = S.goal;
        ls.goal_tolerance = S.goal_tolerance;
        ls.fixed_elements = S.leader.horizon_fixed;
        ls.variable_elements = M;
        ls.field = field.get();
        ls.formation = formation;
        ls.settings = S.leader;
        // The first solve optimises the whole initial trajectory (thesis 4.4: a global plan, as
        // `vleader plan` does); later ones are warm MPC steps with a smaller iteration cap.
        const bool global = step == 0;
        if (!global) ls.settings.max_iterations = S.leader_mpc_iterations;
        ls.limits = S.limits;
        ls.robot_radius = S.robot_radius;
        ls.safety_distance = S.safety_distance;
        const LeaderPlan lp = leader_planner.solve(ls, plan, !global, discovered);
        discovered = false;
        R.leader_solve_ms.push_back(lp.summary.solve_ms);
        const LeaderPlan current = LeaderPlanner::judge(ls, plan);
        if (lp.feasible && (!current.feasible || lp.terms.total <= current.terms.total + 1e-9)) {
          if (force_replan) {
            FlightEvent e;
            e.type = "replan";
            e.t = t;
            e.message = std::string("leader re-planned: ") + toString(lp.summary.status);
            R.events.push_back(e);
          }
          plan = lp.elements;
        } else if (!current.feasible && current.clearance.min_clearance < S.safety_distance) {
          FlightEvent e;
          e.type = "fallback";
          e.t = t;
          e.message = "leader plan infeasible and re-plan failed (" + lp.summary.message + "): hover";
          R.events.push_back(e);
          ++R.leader_fallbacks;
          // Hover: stop here and try again next step.
          plan.insert(plan.begin(), ControlElement{0, 0, 0, 0, dt});
          if (static_cast<int>(plan.size()) > S.leader.horizon_fixed + M)
            plan.erase(plan.begin() + S.leader.horizon_fixed);
        }
        force_replan = false;
      }
      leader_control = plan[0];
      leader_control.alpha = 0.0;
      plan = shiftExtendedVector(plan, S.leader.horizon_fixed, M, S.leader);
    }

    // Predicted leader poses at t + kΔt (k = 1..Nf) along its plan.
    std::vector<Pose> lead_pred;
    std::vector<ControlElement> lead_ctrl;
    {
      Pose p = leader;
      ControlElement c = leader_control;
      lead_pred.push_back(hovering ? leader : propagate(p, c.vt, c.vn, c.omega, dt));
      lead_ctrl.push_back(hovering ? ControlElement{0, 0, 0, 0, dt} : c);
      p = lead_pred.back();
      double tau = 0.0;
      size_t j = 0;
      for (int k = 1; k < Nf; ++k) {
        ControlElement cur{};
        if (!hovering && j < plan.size() && std::abs(plan[j].alpha) <= kManeuver) cur = plan[j];
        p = propagate(p, cur.vt, cur.vn, cur.omega, dt);
        lead_pred.push_back(p);
        cur.dt = dt;
        lead_ctrl.push_back(cur);
        tau += dt;
        while (j < plan.size() && tau >= plan[j].dt - 1e-9) {
          tau -= plan[j].dt;
          ++j;
        }
      }
    }

    // --- Followers, in order 1..n (thesis 4.5) ---
    std::vector<std::vector<Eigen::Vector3d>> predicted(n);
    for (int i = 0; i < n; ++i) predicted[i] = predict(followers[i].pose, shifted(followers[i].plan, dt), Nf);
    LeaderPath future = path;
    std::vector<std::vector<Eigen::Vector3d>> desired(n, std::vector<Eigen::Vector3d>(Nf));
    for (int k = 0; k < Nf; ++k) {
      future.append(lead_pred[k]);
      for (int i = 0; i < n; ++i) desired[i][k] = future.desiredPosition(offsets[i]);
    }
    for (int i = 0; i < n; ++i) {
      Follower& f = followers[i];
      FollowerProblemSetup fs;
      fs.start = f.pose;
      fs.current = f.control;
      fs.horizon = Nf;
      fs.dt = dt;
      fs.desired = desired[i];
      for (int k = 0; k < Nf; ++k) {
        ControlElement r = lead_ctrl[k];
        // On a curve of curvature κ = ω/v_t the follower at offset q flies v_t(1 − qκ) (thesis 4.5).
        if (std::abs(r.vt) > 1e-3) r.vt = r.vt - offsets[i].q * r.omega;
        fs.reference.push_back(r);
      }
      fs.field = field.get();
      for (int o = 0; o < n; ++o)
        if (o != i) fs.others.push_back(predicted[o]);
      fs.settings = S.follower;
      fs.limits = S.limits;
      fs.robot_radius = S.robot_radius;
      fs.safety_distance =
          S.safety_distance + 0.03;  // between its 2 samples per element a follower may pass closer
      fs.min_separation = S.min_separation + 0.04;  // separation is constrained at element ends only
      const std::vector<ControlElement> guess = shifted(f.plan, dt);
      auto problem = std::make_unique<const FollowerProblem>(fs);
      SolveSummary sum = follower_solver.solve(*problem, problem->pack(guess));
      double solve_ms = sum.solve_ms;
      // The deviation bound is what lets the formation deform (thesis 5.5, 6.2), not a safety
      // rule: when a desired position comes near an obstacle the bound and the clearance rows can
      // exclude each other, so one retry doubles it before the follower falls back.
      if (!usable(sum.status) && sum.max_violation >= 1e-4) {
        fs.settings.max_deviation *= 2.0;
        problem = std::make_unique<const FollowerProblem>(fs);
        sum = follower_solver.solve(*problem, problem->pack(guess));
        solve_ms += sum.solve_ms;
      }
      const FollowerProblem& fp = *problem;
      R.follower_solve_ms.push_back(solve_ms);
      std::vector<ControlElement> next;
      if (usable(sum.status) || sum.max_violation < 1e-4) {
        next = fp.elements(sum.x);
      } else if (maxViolation(fp, fp.pack(guess)) < 1e-4) {
        next = guess;
        ++R.follower_fallbacks;
        FlightEvent e;
        e.type = "fallback";
        e.t = t;
        e.robot = i + 1;
        e.message = "follower solve " + std::string(toString(sum.status)) + ": shifted previous plan";
        R.events.push_back(e);
      } else {
        // Best effort: the solver's point if it is closer to feasible than the guess, else brake.
        next = sum.max_violation < maxViolation(fp, fp.pack(guess)) ? fp.elements(sum.x) : guess;
        ++R.follower_fallbacks;
        FlightEvent e;
        e.type = "solver_failure";
        e.t = t;
        e.robot = i + 1;
        e.message = "follower solve " + std::string(toString(sum.status)) + ", violation " +
                    std::to_string(sum.max_violation);
        R.events.push_back(e);
      }
      f.plan = next;
      predicted[i] = predict(f.pose, next, Nf);
      const FollowerTerms ft = fp.terms(fp.pack(next));
      const double dev = (f.pose.position - path.desiredPosition(offsets[i])).norm();
      if (!hovering && !at_goal) R.max_deviation = std::max(R.max_deviation, dev);
      R.objectives.push_back({t, i + 1, ft.total, ft.obstacle, ft.formation, ft.curvature, ft.control, dev});
    }

    // --- Apply the first elements; measure clearance and separation on the way (Δt/10) ---
    const Pose leader_before = leader;
    const ControlElement lc = hovering ? ControlElement{0, 0, 0, 0, dt} : leader_control;
    std::vector<Pose> fbefore(n);
    for (int i = 0; i < n; ++i) fbefore[i] = followers[i].pose;
    for (int sub = 1; sub <= 10; ++sub) {
      const double tau = dt * sub / 10.0;
      const Pose lp = propagate(leader_before, lc.vt, lc.vn, lc.omega, tau);
      R.min_leader_obstacle_distance =
          std::min(R.min_leader_obstacle_distance, all_field.query(lp.position, S.robot_radius).distance);
      std::vector<Eigen::Vector3d> fp(n);
      for (int i = 0; i < n; ++i) {
        const ControlElement& c = followers[i].plan[0];
        fp[i] = propagate(fbefore[i], c.vt, c.vn, c.omega, tau).position;
        R.min_obstacle_distance =
            std::min(R.min_obstacle_distance, all_field.query(fp[i], S.robot_radius).distance);
      }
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
    t += dt;
    ++step;
    log(t);
  }
  R.steps = step;
  R.time_of_flight = t;
  if (R.min_obstacle_distance < 0.0 || R.min_leader_obstacle_distance < 0.0)
    R.status = FlightStatus::Collision;
  return R;
}

}  // namespace vleader
