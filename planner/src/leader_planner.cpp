#include "vleader/planner/leader_planner.hpp"

#include <algorithm>
#include <cmath>

#include "vleader/scene/distance_field.hpp"

namespace vleader {

namespace {
constexpr double kManeuverThreshold = 0.05;  // [rad] issue 3: maneuvers are |α| > 0.05

// Candidate obstacles come from a reference trajectory (leader_problem.hpp): first the guess, then
// the result, until the result meets the constraints of the problem built around itself (a result
// that strayed near an obstacle the guess was far from gets that obstacle's rows and is re-solved).
constexpr int kCandidateRounds = 3;

SolveSummary solveAround(NlpSolver& solver, const LeaderProblemSetup& st, NlpSolverOptions o,
                         std::vector<ControlElement>& elements) {
  SolveSummary total;
  double ms = 0.0;
  int iterations = 0;
  std::vector<ControlElement> reference = elements;
  for (int round = 0; round < kCandidateRounds; ++round) {
    const LeaderProblem problem(st, reference);
    solver.setOptions(o);
    total = solver.solve(problem, packElements(elements));
    ms += total.solve_ms;
    iterations += total.iterations;
    elements = unpackElements(total.x);
    // Only rows the solved problem did not have can make the result worse here; 0.1 mm of
    // slack keeps the solver's own tolerance from triggering a round.
    const LeaderProblem around(st, elements);
    const double own = total.max_violation;
    total.max_violation = std::max(own, maxViolation(around, total.x));
    if (total.max_violation <= own + 1e-4) break;
    reference = elements;
    o.warm_start = true;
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
  o.warm_start = warm;
  std::vector<ControlElement> result = guess;
  SolveSummary summary = solveAround(*solver_, st, o, result);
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
    summary = solveAround(*solver_, st, o, result);
    summary.solve_ms += ms;
    summary.iterations += its;
  }
  LeaderPlan plan = judge(st, result);
  plan.summary = summary;
  plan.feasible = plan.feasible && summary.max_violation < 1e-3;
  return plan;
}

}  // namespace vleader
