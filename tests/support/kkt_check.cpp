// The KKT check of kkt_check.hpp: active set by tolerance, multipliers by non-negative least
// squares (equalities as a ± pair of columns), stationarity residual relative to the gradient.

#include "kkt_check.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace vleader::test {

namespace {

constexpr double kInfinite = 1e19;  // as the backends: bounds beyond this are absent

bool near(double value, double bound, double tolerance) {
  return std::abs(bound) < kInfinite && std::abs(value - bound) <= tolerance * std::max(1.0, std::abs(bound));
}

}  // namespace

Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int k = static_cast<int>(A.cols());
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(k);
  std::vector<bool> passive(k, false);
  const double tol = 1e-12 * std::max(1.0, A.lpNorm<Eigen::Infinity>() * b.lpNorm<Eigen::Infinity>());
  // Least squares over the passive columns, the others at 0.
  auto solvePassive = [&] {
    std::vector<int> p;
    for (int j = 0; j < k; ++j)
      if (passive[j]) p.push_back(j);
    Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(p.size()));
    for (size_t c = 0; c < p.size(); ++c) Ap.col(static_cast<Eigen::Index>(c)) = A.col(p[c]);
    const Eigen::VectorXd sp = Ap.colPivHouseholderQr().solve(b);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(k);
    for (size_t c = 0; c < p.size(); ++c) s[p[c]] = sp[static_cast<Eigen::Index>(c)];
    return s;
  };
  for (int outer = 0; outer < 3 * k + 3; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * lambda);
    int best = -1;
    for (int j = 0; j < k; ++j)
      if (!passive[j] && w[j] > tol && (best < 0 || w[j] > w[best])) best = j;
    if (best < 0) break;
    passive[best] = true;
    for (int inner = 0; inner < 3 * k + 3; ++inner) {
      const Eigen::VectorXd s = solvePassive();
      double alpha = 1.0;
      bool all_positive = true;
      for (int j = 0; j < k; ++j)
        if (passive[j] && s[j] <= 0.0) {
          all_positive = false;
          const double gap = lambda[j] - s[j];
          alpha = std::min(alpha, gap > 0.0 ? lambda[j] / gap : 0.0);
        }
      if (all_positive) {
        lambda = s;
        break;
      }
      // Step towards s until the first passive multiplier reaches 0; those leave.
      lambda += alpha * (s - lambda);
      for (int j = 0; j < k; ++j)
        if (passive[j] && lambda[j] <= tol) {
          passive[j] = false;
          lambda[j] = 0.0;
        }
    }
  }
  return lambda;
}

KktCheck checkKkt(const NlpProblem& problem, const Eigen::VectorXd& x, double active_tolerance) {
  const int n = problem.numVariables(), m = problem.numConstraints();
  Eigen::VectorXd xl, xu, gl, gu;
  problem.bounds(xl, xu, gl, gu);
  NlpEvaluation e;
  problem.evaluate(x, true, e);
  const Eigen::MatrixXd J = denseJacobian(problem, e);

  // Columns a with ∇f = Σ λ a, λ ≥ 0: +∇g at a lower bound, −∇g at an upper one, both for an equality.
  std::vector<Eigen::VectorXd> columns;
  KktCheck out;
  for (int i = 0; i < m; ++i) {
    const bool equality = gu[i] - gl[i] <= 1e-12;
    const bool lower = equality || near(e.g[i], gl[i], active_tolerance);
    const bool upper = equality || near(e.g[i], gu[i], active_tolerance);
    if (lower) columns.push_back(J.row(i).transpose());
    if (upper) columns.push_back(-J.row(i).transpose());
    out.active += lower || upper;
  }
  for (int j = 0; j < n; ++j) {
    const bool fixed = xu[j] - xl[j] <= 1e-12;
    const bool lower = fixed || near(x[j], xl[j], active_tolerance);
    const bool upper = fixed || near(x[j], xu[j], active_tolerance);
    if (lower) columns.push_back(Eigen::VectorXd::Unit(n, j));
    if (upper) columns.push_back(-Eigen::VectorXd::Unit(n, j));
    out.active += lower || upper;
  }
  Eigen::MatrixXd A(n, static_cast<Eigen::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c) A.col(static_cast<Eigen::Index>(c)) = columns[c];
  const Eigen::VectorXd residual =
      columns.empty() ? e.grad : Eigen::VectorXd(e.grad - A * nonNegativeLeastSquares(A, e.grad));
  out.stationarity = residual.lpNorm<Eigen::Infinity>() / std::max(1.0, e.grad.lpNorm<Eigen::Infinity>());
  if (!std::isfinite(out.stationarity)) out.stationarity = INFINITY;
  return out;
}

}  // namespace vleader::test
