// The active-set SQP backend (private): a line-search SQP in the manner of Powell (1978) and
// Han: each iteration solves the QP of a damped-BFGS model of the Lagrangian and the linearised
// constraints with the Goldfarb–Idnani dual method (dense_qp.hpp), then backtracks on the L1
// merit function with Powell's per-constraint penalty weights (floored). Two things set it apart from
// SLSQP for our MPC problems: the quasi-Newton matrix can be handed in and taken out (the
// receding horizon shifts it to the next step instead of relearning the curvature from the
// identity), and variables fixed by their bounds (α of elements without a maneuver, Δt of the
// fixed elements) leave the QP altogether.

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "dense_qp.hpp"
#include "nlp_backends.hpp"

namespace vleader {

namespace {

constexpr double kInfinite = 1e19;
constexpr double kArmijo = 1e-4;
constexpr int kMaxBacktracks = 10;
constexpr int kStallIterations = 3;  // feasible and the merit unchanged this often: converged
constexpr size_t kAcceptableWindow = 5;
constexpr double kAcceptableChange = 1e-4;  // as the Ipopt backend's acceptable_obj_change_tol
constexpr double kAcceptableViolation = 1e-3;
constexpr double kPenaltyFloor = 0.1;
// The quasi-Newton matrix restarts from the (scaled) identity this often. Single shooting makes
// the curvature change a lot along the path (a maneuver's α crossing the rotation penalty's
// funnel, obstacles coming into the detection distance); without restarts the corridor plan crawled
// for 180 iterations on curvature learnt early (|d| ~ 1e-3), with a restart every 20 iterations
// — the memory of Ipopt's limited-memory BFGS here — it converged in 76 (26.86 vs 27.5 at 200).
// (With today's stopping rules: 144 iterations for both candidate rounds, cost 26.87.)
constexpr int kRestartPeriod = 20;
constexpr double kRestartStep = 0.5;  // [variable units: rad, m/s, rad/s, s]
// No convergence test in the first iterations after a restart: the matrix does not know the
// problem yet, and its steps (and so the test) are scaled arbitrarily.
constexpr int kSettleIterations = 2;

double rowViolation(double g, double gl, double gu) { return std::max({0.0, gl - g, g - gu}); }

}  // namespace

SolveSummary solveActiveSetSqp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                               const NlpSolverOptions& options, Eigen::MatrixXd* hessian) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = problem.numVariables(), m = problem.numConstraints();
  Eigen::VectorXd xl, xu, gl, gu;
  problem.bounds(xl, xu, gl, gu);
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (xu[i] - xl[i] > 0.0) free.push_back(i);
  const int nf = static_cast<int>(free.size());
  const auto& structure = problem.jacobianStructure();
  const double ctol = options.constraint_tolerance;

  Eigen::VectorXd x = x0.cwiseMax(xl).cwiseMin(xu);
  NlpEvaluation e, et;
  problem.evaluate(x, true, e);
  int evaluations = 1;
  BestFeasible best;
  best.tolerance = std::max(ctol, 1e-6);
  best.offer(x, e, xl, xu, gl, gu);

  // Dense Jacobian over the free columns.
  std::vector<int> column(n, -1);
  for (int k = 0; k < nf; ++k) column[free[k]] = k;
  auto denseJacobian = [&](const NlpEvaluation& ev, Eigen::MatrixXd& Jd) {
    Jd.setZero(m, nf);
    for (size_t k = 0; k < structure.size(); ++k) {
      const int c = column[structure[k].second];
      if (c >= 0) Jd(structure[k].first, c) += ev.jac_values[k];
    }
  };
  auto freeGradient = [&](const NlpEvaluation& ev) {
    Eigen::VectorXd gf(nf);
    for (int k = 0; k < nf; ++k) gf[k] = ev.grad[free[k]];
    return gf;
  };
  auto violations = [&](const Eigen::VectorXd& g, Eigen::VectorXd& v) {
    v.resize(m);
    for (int i = 0; i < m; ++i) v[i] = rowViolation(g[i], gl[i], gu[i]);
  };

  Eigen::MatrixXd B(nf, nf);
  int since_restart = 0;  // iterations since B was last set to a multiple of the identity
  const bool handed_in = hessian && hessian->rows() == n && hessian->cols() == n;
  if (handed_in) {
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) B(a, b) = (*hessian)(free[a], free[b]);
    since_restart = kSettleIterations;  // a handed-in matrix has settled already
  }

  // Restarts scale the identity so that the first step's steepest-descent part is at most
  // kRestartStep long: the last pair's yᵀy/sᵀy measures the stiffest direction and made restart
  // steps so short that the convergence test passed on a plateau (corridor: 32.9 instead of 26.8).
  Eigen::VectorXd gf;
  auto restart = [&] {
    B.setIdentity();
    B *= std::max(1e-6, gf.lpNorm<Eigen::Infinity>() / kRestartStep);
    since_restart = 0;
  };
  Eigen::MatrixXd Jd;
  denseJacobian(e, Jd);
  gf = freeGradient(e);
  // Without a matrix handed in, the first is a restart too (an unscaled identity took the office
  // plan to a worse local minimum).
  if (!handed_in) restart();
  Eigen::VectorXd viol;
  violations(e.g, viol);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(m);  // penalty weights of the L1 merit function

  // VLEADER_SQP_TRACE=1 prints one line per iteration on stderr (debugging only).
  const bool trace = std::getenv("VLEADER_SQP_TRACE") != nullptr;
  SolveSummary s;
  s.status = SolveStatus::MaxIterations;
  int iterations = 0, stalled = 0;
  std::vector<double> best_history;  // best feasible objective after each iteration
  DenseQp qp;
  for (; iterations < options.max_iterations; ++iterations) {
    if (iterations > 0 && iterations % kRestartPeriod == 0) restart();
    ++since_restart;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > options.max_cpu_time) {
      s.status = SolveStatus::MaxTime;
      break;
    }
    qp.H = B;
    qp.g = gf;
    qp.C = Jd;
    qp.c_l.resize(m);
    qp.c_u.resize(m);
    for (int i = 0; i < m; ++i) {
      qp.c_l[i] = gl[i] > -kInfinite ? gl[i] - e.g[i] : -2 * kInfinite;
      qp.c_u[i] = gu[i] < kInfinite ? gu[i] - e.g[i] : 2 * kInfinite;
    }
    qp.x_l.resize(nf);
    qp.x_u.resize(nf);
    for (int k = 0; k < nf; ++k) {
      qp.x_l[k] = xl[free[k]] > -kInfinite ? xl[free[k]] - x[free[k]] : -2 * kInfinite;
      qp.x_u[k] = xu[free[k]] < kInfinite ? xu[free[k]] - x[free[k]] : 2 * kInfinite;
    }
    DenseQpResult r = solveDenseQp(qp);
    if (r.status == DenseQpStatus::NotConvex) {  // round-off in the updates
      restart();
      continue;
    }
    double sigma = 0.0;
    if (r.status != DenseQpStatus::Optimal) {
      // Linearisation without a feasible step: the elastic QP moves the rows' bounds towards
      // their current values by σ ∈ [0, 1] (σ = 1 admits d = 0) at a high price per unit of σ.
      // The price must not grow with the penalty weights: those follow the elastic multipliers,
      // which follow the price (a feedback that blew the merit function up to 1e30 on the office map).
      const double price = 1e3 * std::max(1.0, gf.lpNorm<Eigen::Infinity>());
      DenseQp el;
      el.H.setZero(nf + 1, nf + 1);
      el.H.topLeftCorner(nf, nf) = B;
      el.H(nf, nf) = 1.0;
      el.g.resize(nf + 1);
      el.g << gf, price;
      el.C.resize(m, nf + 1);
      el.C.leftCols(nf) = Jd;
      for (int i = 0; i < m; ++i)
        el.C(i, nf) = qp.c_l[i] > 0.0 ? qp.c_l[i] : (qp.c_u[i] < 0.0 ? qp.c_u[i] : 0.0);
      el.c_l = qp.c_l;
      el.c_u = qp.c_u;
      el.x_l.resize(nf + 1);
      el.x_u.resize(nf + 1);
      el.x_l << qp.x_l, 0.0;
      el.x_u << qp.x_u, 1.0;
      r = solveDenseQp(el);
      if (r.status != DenseQpStatus::Optimal) {
        s.status = SolveStatus::NumericalFailure;
        break;
      }
      sigma = r.x[nf];
      r.x.conservativeResize(nf);
    }
    const Eigen::VectorXd& d = r.x;
    if (!d.allFinite()) {
      s.status = SolveStatus::NumericalFailure;
      break;
    }
    const double pred = gf.dot(d);
    // At least one step, and kSettleIterations after a restart.
    if (iterations > 0 && since_restart > kSettleIterations && sigma == 0.0 && viol.maxCoeff() <= ctol &&
        std::abs(pred) <= options.tolerance * std::max(1.0, std::abs(e.f))) {
      s.status = SolveStatus::Success;
      break;
    }
    // Powell's penalty weights (at least |y_i|, decreasing slowly), with a floor of a tenth of the
    // largest: rows whose multiplier is 0 could otherwise be violated for free (a re-solve with new
    // obstacle rows went from 0.2 m to 3.8 m of violation that way), while one weight for all rows
    // made the line search ten times slower on the office map.
    for (int i = 0; i < m; ++i) mu[i] = std::max(std::abs(r.y[i]), 0.5 * (mu[i] + std::abs(r.y[i])));
    if (m > 0) mu = mu.cwiseMax(kPenaltyFloor * mu.maxCoeff());
    const double phi0 = e.f + mu.dot(viol);
    double D = pred - (1.0 - sigma) * mu.dot(viol);
    D = std::min(D, -1e-14 * std::max(1.0, std::abs(phi0)));

    double alpha = 1.0, phit = 0.0;
    bool accepted = false;
    Eigen::VectorXd xt, violt;
    for (int ls = 0; ls <= kMaxBacktracks; ++ls) {
      xt = x;
      for (int k = 0; k < nf; ++k) xt[free[k]] += alpha * d[k];
      xt = xt.cwiseMax(xl).cwiseMin(xu);
      problem.evaluate(xt, true, et);
      ++evaluations;
      best.offer(xt, et, xl, xu, gl, gu);
      violations(et.g, violt);
      phit = et.f + mu.dot(violt);
      if (std::isfinite(phit) && phit <= phi0 + kArmijo * alpha * D) {
        accepted = true;
        break;
      }
      // Minimiser of the quadratic through φ(0), φ'(0) and φ(α), kept in [0.1α, 0.5α].
      double next = 0.5 * alpha;
      if (std::isfinite(phit)) {
        const double den = 2.0 * (phit - phi0 - D * alpha);
        if (den > 0.0) next = -D * alpha * alpha / den;
      }
      alpha = std::clamp(next, 0.1 * alpha, 0.5 * alpha);
    }
    if (!accepted) {
      if (since_restart > 1) {  // a stale quasi-Newton matrix: start its learning again
        restart();
        continue;
      }
      s.status = viol.maxCoeff() <= ctol ? SolveStatus::AcceptableLevel : SolveStatus::NumericalFailure;
      break;
    }

    // Damped BFGS update of the Lagrangian's Hessian (Powell 1978), multipliers of the QP.
    Eigen::MatrixXd Jdt;
    denseJacobian(et, Jdt);
    const Eigen::VectorXd gft = freeGradient(et);
    const Eigen::VectorXd step = alpha * d;
    Eigen::VectorXd yv = (gft - Jdt.transpose() * r.y) - (gf - Jd.transpose() * r.y);
    double sy = step.dot(yv);
    const Eigen::VectorXd Bs = B * step;
    const double sBs = step.dot(Bs);
    if (sy < 0.2 * sBs) {
      const double theta = 0.8 * sBs / (sBs - sy);
      yv = theta * yv + (1.0 - theta) * Bs;
      sy = step.dot(yv);
    }
    if (sBs > 0.0 && sy > 0.0) {
      B.noalias() += yv * yv.transpose() / sy;
      B.noalias() -= Bs * Bs.transpose() / sBs;
    }

    if (trace)
      std::fprintf(stderr,
                   "sqp %3d f %.6g viol %.3g merit %.6g alpha %.3g sigma %.3g qp %d pred %.3g |d| %.3g\n",
                   iterations, et.f, violt.maxCoeff(), phit, alpha, sigma, r.iterations, pred,
                   d.lpNorm<Eigen::Infinity>());
    const bool small = std::abs(phit - phi0) <= options.tolerance * std::max(1.0, std::abs(phi0));
    x = xt;
    std::swap(e, et);
    Jd.swap(Jdt);
    gf = gft;
    viol = violt;
    stalled = small ? stalled + 1 : 0;
    if (stalled >= kStallIterations && viol.maxCoeff() <= ctol) {
      s.status = SolveStatus::AcceptableLevel;
      ++iterations;
      break;
    }
    // Acceptable: the iterates are nearly feasible and the best feasible objective fell by less
    // than kAcceptableChange (relative) over the last kAcceptableWindow iterations, and the
    // iterates are no better than it (else a better feasible point may be near) — single
    // shooting's slow tail, where the sampled obstacle rows keep the iterates ~1e-4 m outside the
    // strict tolerance. (Merit values are no measure here: their penalty weights change.)
    best_history.push_back(best.f);
    const size_t w = best_history.size();
    const double change = kAcceptableChange * std::max(1.0, std::abs(best.f));
    if (w > kAcceptableWindow && std::isfinite(best.f) && viol.maxCoeff() <= kAcceptableViolation &&
        e.f >= best.f - change && best_history[w - 1 - kAcceptableWindow] - best.f <= change) {
      s.status = SolveStatus::AcceptableLevel;
      ++iterations;
      break;
    }
  }

  if (hessian) {
    hessian->setIdentity(n, n);
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) (*hessian)(free[a], free[b]) = B(a, b);
  }
  s.iterations = iterations;
  s.x = best.choose(problem, x);
  NlpEvaluation fin;
  problem.evaluate(s.x, false, fin);
  s.cost = fin.f;
  s.max_violation = maxViolation(problem, s.x);
  if (usable(s.status) && s.max_violation > 10 * best.tolerance) s.status = SolveStatus::Infeasible;
  s.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.message = std::string("active-set sqp: ") + toString(s.status) + " after " + std::to_string(iterations) +
              " iterations (" + std::to_string(evaluations) + " evaluations), max violation " +
              std::to_string(s.max_violation);
  return s;
}

}  // namespace vleader
