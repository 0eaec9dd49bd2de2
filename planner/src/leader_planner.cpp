#include "vleader/planner/leader_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hessian_shift.hpp"
#include "maneuver_search.hpp"
#include "vleader/planner/rotation_penalty.hpp"
#include "vleader/scene/distance_field.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {
constexpr double kNegligibleAlpha = 1e-3;    // [rad]
// insert_maneuvers: turns are runs of elements with |ω| above this, at most this many tried.
constexpr double kTurnRate = 0.1;  // [rad/s]
constexpr int kMaxManeuverTries = 4;

// Candidate obstacles come from a reference trajectory (leader_problem.hpp): first the guess, then
// the result, until the result meets the constraints of the problem built around itself (a result
// that strayed near an obstacle the guess was far from gets that obstacle's rows and is re-solved).
// Each round keeps every earlier round's rows, so the rounds end once no result strays; the cap
// is a safeguard. (At 4, large_formation's plan with Ipopt, whose Newton steps from the guess went
// through a different block in each of four rounds, was rejected after the fourth, 1 cm inside a
// row it had not had; the fifth meets all. The SQP's plans of the shipped scenarios end within the
// old cap.)
constexpr int kCandidateRounds = 8;
constexpr double kCandidateMargin = 1.0;    // [m] LeaderProblem's default
constexpr double kRestartViolation = 0.05;  // [m] of penetration of a row the round did not have

using Clock = std::chrono::steady_clock;

// Seconds left of a plan's planner.max_cpu_time.
double secondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

// What a plan whose planner.max_cpu_time ran out says: the status max_time (not success, not
// usable: `plan` writes not_converged or failed) and what was not done.
void markTimeSpent(SolveSummary& s, const std::string& what) {
  s.status = SolveStatus::MaxTime;
  s.stopped_by = "planner.max_cpu_time";
  s.message += "; planner.max_cpu_time spent: " + what;
}

// A solve the plan had no time left for: the elements as they are, judged against the problem.
SolveSummary notSolved(const LeaderProblem& problem, const std::vector<ControlElement>& elements) {
  SolveSummary s;
  s.x = packElements(elements);
  NlpEvaluation e;
  problem.evaluate(s.x, false, e);
  s.cost = e.f;
  s.max_violation = maxViolation(problem, s.x, e);
  s.status = SolveStatus::MaxTime;
  s.stopped_by = "planner.max_cpu_time";
  s.message = "not solved: planner.max_cpu_time spent";
  return s;
}

SolveSummary solveAround(NlpSolver& solver, const LeaderProblemSetup& st, NlpSolverOptions o,
                         std::vector<ControlElement>& elements, Eigen::MatrixXd& hessian, Clock::time_point deadline) {
  SolveSummary total;
  double ms = 0.0;
  int iterations = 0;
  // Each round's problem is the one the previous round was checked against: built around the
  // previous result, with every earlier round's rows (no oscillation between rounds).
  auto problem = std::make_unique<const LeaderProblem>(st, elements, kCandidateMargin);
  for (int round = 0; round < kCandidateRounds; ++round) {
    const std::vector<ControlElement> round_start = elements;
    // Every round's solve gets what is left of the plan's time (the backends stop at it).
    const double left = secondsLeft(deadline);
    if (left <= 0.0) {
      if (round == 0) return notSolved(*problem, elements);
      // The last result (not a restart point) strays into rows it was not solved with; its
      // max_violation says how far.
      elements = unpackElements(total.x);
      markTimeSpent(total, "candidate round " + std::to_string(round + 1) +
                               " not started, the result strays into rows it was not solved with");
      break;
    }
    o.max_cpu_time = left;
    solver.setOptions(o);
    total = solver.solve(*problem, WarmStart{packElements(elements), hessian});
    hessian = std::move(total.hessian);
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
  NlpEvaluation e;
  plan.terms = problem.terms(x, e);
  // Finer than the planner's samples by 10: element length / (10 K), at least every 2 cm.
  double spacing = 1e9;
  for (const auto& el : elements)
    spacing = std::min(spacing, std::hypot(el.vt, el.vn) * el.dt / (10.0 * setup.settings.samples_per_element));
  spacing = std::clamp(spacing, 0.02, 0.1);
  plan.clearance = checkClearance(setup.start, elements, setup.formation.migration, *setup.field,
                                  setup.robot_radius, spacing);
  const Pose end = endPose(setup.start, elements, setup.formation.migration);
  plan.reached_goal = (end.position - setup.goal).norm() <= setup.goal_tolerance + 1e-6;
  const double violation = maxViolation(problem, x, e);
  // 1 mm of slack: Ipopt's constraint tolerance and the sampled constraints.
  plan.feasible =
      violation < 1e-3 && plan.clearance.min_clearance >= setup.safety_distance - 1e-3 && plan.reached_goal;
  plan.summary.max_violation = violation;
  plan.summary.cost = plan.terms.total;
  return plan;
}

namespace {

// The summary of a candidate that replaces the plan: its own solve's result, with the time,
// iterations and message of everything the plan cost so far (which already include the candidate's).
SolveSummary candidateSummary(const SolveSummary& candidate, const SolveSummary& so_far) {
  SolveSummary s = candidate;
  s.solve_ms = so_far.solve_ms;
  s.iterations = so_far.iterations;
  s.message = so_far.message;
  return s;
}

// α is a decision variable in every element (thesis 5.2, figure 8); with optimize_maneuvers
// false the guess' α are flown as given.
LeaderProblemSetup withAlphaVariables(const LeaderProblemSetup& setup, const std::vector<ControlElement>& guess) {
  LeaderProblemSetup st = setup;
  if (!st.alpha_free.empty()) return st;
  st.alpha_free.assign(guess.size(), st.settings.optimize_maneuvers);
  st.alpha_fixed.assign(guess.size(), 0.0);
  if (!st.settings.optimize_maneuvers)
    for (size_t j = 0; j < guess.size(); ++j) st.alpha_fixed[j] = guess[j].alpha;
  return st;
}

NlpSolverOptions solverOptions(const LeaderSettings& settings, bool warm) {
  NlpSolverOptions o;
  o.algorithm = settings.algorithm;
  o.max_iterations = settings.max_iterations;
  o.tolerance = settings.tolerance;
  o.max_cpu_time = settings.max_cpu_time;
  // 0.1 mm: the obstacle rows already hold kSampleMargin (3 cm) and a conservative soft minimum,
  // and the plan is judged with 1 mm of slack; a tighter tolerance only made the SQP polish
  // iterates 1e-5 m outside the rows for a hundred iterations.
  o.constraint_tolerance = 1e-4;
  o.warm_start = warm;
  // A warm MPC step starts from the shifted plan, near-optimal already: a feasible plateau ends
  // it (status `stalled`); a global plan goes on to a KKT point or its iteration cap.
  o.stop_on_stall = warm;
  o.feasible_iterates = settings.feasible_iterates;
  return o;
}

// α moves at most max_alpha_step per SQP iteration. In feasible-iterate mode (thesis 4.2) a
// maneuver then shrinks or grows only as far as the path allows; in every mode the step limit is
// α's trust region beyond the rotation penalty's funnel, where the penalty is linear, the hover
// time constant in α and the structured quasi-Newton model knows little of α (a plan of the
// L-corner test flipped a maneuver to −π in one step and settled there at twice the cost).
void limitAlphaSteps(const LeaderProblemSetup& st, NlpSolverOptions& o) {
  o.max_step.setZero(kElementVars * (st.fixed_elements + st.variable_elements));
  for (int j = 0; j * kElementVars < o.max_step.size(); ++j) o.max_step[kElementVars * j + kAlpha] = st.settings.max_alpha_step;
}

}  // namespace

SolveSummary LeaderPlanner::solveAndSnap(LeaderProblemSetup& st, NlpSolverOptions o,
                                         std::vector<ControlElement>& result, Eigen::MatrixXd& hessian) {
  limitAlphaSteps(st, o);
  SolveSummary summary = solveAround(*solver_, st, o, result, hessian, deadline_);
  // A maneuver the solver shrank below the counting threshold is removed: α = 0 exactly, and a
  // short warm re-solve repairs what the snap changed. (An α of at most kNegligibleAlpha moves
  // the leader by r·α ≤ 0.5 mm: set to 0 without a re-solve; the funnel keeps most α at 0 to
  // round-off.)
  bool snapped = false;
  for (size_t j = 0; j < result.size(); ++j)
    if (st.alpha_free[j] && std::abs(result[j].alpha) <= kManeuverThreshold) {
      snapped = snapped || std::abs(result[j].alpha) > kNegligibleAlpha;
      result[j].alpha = 0.0;
      st.alpha_free[j] = false;
    }
  if (!snapped) return summary;
  if (secondsLeft(deadline_) <= 0.0) {  // judged as snapped, not repaired
    summary.x = packElements(result);
    markTimeSpent(summary, "maneuvers below the counting threshold removed, not re-solved");
    return summary;
  }
  o.warm_start = true;
  const double ms = summary.solve_ms;
  const int its = summary.iterations;
  summary = solveAround(*solver_, st, o, result, hessian, deadline_);
  summary.solve_ms += ms;
  summary.iterations += its;
  return summary;
}

LeaderPlan LeaderPlanner::solve(const LeaderProblemSetup& setup, const std::vector<ControlElement>& guess, bool warm,
                                bool search_maneuvers) {
  LeaderProblemSetup st = withAlphaVariables(setup, guess);
  const NlpSolverOptions o = solverOptions(setup.settings, warm);
  // planner.max_cpu_time bounds the whole plan (docs/scenario-format.md), not each of its solves.
  deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(setup.settings.max_cpu_time));
  std::vector<ControlElement> result = guess;
  Eigen::MatrixXd hessian;
  if (warm)
    hessian = shiftedHessian(hessian_, hessian_fixed_, static_cast<int>(guess.size()), st.fixed_elements);
  const SolveSummary summary = solveAndSnap(st, o, result, hessian);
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
      plan = std::move(kept);
    }
  }
  const auto& S = st.settings;
  if ((!warm || search_maneuvers) && S.insert_maneuvers && S.optimize_maneuvers) tryManeuvers(st, o, guess, plan);
  // (Not with optimize_maneuvers false: the user asked for the guess' maneuvers as given.)
  if (!warm && S.try_arc_for_maneuver && S.optimize_maneuvers && plan.feasible) tryArcs(st, o, plan);
  return plan;
}

void LeaderPlanner::tryManeuvers(const LeaderProblemSetup& st, NlpSolverOptions o,
                                 const std::vector<ControlElement>& guess, LeaderPlan& plan) {
  // Turns of the plan, and of the guess when the plan is not feasible (its arcs may be what is
  // infeasible): each flown as a maneuver instead (maneuver_search.hpp), re-solved warm; the
  // cheaper feasible plan (or any feasible one, when the plan is not) wins.
  // Every term of the objective is ≥ 0, and a plan with a maneuver pays at least its rotation
  // penalty at the counting threshold and the migration's hover: a feasible plan cheaper than that
  // cannot be beaten by a maneuver (corridor, weight 75: 26.9 against 295), so nothing is tried.
  const auto& S = st.settings;
  const double floor = S.weights.rotation * rotationPenalty(kManeuverThreshold, S.rotation_penalty) +
                       S.weights.time * S.migration_time;
  if (plan.feasible && plan.terms.total <= floor) return;
  const double amin = S.rotation_penalty.alpha_min;
  std::vector<std::vector<ControlElement>> sources{plan.elements};
  if (!plan.feasible) sources.push_back(guess);
  // A candidate needs to be judged, not polished: it stops on a feasible plateau, at half the cap
  // (the winner is polished after).
  const NlpSolverOptions full = o;
  LeaderProblemSetup winner;
  bool candidate_won = false;
  o.warm_start = true;
  o.stop_on_stall = true;
  o.max_iterations = std::max(1, o.max_iterations / 2);
  int tried = 0, inserted = 0;
  bool out_of_time = false;
  for (const auto& source : sources)
    for (const Turn& turn : findTurns(source, kTurnRate, amin)) {
      if (tried == kMaxManeuverTries) break;
      out_of_time = secondsLeft(deadline_) <= 0.0;
      if (out_of_time) break;
      ++tried;
      std::vector<ControlElement> candidate = turnAsManeuver(source, turn);
      LeaderProblemSetup sc = st;
      sc.alpha_free.assign(candidate.size(), true);
      Eigen::MatrixXd hessian;
      const SolveSummary s = solveAndSnap(sc, o, candidate, hessian);
      plan.summary.solve_ms += s.solve_ms;
      plan.summary.iterations += s.iterations;
      LeaderPlan c = judge(sc, candidate);
      c.feasible = c.feasible && s.max_violation < 1e-3;
      if (!c.feasible || (plan.feasible && c.terms.total >= plan.terms.total)) continue;
      c.summary = candidateSummary(s, plan.summary);
      inserted += countManeuvers(c.elements) > countManeuvers(plan.elements);
      plan = std::move(c);
      hessian_ = std::move(hessian);
      winner = sc;
      candidate_won = true;
    }
  if (candidate_won && !usable(plan.summary.status)) polishCandidate(winner, full, plan);
  if (tried > 0)
    plan.summary.message += "; insert_maneuvers: " + std::to_string(inserted) + " of " + std::to_string(tried) +
                            " turns kept as maneuvers";
  if (out_of_time) markTimeSpent(plan.summary, "insert_maneuvers stopped after " + std::to_string(tried) + " turns");
}

// A candidate that won stopped on a feasible plateau: solved on from there with the plan's own
// options, so that the plan it becomes ends at a KKT point like any other (or says it did not).
void LeaderPlanner::polishCandidate(const LeaderProblemSetup& st, NlpSolverOptions o, LeaderPlan& plan) {
  o.warm_start = true;
  LeaderProblemSetup sp = st;
  std::vector<ControlElement> elements = plan.elements;
  Eigen::MatrixXd hessian = hessian_;
  const SolveSummary s = solveAndSnap(sp, o, elements, hessian);
  plan.summary.solve_ms += s.solve_ms;
  plan.summary.iterations += s.iterations;
  LeaderPlan polished = judge(sp, elements);
  polished.feasible = polished.feasible && s.max_violation < 1e-3;
  if (!polished.feasible || polished.terms.total > plan.terms.total) return;
  polished.summary = candidateSummary(s, plan.summary);
  plan = std::move(polished);
  hessian_ = std::move(hessian);
}

void LeaderPlanner::tryArcs(LeaderProblemSetup st, NlpSolverOptions o, LeaderPlan& plan) {
  // Each maneuver the plan kept is also tried as an arc — α = 0 and the turn flown by
  // the maneuver's own element (ω += α/Δt, within the limits) — re-solved warm; the cheaper
  // feasible plan wins. Off by default: keeping the guess' maneuvers is the thesis' behaviour.
  o.warm_start = true;
  int tried = 0, replaced = 0;
  bool out_of_time = false;
  for (size_t j = 0; j < plan.elements.size(); ++j) {
    if (std::abs(plan.elements[j].alpha) <= kManeuverThreshold) continue;
    out_of_time = secondsLeft(deadline_) <= 0.0;
    if (out_of_time) break;
    ++tried;
    std::vector<ControlElement> arc = plan.elements;
    // The turn flown by this element and, where ω_max does not allow it in one, the next ones.
    const double w = st.limits.omega_max;
    double rest = arc[j].alpha;
    arc[j].alpha = 0.0;
    for (size_t k = j; k < arc.size() && std::abs(rest) > 1e-9; ++k) {
      const double omega = std::clamp(arc[k].omega + rest / arc[k].dt, -w, w);
      rest -= (omega - arc[k].omega) * arc[k].dt;
      arc[k].omega = omega;
    }
    LeaderProblemSetup sa = st;
    sa.alpha_free[j] = false;
    sa.alpha_fixed[j] = 0.0;
    Eigen::MatrixXd hessian;
    const SolveSummary s = solveAround(*solver_, sa, o, arc, hessian, deadline_);
    plan.summary.solve_ms += s.solve_ms;
    plan.summary.iterations += s.iterations;
    LeaderPlan candidate = judge(sa, arc);
    candidate.feasible = candidate.feasible && s.max_violation < 1e-3;
    if (candidate.feasible && candidate.terms.total < plan.terms.total) {
      candidate.summary = candidateSummary(s, plan.summary);
      plan = std::move(candidate);
      st = sa;
      ++replaced;
    }
  }
  plan.summary.message += "; try_arc_for_maneuver: " + std::to_string(replaced) + " of " +
                          std::to_string(tried) + " maneuvers replaced by arcs";
  if (out_of_time) markTimeSpent(plan.summary, "try_arc_for_maneuver stopped after " + std::to_string(tried) + " maneuvers");
}

}  // namespace vleader
