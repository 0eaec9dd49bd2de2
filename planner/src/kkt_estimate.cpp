#include "kkt_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dense_qp.hpp"
#include "vleader/common/constants.hpp"

namespace vleader {

namespace {
// AAᵀ is only semidefinite (dependent rows): each diagonal entry is raised by this share of
// itself, so a row's regularisation is on its own scale. (An absolute 1e-12 shrank the multipliers
// of rows with gradients ~1e-4 by 1e-4 relative: HS72's rows 0.0401 − Σ a_i/x_i ≥ 0 at x ~ 200
// carry λ ~ 1e4: stationarity 1.1e-3 at the published x*, over kStationarityLimit, and Ipopt's
// optimal points there were called `stalled`.)
constexpr double kRegularisation = 1e-12;

// One row or bound that may carry a multiplier: its gradient, the sign the multiplier must have
// (+1: λ ≥ 0 at a lower bound, −1: λ ≤ 0 at an upper bound, 0: an equality, free) and its slack
// (how far the point is inside that bound; 0 for an equality).
struct Candidate {
  Eigen::VectorXd gradient;
  int sign;
  double slack;
};

// The bounds of one row (value v, gradient ‖·‖∞ `size`) that may carry a multiplier. A bound
// within `active` (· max(1, |bound|)) always may; one further away only when a multiplier that
// keeps |λ| · slack within the complementarity limit could still move the scaled stationarity
// residual by its limit: |λ| ≤ kComplementarityLimit · C / slack and
// |λ| · size / S ≥ kStationarityLimit, i.e. slack ≤ reach · size with
// reach = (kComplementarityLimit / kStationarityLimit) · C / S (C, S: the scales of
// complementarity and stationarity). Leaving out the others only makes the check stricter: their
// multipliers are 0.
void addCandidates(double v, double lo, double hi, const Eigen::VectorXd& gradient, double active, double reach,
                   std::vector<Candidate>& out) {
  const bool has_lo = std::abs(lo) < kBoundInfinity, has_hi = std::abs(hi) < kBoundInfinity;
  if (has_lo && has_hi && lo == hi) {
    out.push_back({gradient, 0, 0.0});
    return;
  }
  const double size = gradient.lpNorm<Eigen::Infinity>();
  if (has_lo) {
    const double slack = std::max(0.0, v - lo);
    if (slack <= active * std::max(1.0, std::abs(lo)) || slack <= reach * size) out.push_back({gradient, 1, slack});
  }
  if (has_hi) {
    const double slack = std::max(0.0, hi - v);
    if (slack <= active * std::max(1.0, std::abs(hi)) || slack <= reach * size) out.push_back({gradient, -1, slack});
  }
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
  r.feasibility = maxViolation(problem, x, e);
  const double S = std::max(1.0, e.grad.lpNorm<Eigen::Infinity>());  // stationarity's scale
  const double C = std::max(1.0, std::abs(e.f));                    // complementarity's
  const double ratio = kComplementarityLimit / kStationarityLimit;
  const double reach = ratio * C / S;
  std::vector<Candidate> cand;
  for (int i = 0; i < m; ++i) addCandidates(e.g[i], gl[i], gu[i], J.row(i).transpose(), active_tolerance, reach, cand);
  for (int i = 0; i < n; ++i) addCandidates(x[i], xl[i], xu[i], Eigen::VectorXd::Unit(n, i), active_tolerance, reach, cand);
  const int q = static_cast<int>(cand.size());
  Eigen::MatrixXd A(q, n);
  Eigen::VectorXd slack(q);
  for (int k = 0; k < q; ++k) {
    A.row(k) = cand[k].gradient.transpose();
    slack[k] = cand[k].slack;
  }
  // The multipliers that best meet stationarity and complementarity together, each measured
  // against its limit: min ‖∇f − Aᵀλ‖² / (S L_s)² + Σ (slack_k λ_k)² / (C L_c)², sign-correct
  // (a least-squares QP; times (S L_s)²).
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(q);
  if (q > 0) {
    DenseQp qp;
    qp.H = A * A.transpose();
    const Eigen::VectorXd own = qp.H.diagonal().unaryExpr([](double h) { return h > 0.0 ? h : 1.0; });
    qp.H.diagonal() += ((S / (ratio * C)) * slack).cwiseAbs2() + kRegularisation * own;
    qp.g = -(A * e.grad);
    qp.C.resize(0, q);
    qp.c_l.resize(0);
    qp.c_u.resize(0);
    qp.x_l.resize(q);
    qp.x_u.resize(q);
    for (int k = 0; k < q; ++k) {
      qp.x_l[k] = cand[k].sign > 0 ? 0.0 : -2 * kBoundInfinity;
      qp.x_u[k] = cand[k].sign < 0 ? 0.0 : 2 * kBoundInfinity;
    }
    const DenseQpResult res = solveDenseQp(qp);
    if (res.status == DenseQpStatus::Optimal) lambda = res.x;
  }
  const Eigen::VectorXd balance = A.transpose() * lambda;
  const double scale = std::max({1.0, e.grad.lpNorm<Eigen::Infinity>(), balance.lpNorm<Eigen::Infinity>()});
  r.stationarity = (e.grad - balance).lpNorm<Eigen::Infinity>() / scale;
  r.complementarity = q > 0 ? lambda.cwiseProduct(slack).lpNorm<Eigen::Infinity>() / C : 0.0;
  return r;
}

}  // namespace vleader
