#pragma once
// The solver backends behind NlpSolver (private to planner/).

#include <algorithm>
#include <cmath>
#include <memory>

#include "vleader/planner/nlp.hpp"

namespace vleader {

/// The best feasible point of a solve: an iteration-capped solve then never returns something
/// worse than a feasible iterate (both backends keep one).
struct BestFeasible {
  Eigen::VectorXd x;
  double f = INFINITY;
  Eigen::VectorXd g;  ///< the constraints at x (the caller need not evaluate x again)
  double tolerance = 1e-6;
  /// Offers the evaluated point (x, e) within the bounds (xl, xu, gl, gu).
  void offer(const Eigen::VectorXd& xv, const NlpEvaluation& e, const Eigen::VectorXd& xl,
             const Eigen::VectorXd& xu, const Eigen::VectorXd& gl, const Eigen::VectorXd& gu) {
    if (!std::isfinite(e.f) || !(e.f < f)) return;
    double v = 0.0;
    for (int i = 0; i < e.g.size(); ++i) v = std::max({v, gl[i] - e.g[i], e.g[i] - gu[i]});
    for (int i = 0; i < xv.size(); ++i) v = std::max({v, xl[i] - xv[i], xv[i] - xu[i]});
    if (v <= tolerance) {
      f = e.f;
      x = xv;
      g = e.g;
    }
  }
  /// true: the best feasible iterate is the result, not the solver's final point (that one is
  /// infeasible or worse); `last` is the final point's evaluation.
  bool bestWins(const NlpProblem& problem, const Eigen::VectorXd& final_x, const NlpEvaluation& last) const {
    return x.size() == final_x.size() && (maxViolation(problem, final_x, last) > tolerance || !(last.f <= f));
  }
  /// The solver's final point or the best feasible iterate (bestWins), evaluating the final one.
  Eigen::VectorXd choose(const NlpProblem& problem, const Eigen::VectorXd& final_x) const {
    if (x.size() != final_x.size()) return final_x;
    NlpEvaluation last;
    problem.evaluate(final_x, false, last);
    return bestWins(problem, final_x, last) ? x : final_x;
  }
};

/// One solver method behind NlpSolver: solves a problem from a warm start with validated options.
/// A backend may keep state between solves (Ipopt's application); it is used by one thread.
class NlpBackend {
 public:
  virtual ~NlpBackend() = default;
  virtual SolveSummary solve(const NlpProblem& problem, const WarmStart& start, const NlpSolverOptions& options) = 0;
};

/// The backend of an algorithm (nlp_solver.cpp); Ipopt's in nlp_solver_ipopt.cpp.
std::unique_ptr<NlpBackend> makeNlpBackend(NlpAlgorithm algorithm);
std::unique_ptr<NlpBackend> makeIpoptBackend();

/// NLopt's SLSQP: dense SQP with a BFGS Hessian, for small problems (nlp_solver_slsqp.cpp).
SolveSummary solveSlsqp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                        const NlpSolverOptions& options);

/// vleader's line-search SQP (nlp_solver_sqp.cpp). `hessian`: in, the initial quasi-Newton
/// matrix (n × n; any other size: the identity); out, the final one. May be null.
SolveSummary solveActiveSetSqp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                               const NlpSolverOptions& options, Eigen::MatrixXd* hessian);

}  // namespace vleader
