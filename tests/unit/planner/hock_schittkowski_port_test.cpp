// Hock & Schittkowski (1981), problems 1–119 (tests/support/hock_schittkowski.hpp): checks of the
// port itself — first and second derivatives against central differences, the published
// optimum — and of the KKT
// check the solver tests rely on (hock_schittkowski_solve_test.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hock_schittkowski.hpp"
#include "kkt_check.hpp"
#include "vleader/planner/nlp.hpp"

namespace {

using namespace vleader;
using vleader::test::checkKkt;
using vleader::test::HockSchittkowskiProblem;
using vleader::test::hockSchittkowskiProblems;
using vleader::test::hockSchittkowskiProblems61To119;
using vleader::test::hockSchittkowskiSkipped61To119;

// Both sets, 1–60 and the ported ones of 61–119, in order.
std::vector<const HockSchittkowskiProblem*> everyProblem() {
  std::vector<const HockSchittkowskiProblem*> all;
  for (const auto* set : {&hockSchittkowskiProblems(), &hockSchittkowskiProblems61To119()})
    for (const HockSchittkowskiProblem& p : *set) all.push_back(&p);
  return all;
}

// Central differences with h = ε^(1/3) · max(1, |x_j|) err by about ε^(2/3) ≈ 4e-11 times the
// scale of f and its third derivatives. 1e-6 (relative to max(1, |derivative|)) leaves room for
// the steep ones here (degree-6 terms in 46 and 49, exp in 25 and 57, x of order 1e8 in 54),
// while a wrong coefficient or index in a derivative is off by far more: the book's coefficients
// have 3–6 significant digits, so even a slip in the last digit is a relative error ≥ 1e-5.
constexpr double kDerivativeTolerance = 1e-6;

struct Values {
  double f;
  Eigen::VectorXd g;
};

Values valuesAt(const NlpProblem& p, const Eigen::VectorXd& x) {
  NlpEvaluation e;
  p.evaluate(x, false, e);
  return {e.f, e.g};
}

// Expects ∇f and the Jacobian at x to match central differences of f and g.
void expectDerivativesMatch(const HockSchittkowskiProblem& p, const Eigen::VectorXd& x, const char* where) {
  const int n = p.numVariables(), m = p.numConstraints();
  NlpEvaluation e;
  p.evaluate(x, true, e);
  Eigen::MatrixXd jac(m, n);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < n; ++c) jac(r, c) = e.jac_values[r * n + c];
  for (int j = 0; j < n; ++j) {
    const double h = std::cbrt(2.2e-16) * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Values vp = valuesAt(p, xp), vm = valuesAt(p, xm);
    const double fd = (vp.f - vm.f) / (2 * h);
    EXPECT_LE(std::abs(e.grad[j] - fd), kDerivativeTolerance * std::max(1.0, std::abs(e.grad[j])))
        << "HS" << p.number << " df/dx" << j + 1 << " at " << where << ": " << e.grad[j] << " vs " << fd;
    for (int r = 0; r < m; ++r) {
      const double gd = (vp.g[r] - vm.g[r]) / (2 * h);
      EXPECT_LE(std::abs(jac(r, j) - gd), kDerivativeTolerance * std::max(1.0, std::abs(jac(r, j))))
          << "HS" << p.number << " dg" << r + 1 << "/dx" << j + 1 << " at " << where << ": " << jac(r, j)
          << " vs " << gd;
    }
  }
}

// Every problem's sizes agree with its data.
void expectConsistentSizes(const HockSchittkowskiProblem& p) {
  const int n = p.numVariables(), m = p.numConstraints();
  EXPECT_EQ(p.x0.size(), n) << "HS" << p.number;
  EXPECT_EQ(p.x_star.size(), n) << "HS" << p.number;
  EXPECT_EQ(p.xl.size(), n) << "HS" << p.number;
  EXPECT_EQ(p.xu.size(), n) << "HS" << p.number;
  EXPECT_EQ(p.gl.size(), m) << "HS" << p.number;
  EXPECT_EQ(p.gu.size(), m) << "HS" << p.number;
  EXPECT_EQ(p.jacobianStructure().size(), static_cast<size_t>(n * m)) << "HS" << p.number;
  EXPECT_TRUE((p.xl.array() <= p.xu.array()).all()) << "HS" << p.number;
  EXPECT_TRUE((p.gl.array() <= p.gu.array()).all()) << "HS" << p.number;
}

TEST(HockSchittkowski, PortHasProblemsOneToSixtyWithConsistentSizes) {
  const auto& all = hockSchittkowskiProblems();
  ASSERT_EQ(all.size(), 60u);
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].number, static_cast<int>(i) + 1);
    expectConsistentSizes(all[i]);
  }
}

// 61–119: every number is either ported (in order) or listed as skipped with a reason, not both.
TEST(HockSchittkowski, PortHasProblemsSixtyOneToOneHundredNineteenOrSaysWhyNot) {
  std::vector<int> seen;
  int last = 60;
  for (const HockSchittkowskiProblem& p : hockSchittkowskiProblems61To119()) {
    EXPECT_GT(p.number, last) << "out of order";
    last = p.number;
    seen.push_back(p.number);
    expectConsistentSizes(p);
  }
  EXPECT_LE(last, 119);
  for (const auto& [number, why] : hockSchittkowskiSkipped61To119()) {
    EXPECT_FALSE(why.empty()) << "HS" << number;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), number), 0)
        << "HS" << number << " both ported and skipped";
    seen.push_back(number);
  }
  std::sort(seen.begin(), seen.end());
  ASSERT_EQ(seen.size(), 59u);
  for (int k = 0; k < 59; ++k) EXPECT_EQ(seen[static_cast<size_t>(k)], 61 + k);
}

// A second point away from x0 and x*, irregular in every coordinate so that a derivative
// written into the wrong index cannot agree by symmetry.
Eigen::VectorXd secondPoint(const HockSchittkowskiProblem& p) {
  const Eigen::VectorXd x0 = p.x0.cwiseMax(p.xl).cwiseMin(p.xu);
  Eigen::VectorXd x = 0.5 * (x0 + p.x_star);
  for (int j = 0; j < x.size(); ++j) x[j] += 0.013 * (1 + 0.37 * j) * std::max(1.0, std::abs(x[j]));
  return x;
}

TEST(HockSchittkowski, PortDerivativesMatchCentralDifferences) {
  for (const HockSchittkowskiProblem* q : everyProblem()) {
    const HockSchittkowskiProblem& p = *q;
    expectDerivativesMatch(p, p.x0, "x0");
    expectDerivativesMatch(p, secondPoint(p), "a second point");
  }
}

// ∇f and the Jacobian at x (dense).
void firstDerivatives(const HockSchittkowskiProblem& p, const Eigen::VectorXd& x, Eigen::VectorXd& grad,
                      Eigen::MatrixXd& jac) {
  NlpEvaluation e;
  p.evaluate(x, true, e);
  grad = e.grad;
  jac = denseJacobian(p, e);
}

// Expects the Hessian of the Lagrangian σ f + λᵀg at x (lagrangianHessian, and each row's part
// of it) to match central differences of the exact gradient and Jacobian, column by column.
// Compared in the variables scaled by s_j = max(1, |x_j|), the scale the steps h_j = ε^(1/3) s_j
// are taken in: entry (i, j) counts s_i s_j times (HS54 has x up to 1e8, where unscaled entries
// of 1e-14 would pass any absolute test). The error bound is the first derivatives' (1e-6
// relative to max(1, |entry|), see kDerivativeTolerance: central differences err by about
// ε^(2/3) ≈ 4e-11 of the scale of the derivatives), with "entry" the sum of the magnitudes of
// the terms σ ∇²f + Σ λ_i ∇²g_i, so that a cancellation of terms tightens nothing.
void expectSecondDerivativesMatch(const HockSchittkowskiProblem& p, const Eigen::VectorXd& x, double sigma,
                                  const Eigen::VectorXd& lambda, const char* where) {
  const int n = p.numVariables(), m = p.numConstraints();
  Eigen::MatrixXd hl;
  ASSERT_TRUE(p.lagrangianHessian(x, sigma, lambda, hl)) << "HS" << p.number;
  ASSERT_EQ(hl.rows(), n);
  ASSERT_EQ(hl.cols(), n);
  EXPECT_EQ((hl - hl.transpose()).norm(), 0.0) << "HS" << p.number << ": not symmetric at " << where;
  Eigen::MatrixXd hf;
  std::vector<Eigen::MatrixXd> hg;
  p.secondDerivatives(x, hf, hg);
  Eigen::MatrixXd magnitude = sigma * hf.cwiseAbs();
  for (int r = 0; r < m; ++r) magnitude += std::abs(lambda[r]) * hg[r].cwiseAbs();
  const Eigen::VectorXd s = x.cwiseAbs().cwiseMax(1.0);
  for (int j = 0; j < n; ++j) {
    // Central differences with steps h and h/2, extrapolated (4 D(h/2) − D(h)) / 3: the h² term of
    // the error cancels, which matters where a variable is far below the scale of its step
    // (HS112's x4*, x6* ≈ 1e-3 inside log terms: D(h) alone errs by 3e-5 relative there); the
    // round-off grows threefold, to about 1e-10.
    const double h = std::cbrt(2.2e-16) * s[j];
    const auto differences = [&](double step, Eigen::VectorXd& d_f, Eigen::MatrixXd& d_g) {
      Eigen::VectorXd xp = x, xm = x, gp, gm;
      xp[j] += step;
      xm[j] -= step;
      Eigen::MatrixXd jp, jm;
      firstDerivatives(p, xp, gp, jp);
      firstDerivatives(p, xm, gm, jm);
      d_f = (gp - gm) / (2 * step);
      d_g = (jp - jm) / (2 * step);
    };
    Eigen::VectorXd f_h, f_half;
    Eigen::MatrixXd g_h, g_half;
    differences(h, f_h, g_h);
    differences(h / 2, f_half, g_half);
    const Eigen::VectorXd fd_f = (4 * f_half - f_h) / 3;
    const Eigen::MatrixXd fd_g = (4 * g_half - g_h) / 3;  // column i of row r: ∂²g_r/∂x_i∂x_j
    const Eigen::VectorXd fd_l = sigma * fd_f + fd_g.transpose() * lambda;
    for (int i = 0; i < n; ++i) {
      const double sij = s[i] * s[j];
      const auto tol = [&](double entry) { return kDerivativeTolerance * std::max(1.0, sij * entry); };
      EXPECT_LE(sij * std::abs(hl(i, j) - fd_l[i]), tol(magnitude(i, j)))
          << "HS" << p.number << " Lagrangian d2/dx" << i + 1 << "dx" << j + 1 << " at " << where << ": "
          << hl(i, j) << " vs " << fd_l[i];
      EXPECT_LE(sij * std::abs(hf(i, j) - fd_f[i]), tol(std::abs(hf(i, j))))
          << "HS" << p.number << " d2f/dx" << i + 1 << "dx" << j + 1 << " at " << where << ": " << hf(i, j)
          << " vs " << fd_f[i];
      for (int r = 0; r < m; ++r)
        EXPECT_LE(sij * std::abs(hg[r](i, j) - fd_g(r, i)), tol(std::abs(hg[r](i, j))))
            << "HS" << p.number << " d2g" << r + 1 << "/dx" << i + 1 << "dx" << j + 1 << " at " << where
            << ": " << hg[r](i, j) << " vs " << fd_g(r, i);
    }
  }
}

// Every problem's exact Hessian of the Lagrangian, with random multipliers (either sign, as in an
// interior-point iteration) and objective factor, at x0 and at x* (and the second point: off the
// published points, where a term that vanishes at x* or x0 shows).
TEST(HockSchittkowski, PortSecondDerivativesMatchCentralDifferences) {
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> multiplier(-2.0, 2.0), factor(0.1, 2.0);
  for (const HockSchittkowskiProblem* q : everyProblem()) {
    const HockSchittkowskiProblem& p = *q;
    ASSERT_TRUE(static_cast<bool>(p.hessian)) << "HS" << p.number << " has no exact Hessian";
    const std::pair<Eigen::VectorXd, const char*> points[] = {
        {p.x0, "x0"}, {p.x_star, "x*"}, {secondPoint(p), "a second point"}};
    for (const auto& [x, where] : points) {
      Eigen::VectorXd lambda(p.numConstraints());
      for (int r = 0; r < lambda.size(); ++r) lambda[r] = multiplier(rng);
      expectSecondDerivativesMatch(p, x, factor(rng), lambda, where);
    }
  }
}

// At the published x*: f = f* and x* feasible to the digits published (star_tolerance), and x*
// a KKT point. The KKT residual of a point given to d digits is about the Hessian's scale times
// 10^-d, hence 1e3 · star_tolerance (at least 1e-9 for the exact ones, for round-off).
TEST(HockSchittkowski, PortOptimalPointsGiveThePublishedValuesAndAreFeasibleKktPoints) {
  for (const HockSchittkowskiProblem* q : everyProblem()) {
    const HockSchittkowskiProblem& p = *q;
    const double tol = p.star_tolerance;
    const Values v = valuesAt(p, p.x_star);
    EXPECT_LE(std::abs(v.f - p.f_star), tol * std::max(1.0, std::abs(p.f_star)))
        << "HS" << p.number << ": f(x*) = " << v.f << ", published f* = " << p.f_star;
    // x_star_slack: how far the rounded x* may sit off an active row, on either side.
    EXPECT_LE(maxViolation(p, p.x_star),
              std::max(tol * std::max(1.0, p.x_star.lpNorm<Eigen::Infinity>()), p.x_star_slack))
        << "HS" << p.number;
    // Activity within the digits of x* (an active row is off its bound by up to that much).
    const double kkt = checkKkt(p, p.x_star, std::max({1e-9, 10 * tol, p.x_star_slack})).stationarity;
    if (p.kkt_at_star) {
      EXPECT_LE(kkt, std::max(1e-9, 1e3 * tol)) << "HS" << p.number << ": x* is no KKT point";
    } else {
      EXPECT_GT(kkt, 0.1) << "HS" << p.number << ": expected to fail the KKT test at x*";
    }
  }
}

// The KKT check itself can fail: a gradient the active constraints cannot explain, and one
// they explain only with the wrong sign.
TEST(HockSchittkowski, KktCheckRejectsNonStationaryPoints) {
  const HockSchittkowskiProblem& hs1 = hockSchittkowskiProblems()[0];
  EXPECT_GT(checkKkt(hs1, hs1.x0).stationarity, 0.5);
  EXPECT_LT(checkKkt(hs1, hs1.x_star).stationarity, 1e-12);
  // HS4 at x* = (1, 0), both bounds active, ∇f = (4, 1) pushing into them: stationary; at
  // (4, 0) only the bound on x2 is active, ∇f1 = 25 unexplained.
  const HockSchittkowskiProblem& hs4 = hockSchittkowskiProblems()[3];
  EXPECT_LT(checkKkt(hs4, hs4.x_star).stationarity, 1e-12);
  EXPECT_GT(checkKkt(hs4, Eigen::Vector2d(4.0, 0.0)).stationarity, 0.5);
  // HS21 at (2, 0) with the bound x1 ≥ 2 active is optimal; at (50, 0), x1 at its upper bound,
  // the multiplier would need the wrong sign.
  const HockSchittkowskiProblem& hs21 = hockSchittkowskiProblems()[20];
  EXPECT_LT(checkKkt(hs21, hs21.x_star).stationarity, 1e-12);
  EXPECT_GT(checkKkt(hs21, Eigen::Vector2d(50.0, 0.0)).stationarity, 0.5);
}

}  // namespace
