// The Ipopt adapter (private): an Ipopt::TNLP over vleader::NlpProblem.

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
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
  Eigen::VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  NlpEvaluation e;
  p.evaluate(x, false, e);
  double v = 0.0;
  for (int i = 0; i < x.size(); ++i) v = std::max({v, xl[i] - x[i], x[i] - xu[i]});
  for (int i = 0; i < e.g.size(); ++i) v = std::max({v, gl[i] - e.g[i], e.g[i] - gu[i]});
  if (!std::isfinite(e.f) || !e.g.allFinite()) v = INFINITY;
  return v;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(const NlpProblem& p, const Eigen::VectorXd& x0) : p_(p), x0_(x0) {
    p_.bounds(xl_, xu_, gl_, gu_);
    best_ = x0;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.numVariables();
    m = p_.numConstraints();
    nnz_jac = static_cast<Index>(p_.jacobianStructure().size());
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = xl_[i];
      xu[i] = xu_[i];
    }
    for (Index i = 0; i < m; ++i) {
      gl[i] = gl_[i];
      gu[i] = gu_[i];
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    // Start strictly inside the bounds (Ipopt pushes otherwise, and we control how).
    for (Index i = 0; i < n; ++i) x[i] = std::clamp(x0_[i], xl_[i], xu_[i]);
    return init_x;
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    if (!update(n, x, new_x)) return false;
    f = eval_.f;
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
    if (!update(n, x, new_x)) return false;
    for (Index i = 0; i < n; ++i) g[i] = eval_.grad[i];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!update(n, x, new_x)) return false;
    for (Index i = 0; i < m; ++i) g[i] = eval_.g[i];
    return eval_.g.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele, Index* irow, Index* jcol,
                  Number* values) override {
    if (values == nullptr) {
      const auto& s = p_.jacobianStructure();
      for (Index k = 0; k < nele; ++k) {
        irow[k] = s[k].first;
        jcol[k] = s[k].second;
      }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    for (Index k = 0; k < nele; ++k) values[k] = eval_.jac_values[k];
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return false;  // limited-memory Hessian
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number inf_pr, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    (void)inf_pr;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    best_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    final_obj_ = obj;
  }

  Eigen::VectorXd best_;
  double final_obj_ = 0.0;

 private:
  bool update(Index n, const Number* x, bool new_x) {
    if (new_x || !have_) {
      x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      p_.evaluate(x_, true, eval_);
      have_ = true;
      best.offer(x_, eval_, xl_, xu_, gl_, gu_);
    }
    return std::isfinite(eval_.f);
  }

 public:
  BestFeasible best;

 private:
  const NlpProblem& p_;
  Eigen::VectorXd x0_, xl_, xu_, gl_, gu_, x_;
  NlpEvaluation eval_;
  bool have_ = false;
};

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::Success;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::AcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::MaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::MaxTime;
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Diverging_Iterates:
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::NumericalFailure;
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return SolveStatus::InvalidProblem;
    default:
      return SolveStatus::Other;
  }
}

}  // namespace

struct NlpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

NlpSolver::NlpSolver(NlpSolverOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  auto o = impl_->app->Options();
  o->SetIntegerValue("print_level", 0);  // the library stays quiet
  o->SetStringValue("sb", "yes");  // no banner
  o->SetStringValue("hessian_approximation", "limited-memory");
  o->SetIntegerValue("limited_memory_max_history", 20);
  o->SetStringValue("mu_strategy", "adaptive");
  // MUMPS' default workspace (mumps_mem_percent 1000 %) is allocated and freed at every
  // factorisation; for our small sparse systems it dominated the solve time.
  o->SetIntegerValue("mumps_mem_percent", 5);
  impl_->app->Initialize();
  setOptions(options);
}

NlpSolver::~NlpSolver() = default;

void NlpSolver::setOptions(const NlpSolverOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw std::invalid_argument("NlpSolverOptions: " + err);
  options_ = options;
  auto o = impl_->app->Options();
  o->SetIntegerValue("max_iter", options.max_iterations);
  o->SetNumericValue("tol", options.tolerance);
  // `acceptable` is a KKT level (Ipopt's scaled NLP error), never mere stagnation.
  o->SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  o->SetIntegerValue("acceptable_iter", 5);
  o->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  o->SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  o->SetNumericValue("max_cpu_time", options.max_cpu_time);
  o->SetNumericValue("bound_relax_factor", options.bound_relax);
  o->SetStringValue("derivative_test", options.check_derivatives ? "first-order" : "none");
  if (options.warm_start) {
    o->SetNumericValue("bound_push", 1e-6);
    o->SetNumericValue("bound_frac", 1e-6);
    o->SetNumericValue("mu_init", 1e-3);
  } else {
    o->SetNumericValue("bound_push", 1e-2);
    o->SetNumericValue("bound_frac", 1e-2);
    o->SetNumericValue("mu_init", 1e-1);
  }
}

namespace {

// SLSQP stops on small steps and Ipopt on its scaled error: a `usable` status from either is
// checked against an own multiplier estimate (kkt_estimate.hpp), and one far from stationarity
// becomes `stalled` (a feasible result, not a solution) or a numerical failure.
void verifyStationarity(const NlpProblem& problem, const NlpSolverOptions& options, SolveSummary& s) {
  if (!usable(s.status)) return;
  s.kkt = estimateKkt(problem, s.x, std::max(1e-6, 10 * options.constraint_tolerance));
  if (s.kkt.stationarity <= kStationarityLimit) return;
  s.status = s.max_violation <= 10 * options.constraint_tolerance ? SolveStatus::Stalled
                                                                    : SolveStatus::NumericalFailure;
  s.stopped_by = "not stationary (own KKT check)";
  s.message += "; own KKT check: stationarity " + std::to_string(s.kkt.stationarity) + ", so " + toString(s.status);
}

}  // namespace

SolveSummary NlpSolver::solve(const NlpProblem& problem, const Eigen::VectorXd& x0) {
  const NlpAlgorithm algorithm = options_.algorithm;
  last_hessian_.resize(0, 0);
  if (algorithm == NlpAlgorithm::InteriorPoint) return solveInteriorPoint(problem, x0);
  SolveSummary s;
  if (algorithm == NlpAlgorithm::Sqp) {
    Eigen::MatrixXd h = std::move(hessian_guess_);
    hessian_guess_.resize(0, 0);
    s = solveActiveSetSqp(problem, x0, options_, &h);
    last_hessian_ = std::move(h);
  } else {
    s = solveSlsqp(problem, x0, options_);
    verifyStationarity(problem, options_, s);
  }
  // An iteration cap or a stall on a feasible point is a result (the best feasible iterate),
  // reported as such; anything else that is not usable is retried with Ipopt from the best point
  // found (its time counts too).
  const bool capped_feasible =
      (s.status == SolveStatus::MaxIterations || s.status == SolveStatus::Stalled) &&
      s.max_violation <= 10 * options_.constraint_tolerance;
  if (usable(s.status) || capped_feasible || !options_.sqp_retry) return s;
  SolveSummary ip = solveInteriorPoint(problem, s.max_violation <= 1e-6 ? s.x : x0);
  ip.solve_ms += s.solve_ms;
  ip.message = s.message + "; then " + ip.message;
  return ip;
}

SolveSummary NlpSolver::solveInteriorPoint(const NlpProblem& problem, const Eigen::VectorXd& x0) {
  const auto t0 = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<TnlpAdapter> tnlp = new TnlpAdapter(problem, x0);
  const Ipopt::ApplicationReturnStatus rs =
      impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  SolveSummary s;
  s.status = mapStatus(rs);
  s.x = tnlp->best_;
  if (s.x.size() != x0.size()) s.x = x0;
  // Not converged, or converged to a worse or infeasible point: the best feasible iterate wins.
  s.x = tnlp->best.choose(problem, s.x);
  if (IsValid(impl_->app->Statistics())) s.iterations = impl_->app->Statistics()->IterationCount();
  NlpEvaluation e;
  problem.evaluate(s.x, false, e);
  s.cost = e.f;
  s.max_violation = maxViolation(problem, s.x);
  s.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.message = std::string("ipopt: ") + toString(s.status) + " after " + std::to_string(s.iterations) +
              " iterations, max violation " + std::to_string(s.max_violation);
  s.stopped_by = "ipopt";
  verifyStationarity(problem, options_, s);
  return s;
}

}  // namespace vleader
