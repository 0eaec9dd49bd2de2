// The Ipopt backend (private): an Ipopt::TNLP over vleader::NlpProblem, and the Ipopt
// application, created once per backend and reused across solves (docs/dependencies.md: ~5 ms of
// fixed overhead otherwise).

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <string>

#include "nlp_backends.hpp"

namespace vleader {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// `exact`: the problem gives lagrangianHessian, and eval_h passes it on as the dense lower
// triangle (rows i, columns j ≤ i, row by row); otherwise Ipopt approximates it (no eval_h).
class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(const NlpProblem& p, const Eigen::VectorXd& x0, bool exact, std::chrono::steady_clock::time_point deadline)
      : p_(p), x0_(x0), exact_(exact), deadline_(deadline) {
    p_.bounds(xl_, xu_, gl_, gu_);
    best_ = x0;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.numVariables();
    m = p_.numConstraints();
    nnz_jac = static_cast<Index>(p_.jacobianStructure().size());
    nnz_h = exact_ ? n * (n + 1) / 2 : 0;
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
  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele, Index* irow, Index* jcol, Number* values) override {
    if (!exact_ || nele != n * (n + 1) / 2) return false;
    if (values == nullptr) {
      Index k = 0;
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          irow[k] = i;
          jcol[k] = j;
        }
      return true;
    }
    // A new x without f or g evaluated there first: evaluate, so the cache (and the best
    // feasible point) stays in step with the iterate.
    if (!update(n, x, new_x)) return false;
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    if (!p_.lagrangianHessian(x_, obj_factor, y, hessian_) || hessian_.rows() != n || hessian_.cols() != n)
      return false;
    Index k = 0;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j) values[k++] = hessian_(i, j);
    return hessian_.allFinite();
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number inf_pr, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    (void)inf_pr;
    // Ipopt's own max_cpu_time counts the process' CPU time, which on a busy machine runs
    // slower than the clock: options.max_cpu_time is also a wall-clock bound, as the SQP's.
    timed_out_ = std::chrono::steady_clock::now() > deadline_;
    return !timed_out_;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    best_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    final_obj_ = obj;
  }

  Eigen::VectorXd best_;
  double final_obj_ = 0.0;
  bool timed_out_ = false;  ///< stopped by the wall-clock bound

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
  const bool exact_;
  const std::chrono::steady_clock::time_point deadline_;
  Eigen::MatrixXd hessian_;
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

// MUMPS, Ipopt's linear solver, keeps global state (its load-balancing module) and aborts when
// two solves run in one process at once: every Ipopt application of the process takes this lock
// for its setup and each solve, so NlpSolvers in different threads stay safe (their Ipopt solves
// take turns; vleader's SQP and SLSQP run freely).
std::mutex& ipoptLock() {
  static std::mutex m;
  return m;
}

// Ipopt's options, in two modes chosen per solve (docs/performance.md, "Ipopt's options"):
// - exact: the problem gives lagrangianHessian (probed once per solve at x0 with σ = 1, λ = 0)
//   and options.exact_hessian allows it. Ipopt's Newton steps use the true curvature; where the
//   Lagrangian is not convex, its inertia correction (a multiple of the identity added to the
//   Hessian block until the KKT matrix has n positive and m negative eigenvalues) keeps the steps
//   descent directions, so nothing is convexified here.
// - limited-memory: an L-BFGS approximation from the first derivatives (20 pairs).
// Both: the adaptive barrier update (mu_strategy adaptive, which suits both modes on the
// Hock–Schittkowski set), print_level 0 and no banner (the library stays quiet; timing
// statistics are off by Ipopt's default). Warm starts push the initial point little off its
// bounds and start with a small barrier; Ipopt's own warm_start_init_point stays off, since it
// needs the multipliers of a previous solve, which NlpSolver does not keep.
class IpoptBackend final : public NlpBackend {
 public:
  IpoptBackend() {
    const std::lock_guard<std::mutex> lock(ipoptLock());
    app_ = IpoptApplicationFactory();
    auto o = app_->Options();
    o->SetIntegerValue("print_level", 0);  // the library stays quiet
    o->SetStringValue("sb", "yes");        // no banner
    o->SetIntegerValue("limited_memory_max_history", 20);
    o->SetStringValue("mu_strategy", "adaptive");
    // MUMPS' default workspace (mumps_mem_percent 1000 %) is allocated and freed at every
    // factorisation; for our small sparse systems it dominated the solve time.
    o->SetIntegerValue("mumps_mem_percent", 5);
    app_->Initialize();
  }
  ~IpoptBackend() override {
    const std::lock_guard<std::mutex> lock(ipoptLock());
    app_ = Ipopt::SmartPtr<Ipopt::IpoptApplication>();
  }
  IpoptBackend(const IpoptBackend&) = delete;
  IpoptBackend& operator=(const IpoptBackend&) = delete;

  SolveSummary solve(const NlpProblem& problem, const WarmStart& start, const NlpSolverOptions& options) override {
    const std::lock_guard<std::mutex> lock(ipoptLock());
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::VectorXd& x0 = start.x;
    const bool exact = options.exact_hessian && hasHessian(problem, x0);
    applyOptions(options, exact);
    const auto deadline =
        t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                 std::chrono::duration<double>(std::min(options.max_cpu_time, 1e9)));
    Ipopt::SmartPtr<TnlpAdapter> tnlp = new TnlpAdapter(problem, x0, exact, deadline);
    const Ipopt::ApplicationReturnStatus rs = app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    SolveSummary s;
    s.status = rs == Ipopt::User_Requested_Stop && tnlp->timed_out_ ? SolveStatus::MaxTime : mapStatus(rs);
    s.x = tnlp->best_;
    if (s.x.size() != x0.size()) s.x = x0;
    // Not converged, or converged to a worse or infeasible point: the best feasible iterate wins.
    s.x = tnlp->best.choose(problem, s.x);
    if (IsValid(app_->Statistics())) s.iterations = app_->Statistics()->IterationCount();
    NlpEvaluation e;
    problem.evaluate(s.x, false, e);
    s.cost = e.f;
    s.max_violation = maxViolation(problem, s.x);
    s.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    s.message = std::string(exact ? "ipopt (exact Hessian): " : "ipopt: ") + toString(s.status) + " after " +
                std::to_string(s.iterations) + " iterations, max violation " + std::to_string(s.max_violation);
    s.stopped_by = "ipopt";
    return s;
  }

 private:
  // The probe: does the problem give second derivatives (an n × n matrix at x0)?
  static bool hasHessian(const NlpProblem& problem, const Eigen::VectorXd& x0) {
    const int n = problem.numVariables();
    Eigen::MatrixXd h;
    if (!problem.lagrangianHessian(x0, 1.0, Eigen::VectorXd::Zero(problem.numConstraints()), h)) return false;
    return h.rows() == n && h.cols() == n;
  }

  void applyOptions(const NlpSolverOptions& options, bool exact) {
    auto o = app_->Options();
    o->SetStringValue("hessian_approximation", exact ? "exact" : "limited-memory");
    o->SetIntegerValue("max_iter", options.max_iterations);
    o->SetNumericValue("tol", options.tolerance);
    // `acceptable` is a KKT level (Ipopt's scaled NLP error), never mere stagnation.
    o->SetNumericValue("acceptable_tol", options.acceptable_tolerance);
    o->SetIntegerValue("acceptable_iter", 5);
    o->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
    o->SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
    o->SetNumericValue("max_cpu_time", options.max_cpu_time);
    o->SetNumericValue("bound_relax_factor", options.bound_relax);
    // With an exact Hessian the derivative test checks the second derivatives too.
    o->SetStringValue("derivative_test",
                      !options.check_derivatives ? "none" : (exact ? "second-order" : "first-order"));
    // A warm start is near the optimum: little push off the bounds, a small initial barrier.
    const bool warm = options.warm_start;
    o->SetNumericValue("bound_push", warm ? 1e-6 : 1e-2);
    o->SetNumericValue("bound_frac", warm ? 1e-6 : 1e-2);
    o->SetNumericValue("mu_init", warm ? 1e-3 : 1e-1);
  }

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace

std::unique_ptr<NlpBackend> makeIpoptBackend() { return std::make_unique<IpoptBackend>(); }

}  // namespace vleader
