#pragma once
// Runs the leader problem through the solver and judges the result (a summary, never
// an exception, for a solve that did not converge).

#include <chrono>
#include <memory>
#include <vector>

#include "vleader/planner/initial_trajectory.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/planner/nlp.hpp"

namespace vleader {

struct LeaderPlan {
  std::vector<ControlElement> elements;
  int variable_elements = 0;
  SolveSummary summary;
  LeaderTerms terms;
  /// Solver usable, constraints met, and clearance ≥ safety distance on a resampling 10× finer
  /// than the planner's own samples.
  bool feasible = false;
  ClearanceReport clearance;
  bool reached_goal = false;  ///< end point within the goal tolerance
};

class LeaderPlanner {
 public:
  LeaderPlanner();
  ~LeaderPlanner();
  /// `warm`: the guess is the previous solution after shiftExtendedVector (MPC step); the SQP
  /// backend then also starts from the previous solve's quasi-Newton matrix, shifted likewise.
  /// `search_maneuvers`: an MPC step also tries the plan's sharp turns as rotation maneuvers
  /// (planner.insert_maneuvers; a global plan always does) — after a discovery, say.
  LeaderPlan solve(const LeaderProblemSetup& setup, const std::vector<ControlElement>& guess, bool warm,
                   bool search_maneuvers = false);
  /// Judges a given trajectory as `solve` judges its result (used for initial trajectories and fallbacks).
  static LeaderPlan judge(const LeaderProblemSetup& setup, const std::vector<ControlElement>& elements);

 private:
  /// One solve, then maneuvers shrunk below the counting threshold removed (and re-solved).
  SolveSummary solveAndSnap(LeaderProblemSetup& st, NlpSolverOptions o, std::vector<ControlElement>& result,
                            Eigen::MatrixXd& hessian);
  /// planner.insert_maneuvers: sharp turns also tried as rotation maneuvers.
  void polishCandidate(const LeaderProblemSetup& st, NlpSolverOptions o, LeaderPlan& plan);
  void tryManeuvers(const LeaderProblemSetup& st, NlpSolverOptions o, const std::vector<ControlElement>& guess,
                    LeaderPlan& plan);
  /// planner.try_arc_for_maneuver: each maneuver of a global plan also tried as an arc.
  void tryArcs(LeaderProblemSetup setup, NlpSolverOptions options, LeaderPlan& plan);

  /// planner.max_cpu_time from the start of `solve`: every solve of one plan (candidate rounds,
  /// the snap's re-solve, maneuver and arc candidates, a polish) shares it.
  std::chrono::steady_clock::time_point deadline_;
  std::unique_ptr<NlpSolver> solver_;
  Eigen::MatrixXd hessian_;  ///< the last solve's quasi-Newton matrix (SQP backend), its elements:
  int hessian_fixed_ = 0;    ///< N of that solve
};

}  // namespace vleader
