#include "kkt_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dense_qp.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {
constexpr double kRegularisation = 1e-12;  // AAᵀ is only semidefinite (dependent active rows)

// One active constraint: its gradient and the sign its multiplier must have (+1: λ ≥ 0 at a lower
// bound, −1: λ ≤ 0 at an upper bound, 0: an equality, free).
struct Active {
  Eigen::VectorXd gradient;
  int sign;
};

int activeSign(double v, double lo, double hi, double tol) {
  const bool at_lo = std::abs(lo) < kBoundInfinity && v - lo <= tol * std::max(1.0, std::abs(lo));
  const bool at_hi = std::abs(hi) < kBoundInfinity && hi - v <= tol * std::max(1.0, std::abs(hi));
  if (at_lo && at_hi) return 0;
  return at_lo ? 1 : (at_hi ? -1 : 2);  // 2: inactive
}

}  // namespace

KktResidual estimateKkt(const NlpProblem& problem, const Eigen::VectorXd& x, double active_tolerance) {
  const int n = problem.numVariables(), m = problem.numConstraints();
  Eigen::VectorXd xl, xu, gl, gu;
  problem.bounds(xl, xu, gl, gu);
  NlpEvaluation e;
  problem.evaluate(x, true, e);
  const Eigen::MatrixXd J = denseJacobian(problem, e);
  KktResidual r;
  r.feasibility = maxViolation(problem, x);
  r.complementarity = 0.0;
  std::vector<Active> active;
  for (int i = 0; i < m; ++i) {
    const int s = activeSign(e.g[i], gl[i], gu[i], active_tolerance);
    if (s != 2) active.push_back({J.row(i).transpose(), s});
  }
  for (int i = 0; i < n; ++i) {
    const int s = activeSign(x[i], xl[i], xu[i], active_tolerance);
    if (s != 2) active.push_back({Eigen::VectorXd::Unit(n, i), s});
  }
  const int q = static_cast<int>(active.size());
  Eigen::MatrixXd A(q, n);
  for (int k = 0; k < q; ++k) A.row(k) = active[k].gradient.transpose();
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(q);
  if (q > 0) {
    DenseQp qp;
    qp.H = A * A.transpose() + kRegularisation * Eigen::MatrixXd::Identity(q, q);
    qp.g = -(A * e.grad);
    qp.C.resize(0, q);
    qp.c_l.resize(0);
    qp.c_u.resize(0);
    qp.x_l.resize(q);
    qp.x_u.resize(q);
    for (int k = 0; k < q; ++k) {
      qp.x_l[k] = active[k].sign > 0 ? 0.0 : -2 * kBoundInfinity;
      qp.x_u[k] = active[k].sign < 0 ? 0.0 : 2 * kBoundInfinity;
    }
    const DenseQpResult res = solveDenseQp(qp);
    if (res.status == DenseQpStatus::Optimal) lambda = res.x;
  }
  const Eigen::VectorXd balance = A.transpose() * lambda;
  const double scale = std::max({1.0, e.grad.lpNorm<Eigen::Infinity>(), balance.lpNorm<Eigen::Infinity>()});
  r.stationarity = (e.grad - balance).lpNorm<Eigen::Infinity>() / scale;
  return r;
}

}  // namespace vleader
