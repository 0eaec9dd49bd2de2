// The active-set SQP backend (private): a line-search SQP in the manner of Powell (1978) and
// Han: each iteration solves the QP of a damped-BFGS model of the Lagrangian and the linearised
// constraints with the Goldfarb–Idnani dual method (dense_qp.hpp), then backtracks on the L1
// merit function with Powell's per-constraint penalty weights (floored). Three things set it apart
// from SLSQP for our MPC problems: the quasi-Newton matrix can be handed in and taken out (the
// receding horizon shifts it to the next step instead of relearning the curvature from the
// identity), variables fixed by their bounds (Δt of the fixed elements) leave the QP, and terms of
// the objective in one variable each (the rotation penalty's funnel) are modelled apart from the
// secant matrix (model()).
//
// Stopping test: the scaled KKT conditions at the current iterate with the QP's multipliers
// (y for the rows, z for the bounds). The QP's own optimality gives ∇f − Jᵀy − z = B d, so the
// stationarity residual is the size of the quasi-Newton step measured by B — small only at a
// stationary point, whatever B's scale (a test on the predicted decrease |∇fᵀd| passed at
// non-stationary points when B was large). Measures (docs/performance.md):
//   stationarity    |∇f − Jᵀy − z|∞ / max(1, |∇f|∞, |Jᵀy + z|∞)   (relative: a difference of terms)
//   complementarity max_i |y_i| · slack_i / max(1, |f|)            (objective units)
//   feasibility     max violation of rows and bounds (absolute)
// `success`: all three at `tolerance` (feasibility at `constraint_tolerance`); `acceptable`: all
// three at `acceptable_tolerance` when progress has stalled (a plateau of the best feasible
// objective while the merit's decrease does not accelerate, or a line search that cannot improve
// the merit).

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "dense_qp.hpp"
#include "nlp_backends.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {

constexpr double kArmijo = 1e-4;
constexpr int kMaxBacktracks = 10;
constexpr int kStallIterations = 3;  // the merit unchanged this often: progress has stalled
constexpr size_t kAcceptableWindow = 5;
constexpr double kAcceptableChange = 1e-4;  // relative
// A merit decrease this many times the previous one is acceleration, not a plateau: a quasi-Newton
// matrix learning a nearly flat direction lengthens its steps geometrically (HS57: a least-squares
// fit flat in one parameter, decreases growing fivefold per iteration from 1e-11 until the fit
// converged; the plateau rule had stopped it at f 0.0306 instead of 0.0285).
constexpr double kAcceleration = 2.0;
constexpr double kPenaltyFloor = 0.1;
// The line search starts at most this far, relative to 1 + |x|∞ (SNOPT's "major step limit" 2):
// a quasi-Newton step from a poorly learnt matrix on a problem unbounded off its constraints
// (HS56: f = −x1x2x3) otherwise ran to 1e33 in six iterations, each accepted by the L1 merit.
constexpr double kStepLimit = 2.0;
// The quasi-Newton matrix restarts from the (scaled) identity this often. Single shooting makes
// the curvature change a lot along the path (a maneuver's α crossing the rotation penalty's
// funnel, obstacles coming into the detection distance); without restarts the corridor plan crawled
// for 180 iterations on curvature learnt early (|d| ~ 1e-3), with a restart every 20 iterations
// it converged in 76. With the KKT stopping test (which the plateau no longer passes) a period of
// 40 reached lower costs in fewer iterations than 10, 20 or none on the shipped scenarios.
constexpr int kRestartPeriod = 40;
constexpr double kRestartStep = 0.5;  // [variable units: rad, m/s, rad/s, s]
// Up to this magnitude a variable is measured in the problem's own units (those kRestartStep was
// set in); beyond it, in units of |x| / kUnitRange (restart()).
constexpr double kUnitRange = 10.0;
// A cold start not at a KKT point moves this far inside its bounds (moveStartInside()).
constexpr double kBoundPush = 1e-2;
// The elastic QP's price per unit of σ rises kElasticRaise-fold (up to kElasticRaiseMax times its
// base) after each step that leaves the linearised violation as it is (σ ≥ kElasticStuck: less
// than a millionth of it removed), for the rest of the solve, as SNOPT raises its elastic weight.
// Meeting rows far from their bounds can cost the QP more than the base price: HS109 from its start
// (rows 4e4 off) took σ = 1 − 1e-13 at every step and never moved; it now converges in 34
// iterations. Raising the price three times within one iteration instead (×100 each) had turned a
// maneuver-search plan from an infeasible arc guess unusable.
constexpr double kElasticStuck = 1.0 - 1e-6;
constexpr double kElasticRaise = 10.0;
constexpr double kElasticRaiseMax = 1e6;
constexpr double kProbe = 1e-2;  // retakeFirstStep(): the curvature probe's share of the first step

double maxOf(const Eigen::VectorXd& v) { return v.size() > 0 ? v.maxCoeff() : 0.0; }
double rowViolation(double g, double gl, double gu) { return std::max({0.0, gl - g, g - gu}); }
bool finiteBound(double b) { return std::abs(b) < kBoundInfinity; }

}  // namespace

/// One solve: the state of the iteration and its steps, each a short function.
class ActiveSetSqp {
 public:
  ActiveSetSqp(const NlpProblem& problem, const NlpSolverOptions& options, Eigen::MatrixXd* hessian)
      : p_(problem), o_(options), hessian_(hessian) {}
  SolveSummary solve(const Eigen::VectorXd& x0);

 private:
  struct Iterate {
    Eigen::VectorXd x, gf, viol;  // gf: gradient over the free variables; viol: per row
    Eigen::VectorXd sg, sh;       // the separable terms' gradient and convex curvature (free)
    Eigen::MatrixXd J;            // Jacobian over the free columns
    NlpEvaluation e;
  };
  void setUp(const Eigen::VectorXd& x0);
  void evaluate(Iterate& it, bool derivatives);
  void restart();
  bool moveStartInside();
  void model(Eigen::MatrixXd& H) const;
  void raiseDiagonal();
  bool solveSubproblem(DenseQpResult& r, double& sigma);
  KktResidual kkt(const DenseQpResult& r) const;
  bool kktMet(const KktResidual& k, double tol) const {
    return k.stationarity <= tol && k.complementarity <= tol && k.feasibility <= o_.constraint_tolerance;
  }
  void updatePenalties(const DenseQpResult& r);
  bool lineSearch(const Eigen::VectorXd& d, double sigma);
  void keepMetRows();
  bool secondOrderCorrection(const Eigen::VectorXd& d, double phi0, double D);
  void setTrial(const Eigen::VectorXd& d_free, bool derivatives);
  void updateHessian(const Eigen::VectorXd& step, const Eigen::VectorXd& y);
  Eigen::VectorXd moved() const;
  Eigen::VectorXd lagrangianChange(const Eigen::VectorXd& y) const;
  void keepStart(const DenseQpResult& r);
  bool retakeFirstStep();
  void recordDecrease(double phi0, double phit);
  bool plateau(bool merit_small);
  bool keepsRows(const Iterate& it) const;
  SolveSummary finish(SolveStatus status, const char* stopped_by, int iterations);

  const NlpProblem& p_;
  const NlpSolverOptions& o_;
  Eigen::MatrixXd* hessian_;
  std::chrono::steady_clock::time_point t0_;
  int n_ = 0, m_ = 0, evaluations_ = 0;
  Eigen::VectorXd xl_, xu_, gl_, gu_;
  std::vector<int> free_, column_;
  // Per entry of the problem's Jacobian structure: its index in the free columns' m × nf matrix
  // (column-major), −1 for a fixed variable's column.
  std::vector<Eigen::Index> jac_offset_;
  std::vector<char> kept_;  // feasible-iterate mode: rows met once, kept met
  // Damped-BFGS model of the Lagrangian's Hessian over the free variables, less the separable
  // terms' curvature (model() adds it back at the current iterate).
  Eigen::MatrixXd B_;
  bool separable_ = false;   // the problem has separable terms (NlpProblem::separableTerms)
  bool structured_ = false;   // ... modelled apart from B_ (a cold start: model())
  Eigen::VectorXd sep_curv_;  // their curvature: exact at a restart, then each one's own secant
  int since_restart_ = 0;
  bool cold_ = false;  // no matrix handed in: the first is a restart
  // A cold start and its first QP step, until the first step has been verified (retakeFirstStep).
  Iterate start_;
  std::vector<char> start_kept_;
  Eigen::VectorXd first_d_, first_y_;
  bool verified_ = false;
  Eigen::VectorXd mu_;  // penalty weights of the L1 merit function
  Iterate cur_, trial_;
  DenseQp qp_;
  std::vector<char> real_lower_, real_upper_;  // the QP's variable bound is the problem's
  BestFeasible best_;
  std::vector<double> best_history_;  // best feasible objective after each iteration
  int stalled_ = 0;
  double last_decrease_ = INFINITY;  // of the merit, in the last accepted step
  bool accelerating_ = false;        // that decrease was kAcceleration times the one before
  KktResidual last_kkt_;
  double elastic_raise_ = 1.0;  // the elastic QP's price, in units of its base (solveSubproblem)
  bool trial_derivatives_ = false;  // trial_ was evaluated with derivatives
};

void ActiveSetSqp::evaluate(Iterate& it, bool derivatives) {
  p_.evaluate(it.x, derivatives, it.e);
  ++evaluations_;
  it.viol.resize(m_);
  for (int i = 0; i < m_; ++i) it.viol[i] = rowViolation(it.e.g[i], gl_[i], gu_[i]);
  best_.offer(it.x, it.e, xl_, xu_, gl_, gu_);
  if (!derivatives) return;
  const int nf = static_cast<int>(free_.size());
  it.gf.resize(nf);
  for (int k = 0; k < nf; ++k) it.gf[k] = it.e.grad[free_[k]];
  // Entries outside the structure are zero in every evaluation: a buffer of the right size (the
  // iterates swap theirs) needs only its structure's entries cleared, not all m × n (~180 kB on the
  // corridor, a tenth of an evaluation's time). Each entry's place in J is jac_offset_'s.
  if (it.J.rows() == m_ && it.J.cols() == nf) {
    double* J = it.J.data();
    for (const Eigen::Index o : jac_offset_)
      if (o >= 0) J[o] = 0.0;
  } else {
    it.J.setZero(m_, nf);
  }
  double* J = it.J.data();
  for (size_t k = 0; k < jac_offset_.size(); ++k)
    if (jac_offset_[k] >= 0) J[jac_offset_[k]] += it.e.jac_values[k];
  it.sg.setZero(nf);
  it.sh.setZero(nf);
  Eigen::VectorXd g, h;
  if (!separable_ || !p_.separableTerms(it.x, g, h) || g.size() != n_ || h.size() != n_) return;
  for (int k = 0; k < nf; ++k) {
    it.sg[k] = g[free_[k]];
    it.sh[k] = std::max(0.0, h[free_[k]]);
  }
}

// Restarts scale the identity so that the first step's steepest-descent part is at most
// kRestartStep long: the last pair's yᵀy/sᵀy measures the stiffest direction and made restart
// steps so short that progress stalled on a plateau (corridor: 32.9 instead of 26.8).
// The identity is that of the variables scaled by their typical size D = max(1, |x| / kUnitRange)
// (Dennis & Schnabel 7.1: B = σ D⁻², the rule above applied to x / D), so a variable of magnitude
// 1e8 moves by a fraction of itself rather than by 0.5: HS54's variables span 1e-3 to 1e8, and
// with one scale for all its 4e6 and 5e7 ones never moved. The unit range keeps the problem's
// own units where they are the natural ones: with D = max(1, |x|) the corridor's durations and
// angles (up to 2 s, π rad) took longer first steps and the plan ended with three maneuvers at
// cost 1542 instead of 26.9.
void ActiveSetSqp::restart() {
  const int nf = static_cast<int>(free_.size());
  Eigen::VectorXd size(nf);
  double sigma = 0.0;
  for (int k = 0; k < nf; ++k) {
    size[k] = std::max(1.0, std::abs(cur_.x[free_[k]]) / kUnitRange);
    sigma = std::max(sigma, std::abs(cur_.gf[k]) * size[k]);
  }
  sigma = std::max(1e-6, sigma / kRestartStep);
  B_ = (sigma * size.cwiseAbs2().cwiseInverse()).asDiagonal();
  sep_curv_ = cur_.sh;
  if (!structured_) raiseDiagonal();
  since_restart_ = 0;
}

// The QP's Hessian. On a cold start with separable terms (NlpProblem::separableTerms) it is the
// structured model of Dennis, Gay and Welsch (1981): B_ learns only the rest of the Lagrangian
// (lagrangianChange() takes the separable gradient's change out of each secant pair), and the
// separable terms add their own diagonal, exact at a restart and then each variable's own
// secant (updateHessian()). Why: the rotation penalty's funnel at α = 0 has curvature w·b² ~ 10⁸
// that vanishes a few mrad away. A BFGS matrix that learnt it from one pair kept it, and its
// couplings to the other variables, after α had moved on: on the corridor α oscillated at
// ±1e-5 about the funnel's bottom for ~70 iterations (stationarity ~1), and the plan took 241
// iterations; structured, 113 (docs/performance.md). A warm start keeps the handed-in matrix
// whole (it was learnt with the terms in), its diagonal raised to their curvature
// (raiseDiagonal()), so a receding horizon's maneuvers keep the stiffness they were planned with.
void ActiveSetSqp::model(Eigen::MatrixXd& H) const {
  H = B_;  // into H's storage (the QP's matrix: no allocation an iteration)
  if (structured_) H.diagonal() += sep_curv_;
}

// Each diagonal entry the larger of B's and the separable terms' curvature: a positive
// semidefinite change, so a learnt matrix stays positive definite (a scaled identity alone
// does not know the funnel and threw α out of it).
void ActiveSetSqp::raiseDiagonal() {
  if (!separable_) return;
  for (int k = 0; k < B_.rows(); ++k) B_(k, k) = std::max(B_(k, k), cur_.sh[k]);
}

void ActiveSetSqp::setUp(const Eigen::VectorXd& x0) {
  t0_ = std::chrono::steady_clock::now();
  n_ = p_.numVariables();
  m_ = p_.numConstraints();
  p_.bounds(xl_, xu_, gl_, gu_);
  column_.assign(n_, -1);
  for (int i = 0; i < n_; ++i)
    if (xu_[i] - xl_[i] > 0.0) {
      column_[i] = static_cast<int>(free_.size());
      free_.push_back(i);
    }
  const int nf = static_cast<int>(free_.size());
  jac_offset_.clear();
  for (const auto& [row, col] : p_.jacobianStructure())
    jac_offset_.push_back(column_[col] >= 0 ? row + static_cast<Eigen::Index>(m_) * column_[col] : -1);
  best_.tolerance = std::max(o_.constraint_tolerance, 1e-6);
  Eigen::VectorXd g, h;
  separable_ = p_.separableTerms(x0, g, h);
  cur_.x = x0.cwiseMax(xl_).cwiseMin(xu_);
  evaluate(cur_, true);
  mu_.setZero(m_);
  kept_.assign(m_, 0);
  keepMetRows();
  // A handed-in matrix has learnt the problem already; without one the first is a restart (an
  // unscaled identity took the office plan to a worse local minimum).
  cold_ = !(hessian_ && hessian_->rows() == n_ && hessian_->cols() == n_);
  structured_ = separable_ && cold_;
  if (!cold_) {
    B_.resize(nf, nf);
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) B_(a, b) = (*hessian_)(free_[a], free_[b]);
    sep_curv_ = cur_.sh;
    raiseDiagonal();
  } else {
    restart();
    if (moveStartInside()) {
      kept_.assign(m_, 0);
      keepMetRows();
      restart();
    }
  }
}

// A cold start on a bound where every function is flat in that variable (its gradient and Jacobian
// column exactly 0) stays there: the QP's step in it is 0 and so are the quasi-Newton pairs', even
// where the bound is a saddle's (HS33 from x2 = 0: f = −4 at (0, 0, 2), whose descent along the
// sphere needs x2 > 0, instead of −4.586 at (0, √2, √2)). Unless the start is a KKT point already,
// such variables move inside by the distance of Ipopt's bound_push and bound_frac (Wächter &
// Biegler 2006, 3.6). Only those: moving every variable off its bounds changed the leader's plans
// (the sharp-corner plan of the maneuver-search tests failed its checks). A warm start stays as it
// is: its active bounds are what the previous solve found.
bool ActiveSetSqp::moveStartInside() {
  Eigen::VectorXd x = cur_.x;
  for (size_t k = 0; k < free_.size(); ++k) {
    const int i = free_[k];
    if (cur_.gf[k] != 0.0 || !cur_.J.col(k).isZero(0.0)) continue;
    const double frac = kBoundPush * (xu_[i] - xl_[i]);
    if (x[i] == xl_[i]) x[i] += std::min(kBoundPush * std::max(1.0, std::abs(xl_[i])), frac);
    if (x[i] == xu_[i]) x[i] -= std::min(kBoundPush * std::max(1.0, std::abs(xu_[i])), frac);
  }
  if (x == cur_.x) return false;
  DenseQpResult r;
  double sigma = 0.0;
  if (solveSubproblem(r, sigma) && sigma == 0.0 && kktMet(kkt(r), o_.tolerance)) return false;
  cur_.x = x;
  evaluate(cur_, true);
  return true;
}

// The QP at the current iterate; when its linearised rows have no solution, the elastic QP moves
// the rows' bounds towards their current values by σ ∈ [0, 1] (σ = 1 admits d = 0) at a high price
// per unit of σ. The price must not grow with the penalty weights: those follow the elastic
// multipliers, which follow the price (a feedback that blew the merit up to 1e30 on the office map).
bool ActiveSetSqp::solveSubproblem(DenseQpResult& r, double& sigma) {
  const int nf = static_cast<int>(free_.size());
  model(qp_.H);
  qp_.g = cur_.gf;
  // The QP borrows the Jacobian for its solve instead of copying it (m × n: 216 × 85 doubles,
  // ~150 kB, on the corridor).
  qp_.C.swap(cur_.J);
  qp_.c_l.resize(m_);
  qp_.c_u.resize(m_);
  for (int i = 0; i < m_; ++i) {
    qp_.c_l[i] = finiteBound(gl_[i]) ? gl_[i] - cur_.e.g[i] : -2 * kBoundInfinity;
    qp_.c_u[i] = finiteBound(gu_[i]) ? gu_[i] - cur_.e.g[i] : 2 * kBoundInfinity;
  }
  qp_.x_l.resize(nf);
  qp_.x_u.resize(nf);
  real_lower_.assign(nf, 1);
  real_upper_.assign(nf, 1);
  for (int k = 0; k < nf; ++k) {
    const int i = free_[k];
    qp_.x_l[k] = finiteBound(xl_[i]) ? xl_[i] - cur_.x[i] : -2 * kBoundInfinity;
    qp_.x_u[k] = finiteBound(xu_[i]) ? xu_[i] - cur_.x[i] : 2 * kBoundInfinity;
    const double cap = i < o_.max_step.size() ? o_.max_step[i] : 0.0;
    if (cap > 0.0 && -cap > qp_.x_l[k]) qp_.x_l[k] = -cap, real_lower_[k] = 0;
    if (cap > 0.0 && cap < qp_.x_u[k]) qp_.x_u[k] = cap, real_upper_[k] = 0;
  }
  // The bounds the last QP step ended on, where this iterate sits on them, are guessed active
  // again (DenseQp::bound_guess: the QP then factors only the other variables; on the corridor
  // 19 of 104 variables sit on a bound from the first iterations on).
  qp_.bound_guess.assign(nf, 0);
  if (r.z.size() == nf)
    for (int k = 0; k < nf; ++k) {
      if (r.z[k] > 0.0 && real_lower_[k] && qp_.x_l[k] == 0.0) qp_.bound_guess[k] = -1;
      if (r.z[k] < 0.0 && real_upper_[k] && qp_.x_u[k] == 0.0) qp_.bound_guess[k] = 1;
    }
  // Likewise the rows the last QP step ended on (DenseQp::row_guess: when the guess is right, as
  // it mostly is once the active set has settled, the QP is solved without one dual step per row).
  qp_.row_guess.assign(m_, 0);
  if (r.y.size() == m_)
    for (int i = 0; i < m_; ++i) qp_.row_guess[i] = r.y[i] > 0.0 ? -1 : (r.y[i] < 0.0 ? 1 : 0);
  sigma = 0.0;
  r = solveDenseQp(qp_);
  qp_.C.swap(cur_.J);
  if (r.status == DenseQpStatus::Optimal || r.status == DenseQpStatus::NotConvex) return true;
  const double price = elastic_raise_ * 1e3 * std::max(1.0, cur_.gf.lpNorm<Eigen::Infinity>());
  DenseQp el;
  el.H.setZero(nf + 1, nf + 1);
  el.H.topLeftCorner(nf, nf) = qp_.H;
  el.H(nf, nf) = 1.0;
  el.g.resize(nf + 1);
  el.g << cur_.gf, price;
  el.C.resize(m_, nf + 1);
  el.C.leftCols(nf) = cur_.J;
  for (int i = 0; i < m_; ++i)
    el.C(i, nf) = qp_.c_l[i] > 0.0 ? qp_.c_l[i] : (qp_.c_u[i] < 0.0 ? qp_.c_u[i] : 0.0);
  el.c_l = qp_.c_l;
  el.c_u = qp_.c_u;
  el.x_l.resize(nf + 1);
  el.x_u.resize(nf + 1);
  el.x_l << qp_.x_l, 0.0;
  el.x_u << qp_.x_u, 1.0;
  r = solveDenseQp(el);
  if (r.status != DenseQpStatus::Optimal || !r.x.allFinite()) return false;
  sigma = r.x[nf];
  if (sigma >= kElasticStuck) elastic_raise_ = std::min(kElasticRaiseMax, kElasticRaise * elastic_raise_);
  r.x.conservativeResize(nf);
  r.z.conservativeResize(nf);
  return true;
}

KktResidual ActiveSetSqp::kkt(const DenseQpResult& r) const {
  KktResidual k;
  k.feasibility = maxOf(cur_.viol);
  Eigen::VectorXd z = r.z;  // only the problem's own bounds carry multipliers (not max_step's)
  for (int j = 0; j < z.size(); ++j)
    if ((z[j] > 0.0 && !real_lower_[j]) || (z[j] < 0.0 && !real_upper_[j])) z[j] = 0.0;
  const Eigen::VectorXd balance = cur_.J.transpose() * r.y + z;
  const double scale_d = std::max({1.0, cur_.gf.lpNorm<Eigen::Infinity>(), balance.lpNorm<Eigen::Infinity>()});
  k.stationarity = (cur_.gf - balance).lpNorm<Eigen::Infinity>() / scale_d;
  double comp = 0.0;
  for (int i = 0; i < m_; ++i) {
    const double g = cur_.e.g[i];
    if (r.y[i] > 0.0) comp = std::max(comp, r.y[i] * std::abs(g - gl_[i]));
    if (r.y[i] < 0.0) comp = std::max(comp, -r.y[i] * std::abs(gu_[i] - g));
  }
  for (int j = 0; j < z.size(); ++j) {
    const int i = free_[j];
    if (z[j] > 0.0) comp = std::max(comp, z[j] * std::abs(cur_.x[i] - xl_[i]));
    if (z[j] < 0.0) comp = std::max(comp, -z[j] * std::abs(xu_[i] - cur_.x[i]));
  }
  k.complementarity = comp / std::max(1.0, std::abs(cur_.e.f));
  return k;
}

// Powell's penalty weights (at least |y_i|, decreasing slowly), with a floor of a tenth of the
// largest: rows whose multiplier is 0 could otherwise be violated for free (a re-solve with new
// obstacle rows went from 0.2 m to 3.8 m of violation that way), while one weight for all rows
// made the line search ten times slower on the office map.
void ActiveSetSqp::updatePenalties(const DenseQpResult& r) {
  for (int i = 0; i < m_; ++i) mu_[i] = std::max(std::abs(r.y[i]), 0.5 * (mu_[i] + std::abs(r.y[i])));
  if (m_ > 0) mu_ = mu_.cwiseMax(kPenaltyFloor * mu_.maxCoeff());
}

// Feasible-iterate mode: an inequality row the current iterate meets is kept met from now on.
void ActiveSetSqp::keepMetRows() {
  if (!o_.feasible_iterates) return;
  for (int i = 0; i < m_; ++i)
    kept_[i] = kept_[i] || (gl_[i] < gu_[i] && cur_.viol[i] <= o_.constraint_tolerance);
}

bool ActiveSetSqp::keepsRows(const Iterate& it) const {
  for (int i = 0; i < m_; ++i)
    if (kept_[i] && it.viol[i] > o_.constraint_tolerance) return false;
  return true;
}

// Backtracking on the L1 merit φ = f + Σ μ_i viol_i with the Armijo condition; trial points are
// evaluated without derivatives. In feasible-iterate mode a trial point that leaves a kept row is
// rejected like one that does not decrease φ. On success trial_ holds the new iterate. The full
// step is evaluated with derivatives (it is usually accepted, and on the leader's problems an
// evaluation without them costs 75 % of one with them: the distance queries dominate both),
// backtracks without.
void ActiveSetSqp::setTrial(const Eigen::VectorXd& d_free, bool derivatives) {
  trial_.x = cur_.x;
  for (size_t k = 0; k < free_.size(); ++k) trial_.x[free_[k]] += d_free[k];
  trial_.x = trial_.x.cwiseMax(xl_).cwiseMin(xu_);
  trial_derivatives_ = derivatives;
  evaluate(trial_, derivatives);
}

bool ActiveSetSqp::lineSearch(const Eigen::VectorXd& d, double sigma) {
  const double phi0 = cur_.e.f + mu_.dot(cur_.viol);
  double D = cur_.gf.dot(d) - (1.0 - sigma) * mu_.dot(cur_.viol);
  D = std::min(D, -1e-14 * std::max(1.0, std::abs(phi0)));
  double xmax = 0.0;
  for (int i : free_) xmax = std::max(xmax, std::abs(cur_.x[i]));
  const double dmax = d.lpNorm<Eigen::Infinity>();
  double step = dmax > kStepLimit * (1.0 + xmax) ? kStepLimit * (1.0 + xmax) / dmax : 1.0;
  const bool full = step == 1.0;
  for (int ls = 0; ls <= kMaxBacktracks; ++ls) {
    // Every step length's trial is evaluated with derivatives: four in five are accepted (the
    // corridor's plan: 95 of 120 full steps, 25 of 31 backtracks), and an accepted trial without
    // them had to be evaluated again in full (one evaluation with derivatives ~1.3× one without).
    setTrial(step * d, true);
    const double phit = trial_.e.f + mu_.dot(trial_.viol);
    const bool finite = std::isfinite(phit) && trial_.e.g.allFinite();
    if (finite && phit <= phi0 + kArmijo * step * D && keepsRows(trial_)) {
      recordDecrease(phi0, phit);
      return true;
    }
    if (ls == 0 && full && sigma == 0.0 && secondOrderCorrection(d, phi0, D)) return true;
    // Minimiser of the quadratic through φ(0), φ'(0) and φ(α), kept in [0.1α, 0.5α].
    double next = 0.5 * step;
    if (finite) {
      const double den = 2.0 * (phit - phi0 - D * step);
      if (den > 0.0) next = -D * step * step / den;
    }
    step = std::clamp(next, 0.1 * step, 0.5 * step);
  }
  return false;
}

// The full step was rejected: the rows it put on their bounds may have been missed only through
// their curvature (the Maratos effect: a step towards the optimum along a curved constraint
// raises the merit). A second-order correction (Nocedal & Wright 18.3) adds the least-norm dc
// with J_A dc = −(g_A(x + d) − bound_A) over those rows and tries x + d + dc once, with the full
// step's decrease test. trial_ holds x + d on entry, the corrected point on success.
bool ActiveSetSqp::secondOrderCorrection(const Eigen::VectorXd& d, double phi0, double D) {
  std::vector<int> rows;
  std::vector<double> residual;
  const Eigen::VectorXd lin = cur_.e.g + cur_.J * d;
  for (int i = 0; i < m_; ++i) {
    const double tol = 1e-8 * std::max(1.0, std::abs(lin[i]));
    const bool at_lo = finiteBound(gl_[i]) && std::abs(lin[i] - gl_[i]) <= tol;
    const bool at_hi = finiteBound(gu_[i]) && std::abs(lin[i] - gu_[i]) <= tol;
    if (!at_lo && !at_hi) continue;
    rows.push_back(i);
    residual.push_back(trial_.e.g[i] - (at_lo ? gl_[i] : gu_[i]));
  }
  if (rows.empty()) return false;
  Eigen::MatrixXd JA(rows.size(), cur_.J.cols());
  Eigen::VectorXd rA(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    JA.row(k) = cur_.J.row(rows[k]);
    rA[k] = residual[k];
  }
  const Eigen::VectorXd dc = -JA.completeOrthogonalDecomposition().solve(rA);
  if (!dc.allFinite()) return false;
  // The merit at x + d + dc, predicted from x + d's own value and derivatives (to O(|dc|²); dc is
  // O(|d|²) where the correction is what it is for): a correction predicted to fail the decrease
  // test is not evaluated. On the plans and flights of the thesis courses, the corridor and
  // office_door that skips 549 of 882 corrections; 6 of them would have passed (their line
  // searches backtrack instead).
  if (trial_derivatives_) {
    const Eigen::VectorXd g = trial_.e.g + trial_.J * dc;
    double phi = trial_.e.f + trial_.gf.dot(dc);
    for (int i = 0; i < m_; ++i) phi += mu_[i] * rowViolation(g[i], gl_[i], gu_[i]);
    if (!(phi <= phi0 + kArmijo * D)) return false;
  }
  setTrial(d + dc, false);  // derivatives only once accepted (solve()): most corrections are not
  const double phit = trial_.e.f + mu_.dot(trial_.viol);
  if (!(std::isfinite(phit) && trial_.e.g.allFinite() && phit <= phi0 + kArmijo * D && keepsRows(trial_)))
    return false;
  recordDecrease(phi0, phit);
  return true;
}

// The stall count: a merit change below the tolerance counts, a larger one starts it again, and an
// accelerating decrease leaves it as it is (it is progress, however small yet).
void ActiveSetSqp::recordDecrease(double phi0, double phit) {
  const double decrease = phi0 - phit;
  accelerating_ = decrease > kAcceleration * last_decrease_;
  last_decrease_ = decrease;
  if (std::abs(phit - phi0) > o_.tolerance * std::max(1.0, std::abs(phi0))) {
    stalled_ = 0;
  } else if (!accelerating_) {
    ++stalled_;
  }
}

// Damped BFGS update of the Lagrangian's Hessian (Powell 1978) with the QP's multipliers y;
// trial_ holds the accepted point with its derivatives. Structured: the separable terms'
// curvature becomes each variable's secant Δg_k / s_k (≥ 0: beyond the funnel their curvature is
// concave or 0), and B_ the rest's.
void ActiveSetSqp::updateHessian(const Eigen::VectorXd& step, const Eigen::VectorXd& y) {
  if (structured_)
    for (int k = 0; k < step.size(); ++k)
      if (step[k] != 0.0) sep_curv_[k] = std::max(0.0, (trial_.sg[k] - cur_.sg[k]) / step[k]);
  Eigen::VectorXd yv = lagrangianChange(y);
  double sy = step.dot(yv);
  const Eigen::VectorXd Bs = B_ * step;
  const double sBs = step.dot(Bs);
  if (sy < 0.2 * sBs) {
    const double theta = 0.8 * sBs / (sBs - sy);
    yv = theta * yv + (1.0 - theta) * Bs;
    sy = step.dot(yv);
  }
  if (sBs > 0.0 && sy > 0.0) {
    // B + yyᵀ/sᵀy − (Bs)(Bs)ᵀ/sᵀBs in one pass over B, each entry's arithmetic that of the two
    // outer products' (a product, then the quotient, then the sum): Eigen evaluated each quotient
    // of an outer product into a temporary matrix first, three passes over n² entries.
    const int nf = static_cast<int>(step.size());
    for (int j = 0; j < nf; ++j) {
      const double yj = yv[j], bj = Bs[j];
      double* col = B_.col(j).data();
      for (int i = 0; i < nf; ++i) col[i] = (col[i] + yv[i] * yj / sy) - Bs[i] * bj / sBs;
    }
  }
}

// From cur_ to trial_ over the free variables: the step taken (a correction or the bounds change
// the QP's), and the change of the Lagrangian's gradient with the multipliers y.
Eigen::VectorXd ActiveSetSqp::moved() const {
  Eigen::VectorXd s(free_.size());
  for (size_t k = 0; k < free_.size(); ++k) s[k] = trial_.x[free_[k]] - cur_.x[free_[k]];
  return s;
}

Eigen::VectorXd ActiveSetSqp::lagrangianChange(const Eigen::VectorXd& y) const {
  if (!structured_) return (trial_.gf - trial_.J.transpose() * y) - (cur_.gf - cur_.J.transpose() * y);
  return (trial_.gf - trial_.sg - trial_.J.transpose() * y) - (cur_.gf - cur_.sg - cur_.J.transpose() * y);
}

void ActiveSetSqp::keepStart(const DenseQpResult& r) {
  start_ = cur_;
  start_kept_ = kept_;
  first_d_ = r.x;
  first_y_ = r.y;
}

// A KKT point one step from a cold start was found by a model that knew the gradient's size and
// nothing of the curvature (restart()): either the scaled identity fitted, or its step jumped to
// where the functions are flat. HS54's went 0.5 along a variable whose Gaussian has width 0.05, to
// f = −exp(−h/2) with h ≈ 100 and a gradient of 1e-21, and called that a solution (the merit fell:
// the step also met the equality row). One evaluation tells the two apart: at a hundredth of the
// step, the Lagrangian's curvature along it against B's, the Rayleigh quotient sᵀy / sᵀBs of
// Oren–Luenberger self-scaling (Nocedal & Wright 6.1 scale the first matrix so after the first
// step; here before it). Where the functions are more curved than B, the first step is taken again
// from the start with B scaled up to that curvature; otherwise the KKT point stands. Only here:
// probing every cold start shortened the leader's first steps sevenfold and its plans changed for
// the worse (the sharp corner's maneuver moved away from the corner).
bool ActiveSetSqp::retakeFirstStep() {
  if (!cold_ || verified_ || first_d_.size() != static_cast<int>(free_.size())) return false;
  verified_ = true;
  const Eigen::MatrixXd learnt = B_;
  std::swap(cur_, start_);
  restart();
  setTrial(kProbe * first_d_, true);
  const Eigen::VectorXd s = moved();
  const double sBs = s.dot(B_ * s), kappa = s.dot(lagrangianChange(first_y_)) / sBs;
  if (sBs > 0.0 && kappa > 1.0 && trial_.gf.allFinite() && trial_.J.allFinite()) {
    B_ *= kappa;
    kept_ = start_kept_;
    return true;
  }
  std::swap(cur_, start_);
  B_ = learnt;
  return false;
}

// Progress has stalled: the merit unchanged kStallIterations times, or the best feasible objective
// fell by less than kAcceptableChange (relative) over kAcceptableWindow iterations while the
// iterates are no better than it (else a better feasible point may be near), and the last merit
// decrease did not accelerate. Merit values alone are no measure: their penalty weights change.
bool ActiveSetSqp::plateau(bool merit_small) {
  best_history_.push_back(best_.f);
  if (merit_small) return true;
  if (accelerating_) return false;
  const size_t w = best_history_.size();
  const double change = kAcceptableChange * std::max(1.0, std::abs(best_.f));
  return w > kAcceptableWindow && std::isfinite(best_.f) && cur_.e.f >= best_.f - change &&
         best_history_[w - 1 - kAcceptableWindow] - best_.f <= change;
}

SolveSummary ActiveSetSqp::finish(SolveStatus status, const char* stopped_by, int iterations) {
  if (hessian_) {
    Eigen::MatrixXd H;
    model(H);
    hessian_->setIdentity(n_, n_);
    for (size_t a = 0; a < free_.size(); ++a)
      for (size_t b = 0; b < free_.size(); ++b) (*hessian_)(free_[a], free_[b]) = H(a, b);
  }
  SolveSummary s;
  s.status = status;
  s.stopped_by = stopped_by;
  s.kkt = last_kkt_;
  s.iterations = iterations;
  // A KKT stop returns the point it measured; otherwise the best feasible point wins. Both have
  // been evaluated already (the best feasible point's value and rows are kept with it).
  const bool best = !usable(status) && best_.bestWins(p_, cur_.x, cur_.e);
  s.x = best ? best_.x : cur_.x;
  NlpEvaluation kept;
  if (best) {
    kept.f = best_.f;
    kept.g = best_.g;
  }
  const NlpEvaluation& at = best ? kept : cur_.e;
  s.evaluations = evaluations_;
  s.cost = at.f;
  s.max_violation = maxViolation(p_, s.x, at);
  if (usable(s.status) && s.max_violation > 10 * best_.tolerance) s.status = SolveStatus::Infeasible;
  s.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  s.message = std::string("active-set sqp: ") + toString(s.status) + " (" + stopped_by + ") after " +
              std::to_string(iterations) + " iterations (" + std::to_string(s.evaluations) +
              " evaluations), max violation " + std::to_string(s.max_violation) + ", kkt " +
              std::to_string(last_kkt_.stationarity) + " / " + std::to_string(last_kkt_.complementarity);
  return s;
}

SolveSummary ActiveSetSqp::solve(const Eigen::VectorXd& x0) {
  setUp(x0);
  const double acceptable = std::max(o_.tolerance, o_.acceptable_tolerance);
  DenseQpResult r;
  bool stalled = false;
  int it = 0;
  for (; it < o_.max_iterations; ++it) {
    if (it > 0 && it % kRestartPeriod == 0) restart();
    ++since_restart_;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count() > o_.max_cpu_time)
      return finish(SolveStatus::MaxTime, "time cap", it);
    double sigma = 0.0;
    if (!solveSubproblem(r, sigma)) return finish(SolveStatus::NumericalFailure, "qp failed", it);
    if (r.status == DenseQpStatus::NotConvex) {  // round-off in the updates
      restart();
      continue;
    }
    last_kkt_ = sigma == 0.0 ? kkt(r) : KktResidual{};
    if (kktMet(last_kkt_, o_.tolerance)) {
      if (it == 1 && retakeFirstStep()) continue;
      return finish(SolveStatus::Success, "kkt", it);
    }
    const bool near_kkt = kktMet(last_kkt_, acceptable);
    // The acceptable stop is judged here, at the point whose KKT residual was just measured.
    if (stalled && near_kkt) return finish(SolveStatus::AcceptableLevel, "acceptable kkt, progress stalled", it);
    if (stalled && o_.stop_on_stall && last_kkt_.feasibility <= o_.constraint_tolerance)
      return finish(SolveStatus::Stalled, "feasible plateau", it);
    if (it == 0 && cold_) keepStart(r);
    updatePenalties(r);
    if (!lineSearch(r.x, sigma)) {
      if (since_restart_ > 1) {  // a stale quasi-Newton matrix: start its learning again
        restart();
        continue;
      }
      return near_kkt ? finish(SolveStatus::AcceptableLevel, "acceptable kkt, no merit decrease", it)
                      : finish(SolveStatus::NumericalFailure, "no merit decrease", it);
    }
    if (!trial_derivatives_) evaluate(trial_, true);
    updateHessian(moved(), r.y);
    std::swap(cur_, trial_);
    keepMetRows();
    if (o_.on_iterate) o_.on_iterate(it, cur_.x, cur_.e);
    stalled = plateau(stalled_ >= kStallIterations);
  }
  return finish(SolveStatus::MaxIterations, "iteration cap", it);
}

SolveSummary solveActiveSetSqp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                               const NlpSolverOptions& options, Eigen::MatrixXd* hessian) {
  return ActiveSetSqp(problem, options, hessian).solve(x0);
}

}  // namespace vleader
