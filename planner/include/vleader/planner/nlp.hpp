#pragma once
// A smooth constrained problem  min f(x)  s.t.  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u,
// with exact first derivatives, and the solver summary (problem, solver and result
// apart). Ipopt stays behind nlp_solver.cpp.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vleader {

/// Problems evaluate everything at once for one x (distance queries dominate the cost and are
/// shared by objective, constraints and their derivatives).
struct NlpEvaluation {
  double f = 0.0;
  Eigen::VectorXd grad;        ///< n
  Eigen::VectorXd g;           ///< m
  Eigen::VectorXd jac_values;  ///< values in the order of jacobianStructure()
};

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  virtual void bounds(Eigen::VectorXd& x_l, Eigen::VectorXd& x_u, Eigen::VectorXd& g_l,
                      Eigen::VectorXd& g_u) const = 0;
  /// (row, col) of every structurally non-zero Jacobian entry.
  virtual const std::vector<std::pair<int, int>>& jacobianStructure() const = 0;
  /// Fills `out` at x; `derivatives` false may skip grad and jac_values. A point the problem
  /// cannot evaluate (non-finite x, or a trajectory that overflows) gives NaN values, never an
  /// exception: every backend takes a non-finite evaluation as a failed point (a rejected step, or
  /// the solve's end as a numerical failure).
  virtual void evaluate(const Eigen::VectorXd& x, bool derivatives, NlpEvaluation& out) const = 0;
  /// Optional second-order information for quasi-Newton methods: objective terms that each depend
  /// on one variable (a penalty's funnel), known exactly. `gradient`: their gradient; `curvature`:
  /// the convex part of their second derivative (n entries ≥ 0). vleader's SQP models these terms
  /// exactly and learns only the rest of the Lagrangian's curvature. false: none.
  virtual bool separableTerms(const Eigen::VectorXd& x, Eigen::VectorXd& gradient, Eigen::VectorXd& curvature) const {
    (void)x;
    (void)gradient;
    (void)curvature;
    return false;
  }
  /// Optional exact second derivatives: the Hessian of the Lagrangian
  ///   σ ∇²f(x) + Σ_i λ_i ∇²g_i(x)
  /// (Ipopt's sign convention; vleader's SQP, whose Lagrangian is f − yᵀg, passes σ = 1, λ = −y)
  /// as a dense symmetric n × n matrix, both triangles filled. `lambda` has m entries. false: the
  /// problem has none, and the backends use quasi-Newton approximations.
  virtual bool lagrangianHessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                                 Eigen::MatrixXd& hessian) const {
    (void)x;
    (void)sigma;
    (void)lambda;
    (void)hessian;
    return false;
  }
};

enum class SolveStatus {
  Success,          ///< converged to a local optimum within tolerance
  AcceptableLevel,  ///< stopped at Ipopt's acceptable level
  Infeasible,       ///< converged to a point of local infeasibility
  MaxIterations,
  MaxTime,
  /// vleader's SQP with `stop_on_stall`: the best feasible objective stopped improving before a
  /// KKT point was reached (a result, not a solution: not `usable`).
  Stalled,
  NumericalFailure,
  InvalidProblem,
  Other
};

const char* toString(SolveStatus s);
/// A usable result: success or acceptable level (for vleader's SQP: a KKT point at the tolerance
/// or at the acceptable tolerance).
inline bool usable(SolveStatus s) { return s == SolveStatus::Success || s == SolveStatus::AcceptableLevel; }

/// First-order optimality at a point with multiplier estimates, each measure scaled (vleader's
/// SQP; nlp_solver_sqp.cpp says how): a KKT point has all three at 0.
struct KktResidual {
  double stationarity = INFINITY;     ///< |∇f − Jᵀy − z|∞ / max(1, |∇f|∞, |Jᵀy + z|∞)
  double complementarity = INFINITY;  ///< max |multiplier · slack| / max(1, |f|)
  double feasibility = INFINITY;      ///< largest row or bound violation (absolute)
};

struct SolveSummary {
  SolveStatus status = SolveStatus::Other;
  /// Which test ended the solve, in words ("kkt", "acceptable kkt", "iteration cap", ...).
  std::string stopped_by;
  KktResidual kkt;  ///< at the last iterate the solver measured it (vleader's SQP only)
  int iterations = 0;
  int evaluations = 0;
  double cost = 0.0;
  double max_violation = 0.0;  ///< largest constraint violation at x
  double solve_ms = 0.0;
  std::string message;
  Eigen::VectorXd x;
  /// vleader's SQP: its quasi-Newton matrix at the end (n × n), for the next solve's WarmStart;
  /// empty for the other backends.
  Eigen::MatrixXd hessian;
};

/// Which method solves the problem (all real solvers; docs/performance.md says when which).
enum class NlpAlgorithm {
  /// Ipopt (sparse; any size): with the problem's exact Hessian of the Lagrangian when it gives
  /// one (NlpProblem::lagrangianHessian, NlpSolverOptions::exact_hessian), else limited-memory.
  InteriorPoint,
  /// NLopt's SLSQP: dense SQP with a full BFGS Hessian; for small problems (≲ 200 variables).
  Slsqp,
  /// vleader's own line-search SQP (dense, ≲ 300 variables): damped BFGS, Goldfarb–Idnani QP,
  /// L1 merit; its quasi-Newton matrix can be carried from one MPC step to the next
  /// (WarmStart::hessian), and variables fixed by their bounds leave the QP.
  Sqp
};

struct NlpSolverOptions {
  NlpAlgorithm algorithm = NlpAlgorithm::InteriorPoint;
  /// Sqp and Slsqp: retry an unusable result with Ipopt. Callers with a cheap fallback of their
  /// own (the followers fly their shifted last plan) turn it off.
  bool sqp_retry = true;
  int max_iterations = 200;
  double tolerance = 1e-6;
  double acceptable_tolerance = 1e-4;
  double constraint_tolerance = 1e-6;
  double max_cpu_time = 10.0;
  bool warm_start = false;         ///< initial point taken as is (warm start bound push is small)
  bool check_derivatives = false;  ///< Ipopt's derivative test (debugging; second-order with exact_hessian)
  /// Ipopt: use the problem's lagrangianHessian when it has one (false: always limited-memory).
  /// The Hessian goes to Ipopt as a dense lower triangle, n(n+1)/2 entries.
  bool exact_hessian = true;
  /// Ipopt's bound_relax_factor (its default 1e-8 lets bounds be exceeded by that).
  double bound_relax = 1e-10;
  /// Sqp only (thesis 4.2, CFSQP's property): every accepted iterate keeps the inequality rows
  /// it has met once (from a feasible start: all of them); trial points that leave one are
  /// rejected by the line search.
  bool feasible_iterates = false;
  /// Sqp only: per variable, the largest change of one iteration (≤ 0 or empty: unbounded).
  Eigen::VectorXd max_step;
  /// Sqp only: end a solve that stalls on a feasible plateau (status Stalled) instead of going on
  /// to a KKT point or the iteration cap — for warm MPC steps, where the shifted plan is already
  /// near-optimal and each step's time counts.
  bool stop_on_stall = false;
  /// Sqp only: called after every accepted iterate (traces, tests that check the iterates).
  std::function<void(int iteration, const Eigen::VectorXd& x, const NlpEvaluation& e)> on_iterate;
  std::string validate() const;  ///< empty when valid
};

/// Where a solve starts: the point and, for vleader's SQP, the quasi-Newton matrix a previous
/// solve of a similar problem ended with (SolveSummary::hessian; an MPC step hands it to the
/// next). Other backends use x only.
struct WarmStart {
  Eigen::VectorXd x;
  Eigen::MatrixXd hessian;  ///< n × n, symmetric positive definite; empty: a cold start
};

/// Ipopt, vleader's SQP or SLSQP (options.algorithm). Each
/// backend is made on first use and kept: the Ipopt application only when Ipopt runs (first
/// choice or retry), then reused across solves (docs/dependencies.md: ~5 ms fixed overhead
/// otherwise). Not thread-safe: one solver per thread.
class NlpSolver {
 public:
  explicit NlpSolver(NlpSolverOptions options = {});
  ~NlpSolver();
  NlpSolver(const NlpSolver&) = delete;
  NlpSolver& operator=(const NlpSolver&) = delete;

  SolveSummary solve(const NlpProblem& problem, const WarmStart& start);
  SolveSummary solve(const NlpProblem& problem, const Eigen::VectorXd& x0);  ///< a cold start at x0
  const NlpSolverOptions& options() const { return options_; }
  void setOptions(const NlpSolverOptions& options);

 private:
  struct Impl;
  NlpSolverOptions options_;
  std::unique_ptr<Impl> impl_;
};

/// Largest violation of bounds and constraints at x (0 when feasible).
double maxViolation(const NlpProblem& problem, const Eigen::VectorXd& x);
/// The same from an evaluation `e` at x the caller has already made (no evaluation).
double maxViolation(const NlpProblem& problem, const Eigen::VectorXd& x, const NlpEvaluation& e);

/// The constraint Jacobian of an evaluation with derivatives as a dense m × n matrix.
Eigen::MatrixXd denseJacobian(const NlpProblem& problem, const NlpEvaluation& e);

}  // namespace vleader
