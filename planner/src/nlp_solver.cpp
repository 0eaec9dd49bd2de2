// NlpSolver: the backend factory, the status words, the own KKT check of the other solvers'
// results and the Ipopt retry.

#include <algorithm>
#include <cmath>
#include <string>

#include "kkt_estimate.hpp"
#include "nlp_backends.hpp"
#include "vleader/planner/nlp.hpp"

namespace vleader {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Success:
      return "success";
    case SolveStatus::AcceptableLevel:
      return "acceptable";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::MaxIterations:
      return "max_iterations";
    case SolveStatus::MaxTime:
      return "max_time";
    case SolveStatus::Stalled:
      return "stalled";
    case SolveStatus::NumericalFailure:
      return "numerical_failure";
    case SolveStatus::InvalidProblem:
      return "invalid_problem";
    case SolveStatus::Other:
      return "other";
  }
  return "other";
}

std::string NlpSolverOptions::validate() const {
  if (max_iterations < 1) return "max_iterations must be at least 1";
  if (!(tolerance > 0)) return "tolerance must be positive";
  if (!(acceptable_tolerance > 0)) return "acceptable_tolerance must be positive";
  if (!(constraint_tolerance > 0)) return "constraint_tolerance must be positive";
  if (!(max_cpu_time > 0)) return "max_cpu_time must be positive";
  return {};
}

Eigen::MatrixXd denseJacobian(const NlpProblem& p, const NlpEvaluation& e) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  const auto& structure = p.jacobianStructure();
  for (size_t k = 0; k < structure.size(); ++k) J(structure[k].first, structure[k].second) += e.jac_values[k];
  return J;
}

double maxViolation(const NlpProblem& p, const Eigen::VectorXd& x) {
  NlpEvaluation e;
  p.evaluate(x, false, e);
  return maxViolation(p, x, e);
}

double maxViolation(const NlpProblem& p, const Eigen::VectorXd& x, const NlpEvaluation& e) {
  Eigen::VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  double v = 0.0;
  for (int i = 0; i < x.size(); ++i) v = std::max({v, xl[i] - x[i], x[i] - xu[i]});
  for (int i = 0; i < e.g.size(); ++i) v = std::max({v, gl[i] - e.g[i], e.g[i] - gu[i]});
  if (!std::isfinite(e.f) || !e.g.allFinite()) v = INFINITY;
  return v;
}


namespace {

// options.max_cpu_time bounds an NlpSolver::solve as a whole: a second solve (the Ipopt retry,
// the resumed Ipopt solve) gets what the first left, and none when nothing is left (false).
bool withTimeLeft(NlpSolverOptions& options, double spent_ms) {
  options.max_cpu_time -= spent_ms / 1000.0;
  return options.max_cpu_time > 0.0;
}

class SqpBackend final : public NlpBackend {
 public:
  SolveSummary solve(const NlpProblem& problem, const WarmStart& start, const NlpSolverOptions& options) override {
    Eigen::MatrixXd h = start.hessian;
    SolveSummary s = solveActiveSetSqp(problem, start.x, options, &h);
    s.hessian = std::move(h);
    return s;
  }
};

class SlsqpBackend final : public NlpBackend {
 public:
  SolveSummary solve(const NlpProblem& problem, const WarmStart& start, const NlpSolverOptions& options) override {
    return solveSlsqp(problem, start.x, options);
  }
};

// SLSQP stops on small steps and Ipopt on its scaled error: a `usable` status from either is
// checked against an own multiplier estimate (kkt_estimate.hpp), and one far from stationarity or
// complementarity becomes `stalled` (a feasible result, not a solution) or a numerical failure.
// vleader's SQP stops on its own KKT test and needs no second opinion. true: overruled.
bool verifyStationarity(const NlpProblem& problem, const NlpSolverOptions& options, SolveSummary& s) {
  if (!usable(s.status)) return false;
  s.kkt = estimateKkt(problem, s.x, std::max(1e-6, 10 * options.constraint_tolerance));
  if (s.kkt.stationarity <= kStationarityLimit && s.kkt.complementarity <= kComplementarityLimit) return false;
  s.status = s.max_violation <= 10 * options.constraint_tolerance ? SolveStatus::Stalled
                                                                    : SolveStatus::NumericalFailure;
  s.stopped_by = "not stationary (own KKT check)";
  s.message += "; own KKT check: stationarity " + std::to_string(s.kkt.stationarity) + ", complementarity " +
               std::to_string(s.kkt.complementarity) + ", so " + toString(s.status);
  return true;
}

}  // namespace

std::unique_ptr<NlpBackend> makeNlpBackend(NlpAlgorithm algorithm) {
  switch (algorithm) {
    case NlpAlgorithm::InteriorPoint:
      return makeIpoptBackend();
    case NlpAlgorithm::Slsqp:
      return std::make_unique<SlsqpBackend>();
    case NlpAlgorithm::Sqp:
      return std::make_unique<SqpBackend>();
  }
  throw std::invalid_argument("NlpSolver: unknown algorithm");
}

// One backend per algorithm, each made on first use: a solver that never needs Ipopt never
// creates an Ipopt application.
struct NlpSolver::Impl {
  std::unique_ptr<NlpBackend> backends[3];
  NlpBackend& backend(NlpAlgorithm a) {
    std::unique_ptr<NlpBackend>& b = backends[static_cast<int>(a)];
    if (!b) b = makeNlpBackend(a);
    return *b;
  }
  SolveSummary solveIpopt(const NlpProblem& problem, const WarmStart& start, const NlpSolverOptions& options);
};

// Ipopt, its usable result checked. One the check overrules is resumed once from the point it
// returned, with fresh multipliers: Ipopt's scaled optimality error divides the dual
// infeasibility by the size of its multipliers (s_d, Ipopt's paper, eq. 6), so multipliers that
// blew up (dependent equality rows make the Newton system singular in their direction) let it
// stop anywhere; and a solve that ended at a stationary point worse than an iterate it passed
// returns that iterate (BestFeasible), from which the descent goes on. The resumed result
// replaces the first when it is usable, or feasible and cheaper; the time and iterations of
// both count.
SolveSummary NlpSolver::Impl::solveIpopt(const NlpProblem& problem, const WarmStart& start,
                                         const NlpSolverOptions& options) {
  NlpBackend& ipopt = backend(NlpAlgorithm::InteriorPoint);
  SolveSummary s = ipopt.solve(problem, start, options);
  if (!verifyStationarity(problem, options, s)) return s;
  NlpSolverOptions rest = options;
  if (!withTimeLeft(rest, s.solve_ms)) {
    s.status = SolveStatus::MaxTime;
    s.message += "; not resumed: max_cpu_time spent";
    return s;
  }
  SolveSummary r = ipopt.solve(problem, WarmStart{s.x, {}}, rest);
  verifyStationarity(problem, options, r);
  const double feasible = 10 * options.constraint_tolerance;
  const bool better = usable(r.status) || (r.max_violation <= feasible && r.cost < s.cost);
  SolveSummary& kept = better ? r : s;
  kept.solve_ms = s.solve_ms + r.solve_ms;
  kept.iterations = s.iterations + r.iterations;
  kept.message = s.message + "; resumed from there: " + r.message + (better ? "" : "; the first result kept");
  return std::move(kept);
}

NlpSolver::NlpSolver(NlpSolverOptions options) : impl_(std::make_unique<Impl>()) { setOptions(options); }

NlpSolver::~NlpSolver() = default;

void NlpSolver::setOptions(const NlpSolverOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw std::invalid_argument("NlpSolverOptions: " + err);
  options_ = options;
}

SolveSummary NlpSolver::solve(const NlpProblem& problem, const Eigen::VectorXd& x0) {
  return solve(problem, WarmStart{x0, {}});
}

SolveSummary NlpSolver::solve(const NlpProblem& problem, const WarmStart& start) {
  const NlpAlgorithm algorithm = options_.algorithm;
  if (algorithm == NlpAlgorithm::InteriorPoint) return impl_->solveIpopt(problem, start, options_);
  SolveSummary s = impl_->backend(algorithm).solve(problem, start, options_);
  if (algorithm != NlpAlgorithm::Sqp) verifyStationarity(problem, options_, s);
  // An iteration cap or a stall on a feasible point is a result (the best feasible iterate),
  // reported as such; anything else that is not usable is retried with Ipopt from the best point
  // found (its time counts too).
  const bool capped_feasible =
      (s.status == SolveStatus::MaxIterations || s.status == SolveStatus::Stalled) &&
      s.max_violation <= 10 * options_.constraint_tolerance;
  if (usable(s.status) || capped_feasible || !options_.sqp_retry) return s;
  NlpSolverOptions rest = options_;
  if (!withTimeLeft(rest, s.solve_ms)) {
    s.message += "; no Ipopt retry: max_cpu_time spent";
    return s;
  }
  const Eigen::VectorXd& from = s.max_violation <= 1e-6 ? s.x : start.x;
  SolveSummary ip = impl_->solveIpopt(problem, WarmStart{from, {}}, rest);
  ip.solve_ms += s.solve_ms;
  ip.message = s.message + "; then " + ip.message;
  ip.hessian = std::move(s.hessian);  // the SQP's matrix still describes the problem
  return ip;
}

}  // namespace vleader
