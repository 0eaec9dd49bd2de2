// The dense SQP backend (private): NLopt's SLSQP (Kraft's sequential least squares QP with a
// full BFGS Hessian) over vleader::NlpProblem. For the small MPC problems of the followers and the
// leader (tens to a few hundred variables) its per-iteration cost is microseconds, where Ipopt
// 3.11 with MUMPS 5.5 pays ~1–3 ms per iteration in MUMPS call overhead and timing system calls
// (docs/performance.md).

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "nlp_backends.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {


// One-sided rows c(x) ≤ 0 built from g_l ≤ g(x) ≤ g_u; equalities kept apart.
struct Row {
  int index;
  double sign;  // +1: g − bound ≤ 0, −1: bound − g ≤ 0
  double bound;
};

struct Context {
  const NlpProblem* problem = nullptr;
  std::vector<Row> inequalities, equalities;
  Eigen::VectorXd xl, xu, gl, gu;
  Eigen::VectorXd x_last;
  NlpEvaluation eval;
  bool have = false;
  int evaluations = 0;
  // Dense Jacobian scratch (row-major m × n).
  std::vector<double> dense;
  BestFeasible best;
  nlopt_opt opt = nullptr;
  // SLSQP's least-squares subproblem can break down (many nearly dependent rows) and hand back
  // a NaN step, or a finite step whose trajectory overflows; the problem is not evaluated at a
  // non-finite point (its distance queries refuse one) and a non-finite value is not passed on:
  // the solve stops as a numerical failure at the last finite iterate.
  bool non_finite_iterate = false;
  NlpEvaluation trial;

  bool stop() {
    non_finite_iterate = true;
    nlopt_force_stop(opt);
    return false;
  }

  /// Evaluates at x (cached); false when x or its evaluation is not finite and the solve is being stopped.
  bool update(unsigned n, const double* x) {
    Eigen::Map<const Eigen::VectorXd> xm(x, n);
    if (!xm.allFinite()) return stop();
    if (have && x_last.size() == static_cast<Eigen::Index>(n) && xm == x_last) return true;
    problem->evaluate(xm, true, trial);
    if (!std::isfinite(trial.f) || !trial.g.allFinite() || !trial.grad.allFinite() || !trial.jac_values.allFinite())
      return stop();
    x_last = xm;
    std::swap(eval, trial);
    have = true;
    ++evaluations;
    const auto& s = problem->jacobianStructure();
    const int nn = static_cast<int>(n);
    dense.assign(static_cast<size_t>(eval.g.size()) * nn, 0.0);
    for (size_t k = 0; k < s.size(); ++k)
      dense[static_cast<size_t>(s[k].first) * nn + s[k].second] += eval.jac_values[k];
    best.offer(x_last, eval, xl, xu, gl, gu);
    return true;
  }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  if (!c->update(n, x)) {
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;
  }
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = c->eval.grad[i];
  return std::isfinite(c->eval.f) ? c->eval.f : HUGE_VAL;
}

void rows(const std::vector<Row>& list, unsigned m, double* result, unsigned n, const double* x, double* grad,
          Context* c) {
  if (!c->update(n, x)) {
    std::fill(result, result + m, HUGE_VAL);
    if (grad) std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
    return;
  }
  for (unsigned r = 0; r < m; ++r) {
    const Row& row = list[r];
    result[r] = row.sign * (c->eval.g[row.index] - row.bound);
    if (grad) {
      const double* src = c->dense.data() + static_cast<size_t>(row.index) * n;
      double* dst = grad + static_cast<size_t>(r) * n;
      for (unsigned j = 0; j < n; ++j) dst[j] = row.sign * src[j];
    }
  }
}

void inequalityRows(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  rows(c->inequalities, m, result, n, x, grad, c);
}

void equalityRows(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  rows(c->equalities, m, result, n, x, grad, c);
}

SolveStatus mapStatus(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return SolveStatus::Success;
    case NLOPT_MAXEVAL_REACHED:
      return SolveStatus::MaxIterations;
    case NLOPT_MAXTIME_REACHED:
      return SolveStatus::MaxTime;
    case NLOPT_ROUNDOFF_LIMITED:
      return SolveStatus::AcceptableLevel;
    case NLOPT_INVALID_ARGS:
      return SolveStatus::InvalidProblem;
    case NLOPT_FAILURE:
    case NLOPT_OUT_OF_MEMORY:
      return SolveStatus::NumericalFailure;
    default:
      return SolveStatus::Other;
  }
}

}  // namespace

SolveSummary solveSlsqp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                        const NlpSolverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = problem.numVariables();
  Context c;
  c.problem = &problem;
  problem.bounds(c.xl, c.xu, c.gl, c.gu);
  for (int i = 0; i < c.gl.size(); ++i) {
    const bool lo = c.gl[i] > -kBoundInfinity, hi = c.gu[i] < kBoundInfinity;
    if (lo && hi && c.gu[i] - c.gl[i] <= 1e-12) {
      c.equalities.push_back({i, 1.0, c.gl[i]});
      continue;
    }
    if (lo) c.inequalities.push_back({i, -1.0, c.gl[i]});
    if (hi) c.inequalities.push_back({i, 1.0, c.gu[i]});
  }

  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
  c.opt = opt;
  std::vector<double> lb(n), ub(n), x(n);
  for (int i = 0; i < n; ++i) {
    lb[i] = c.xl[i] > -kBoundInfinity ? c.xl[i] : -HUGE_VAL;
    ub[i] = c.xu[i] < kBoundInfinity ? c.xu[i] : HUGE_VAL;
    x[i] = std::clamp(x0[i], c.xl[i], c.xu[i]);
  }
  nlopt_set_lower_bounds(opt, lb.data());
  nlopt_set_upper_bounds(opt, ub.data());
  nlopt_set_min_objective(opt, objective, &c);
  const double ctol = options.constraint_tolerance;
  if (!c.inequalities.empty()) {
    std::vector<double> tol(c.inequalities.size(), ctol);
    nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(tol.size()), inequalityRows, &c, tol.data());
  }
  if (!c.equalities.empty()) {
    std::vector<double> tol(c.equalities.size(), ctol);
    nlopt_add_equality_mconstraint(opt, static_cast<unsigned>(tol.size()), equalityRows, &c, tol.data());
  }
  // SLSQP stops when a step changes f or x by less than these (relative) amounts.
  // Only the relative change of f ends a solve: a step-size test stopped the leader early, on
  // short steps of the first BFGS iterations (corridor: 38 s instead of 20 s time of flight).
  nlopt_set_ftol_rel(opt, options.tolerance);
  nlopt_set_xtol_rel(opt, 0.0);
  // One SQP iteration takes one evaluation, plus one per line-search backtrack.
  nlopt_set_maxeval(opt, 2 * options.max_iterations);
  nlopt_set_maxtime(opt, options.max_cpu_time);

  double f = 0.0;
  const std::vector<double> x_start = x;
  const nlopt_result r = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);

  SolveSummary s;
  s.status = c.non_finite_iterate ? SolveStatus::NumericalFailure : mapStatus(r);
  s.iterations = c.evaluations;
  // After a NaN step the last point evaluated is the solver's final one.
  if (c.non_finite_iterate) {
    if (c.have)
      Eigen::Map<Eigen::VectorXd>(x.data(), n) = c.x_last;
    else
      x = x_start;  // not even the first point evaluated finitely: the start, as given
  }
  s.x = c.best.choose(problem, Eigen::Map<const Eigen::VectorXd>(x.data(), n));
  NlpEvaluation e;
  problem.evaluate(s.x, false, e);
  s.cost = e.f;
  s.max_violation = maxViolation(problem, s.x);
  // SLSQP's stop tests are on steps, not on feasibility: an infeasible end is not a success.
  if (usable(s.status) && s.max_violation > std::max(ctol, 1e-6) * 10) s.status = SolveStatus::Infeasible;
  s.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.message = std::string("slsqp: ") + toString(s.status) + " after " + std::to_string(s.iterations) +
              " evaluations, max violation " + std::to_string(s.max_violation);
  return s;
}

}  // namespace vleader
