#include "vleader/planner/leader_planner.hpp"

#include <algorithm>
#include <cmath>

#include "hessian_shift.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {
constexpr double kManeuverThreshold = 0.05;  // [rad] issue 3: maneuvers are |α| > 0.05

// Candidate obstacles come from a reference trajectory (leader_problem.hpp): first the guess, then
// the result, until the result meets the constraints of the problem built around itself (a result
// that strayed near an obstacle the guess was far from gets that obstacle's rows and is re-solved).
constexpr int kCandidateRounds = 4;
constexpr double kCandidateMargin = 1.0;    // [m] LeaderProblem's default
constexpr double kRestartViolation = 0.05;  // [m] of penetration of a row the round did not have

SolveSummary solveAround(NlpSolver& solver, const LeaderProblemSetup& st, NlpSolverOptions o,
                         std::vector<ControlElement>& elements, Eigen::MatrixXd& hessian) {
  SolveSummary total;
  double ms = 0.0;
  int iterations = 0;
  // Each round's problem is the one the previous round was checked against: built around the
  // previous result, with every earlier round's rows (no oscillation between rounds).
  auto problem = std::make_unique<const LeaderProblem>(st, elements, kCandidateMargin);
  for (int round = 0; round < kCandidateRounds; ++round) {
    const std::vector<ControlElement> round_start = elements;
    solver.setOptions(o);
    solver.setHessianGuess(hessian);
    total = solver.solve(*problem, packElements(elements));
    hessian = solver.lastHessian();
    ms += total.solve_ms;
    iterations += total.iterations;
    elements = unpackElements(total.x);
    // Only rows the solved problem did not have can make the result worse here; 0.1 mm of
    // slack keeps the solver's own tolerance from triggering a round.
    auto around =
        std::make_unique<const LeaderProblem>(st, elements, kCandidateMargin, problem->rowObstacles());
    const double own = total.max_violation;
    total.max_violation = std::max(own, maxViolation(*around, total.x));
    if (total.max_violation <= own + 1e-4) break;
    o.warm_start = true;
    // A result that went through an obstacle the problem did not know is hard to repair from
    // inside (the SQP's elastic steps stalled at 0.5 m of penetration in a Table 6 run): when the
    // round's start point is clear of the new rows as well, the next round starts there instead.
    if (total.max_violation > kRestartViolation && maxViolation(*around, packElements(round_start)) <= 1e-6) {
      elements = round_start;
      hessian.resize(0, 0);
    }
    problem = std::move(around);
  }
  total.solve_ms = ms;
  total.iterations = iterations;
  return total;
}

}  // namespace

LeaderPlanner::LeaderPlanner() : solver_(std::make_unique<NlpSolver>()) {}
LeaderPlanner::~LeaderPlanner() = default;

LeaderPlan LeaderPlanner::judge(const LeaderProblemSetup& setup,
                                const std::vector<ControlElement>& elements) {
  LeaderPlan plan;
  plan.elements = elements;
  plan.variable_elements = setup.variable_elements;
  const LeaderProblem problem(setup, elements);
  const Eigen::VectorXd x = packElements(elements);
  plan.terms = problem.terms(x);
  // Finer than the planner's samples by 10: element length / (10 K), at least every 2 cm.
  double spacing = 1e9;
  for (const auto& e : elements)
    spacing = std::min(spacing, std::hypot(e.vt, e.vn) * e.dt / (10.0 * setup.settings.samples_per_element));
  spacing = std::clamp(spacing, 0.02, 0.1);
  plan.clearance = checkClearance(setup.start, elements, setup.formation.migration, *setup.field,
                                  setup.robot_radius, spacing);
  const Pose end = endPose(setup.start, elements, setup.formation.migration);
  plan.reached_goal = (end.position - setup.goal).norm() <= setup.goal_tolerance + 1e-6;
  const double violation = maxViolation(problem, x);
  // 1 mm of slack: Ipopt's constraint tolerance and the sampled constraints.
  plan.feasible =
      violation < 1e-3 && plan.clearance.min_clearance >= setup.safety_distance - 1e-3 && plan.reached_goal;
  plan.summary.max_violation = violation;
  plan.summary.cost = plan.terms.total;
  return plan;
}

LeaderPlan LeaderPlanner::solve(const LeaderProblemSetup& setup, const std::vector<ControlElement>& guess,
                                bool warm) {
  LeaderProblemSetup st = setup;
  if (st.alpha_free.empty()) {
    st.alpha_free.resize(guess.size());
    st.alpha_fixed.assign(guess.size(), 0.0);
    for (size_t j = 0; j < guess.size(); ++j) {
      const bool maneuver = std::abs(guess[j].alpha) > kManeuverThreshold;
      st.alpha_free[j] = maneuver && st.settings.optimize_maneuvers;
      if (maneuver && !st.settings.optimize_maneuvers) st.alpha_fixed[j] = guess[j].alpha;
    }
  }
  NlpSolverOptions o;
  o.algorithm = setup.settings.algorithm;
  o.max_iterations = setup.settings.max_iterations;
  o.tolerance = setup.settings.tolerance;
  o.max_cpu_time = setup.settings.max_cpu_time;
  // 0.1 mm: the obstacle rows already hold kSampleMargin (3 cm) and a conservative soft minimum,
  // and the plan is judged with 1 mm of slack; a tighter tolerance only made the SQP polish
  // iterates 1e-5 m outside the rows for a hundred iterations.
  o.constraint_tolerance = 1e-4;
  o.warm_start = warm;
  // A warm MPC step starts from the shifted plan, near-optimal already: a feasible plateau ends
  // it (status `stalled`); a global plan goes on to a KKT point or its iteration cap.
  o.stop_on_stall = warm;
  std::vector<ControlElement> result = guess;
  Eigen::MatrixXd hessian;
  if (warm)
    hessian = shiftedHessian(hessian_, hessian_fixed_, static_cast<int>(guess.size()), st.fixed_elements);
  SolveSummary summary = solveAround(*solver_, st, o, result, hessian);
  // A maneuver the solver shrank below the counting threshold is removed: α = 0 exactly, and a
  // short warm re-solve repairs what the snap changed.
  bool snapped = false;
  for (size_t j = 0; j < result.size(); ++j)
    if (st.alpha_free[j] && std::abs(result[j].alpha) <= kManeuverThreshold) {
      result[j].alpha = 0.0;
      st.alpha_free[j] = false;
      snapped = true;
    }
  if (snapped) {
    o.warm_start = true;
    const double ms = summary.solve_ms;
    const int its = summary.iterations;
    summary = solveAround(*solver_, st, o, result, hessian);
    summary.solve_ms += ms;
    summary.iterations += its;
  }
  hessian_ = std::move(hessian);
  hessian_fixed_ = st.fixed_elements;
  LeaderPlan plan = judge(st, result);
  plan.summary = summary;
  plan.feasible = plan.feasible && summary.max_violation < 1e-3;
  if (!plan.feasible && !warm) {
    // A global plan never ends worse than a feasible guess: the sampled rows can miss what the
    // fine clearance check finds (1 of 2100 Table 6 runs). The summary says so. (An MPC step
    // needs no such rule: the closed loop keeps its current plan when the new one is infeasible.)
    LeaderPlan kept = judge(setup, guess);
    if (kept.feasible) {
      kept.summary = summary;
      kept.summary.x = packElements(guess);
      kept.summary.message += "; the optimised plan is not feasible (min clearance " +
                              std::to_string(plan.clearance.min_clearance) + " m): the guess is kept";
      return kept;
    }
  }
  // (Not with optimize_maneuvers false: the user asked for the guess' maneuvers as given.)
  if (!warm && st.settings.try_arc_for_maneuver && st.settings.optimize_maneuvers && plan.feasible)
    tryArcs(st, o, plan);
  return plan;
}

void LeaderPlanner::tryArcs(LeaderProblemSetup st, NlpSolverOptions o, LeaderPlan& plan) {
  // DESIGN §2: each maneuver the plan kept is also tried as an arc — α = 0 and the turn flown by
  // the maneuver's own element (ω += α/Δt, within the limits) — re-solved warm; the cheaper
  // feasible plan wins. Off by default: keeping the guess' maneuvers is the thesis' behaviour.
  o.warm_start = true;
  int tried = 0, replaced = 0;
  for (size_t j = 0; j < plan.elements.size(); ++j) {
    if (std::abs(plan.elements[j].alpha) <= kManeuverThreshold) continue;
    ++tried;
    std::vector<ControlElement> arc = plan.elements;
    const double w = st.limits.omega_max;
    arc[j].omega = std::clamp(arc[j].omega + arc[j].alpha / arc[j].dt, -w, w);
    arc[j].alpha = 0.0;
    LeaderProblemSetup sa = st;
    sa.alpha_free[j] = false;
    sa.alpha_fixed[j] = 0.0;
    Eigen::MatrixXd hessian;
    const SolveSummary s = solveAround(*solver_, sa, o, arc, hessian);
    plan.summary.solve_ms += s.solve_ms;
    plan.summary.iterations += s.iterations;
    LeaderPlan candidate = judge(sa, arc);
    candidate.feasible = candidate.feasible && s.max_violation < 1e-3;
    if (candidate.feasible && candidate.terms.total < plan.terms.total) {
      candidate.summary = s;
      candidate.summary.solve_ms = plan.summary.solve_ms;
      candidate.summary.iterations = plan.summary.iterations;
      candidate.summary.message = plan.summary.message;
      plan = std::move(candidate);
      st = sa;
      ++replaced;
    }
  }
  plan.summary.message += "; try_arc_for_maneuver: " + std::to_string(replaced) + " of " +
                          std::to_string(tried) + " maneuvers replaced by arcs";
}

}  // namespace vleader
