// The smooth mathematics the leader and follower problems share (planner/src/smooth_terms.hpp),
// each against its definition and central finite differences.

#include "smooth_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "compare.hpp"
#include "vleader/planner/leader_problem.hpp"

namespace vleader {
namespace {

using test::compareMatrices;
using test::numericJacobian;
using test::Tol;

const double kStep = test::kCentralStep;

TEST(SmoothTerms, SmoothAbsIsNearTheAbsoluteValueWithItsDerivative) {
  for (double v : {-2.0, -0.3, -0.05, 0.0, 1e-6, 0.08, 1.5}) {
    double d = 0.0;
    const double a = smoothAbs(v, 0.1, &d);
    EXPECT_LE(a, std::abs(v));
    EXPECT_GE(a, std::abs(v) - 0.1);
    const double fd = (smoothAbs(v + kStep, 0.1, nullptr) - smoothAbs(v - kStep, 0.1, nullptr)) / (2 * kStep);
    EXPECT_NEAR(d, fd, kStep) << "v " << v;
  }
  EXPECT_EQ(smoothAbs(0.0, 0.1, nullptr), 0.0);
}

// M(c) for clearances c_i through obstaclePenalty, and dM/dc_i from add() and gradientScale().
struct SmoothMaxAt {
  double value;
  Eigen::VectorXd gradient;
};
SmoothMaxAt smoothMaxOf(const Eigen::VectorXd& c, double k) {
  SmoothMax m(k);
  Eigen::VectorXd f(c.size());
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    double dp = 0.0;
    const double p = obstaclePenalty(c[i], 1.5, 0.2, &dp);  // detection 1.5 m, safety 0.2 m
    f[i] = m.add(p, dp);
  }
  return {m.value(), m.gradientScale(1.0) * f};
}

TEST(SmoothTerms, SmoothMaxGradientMatchesFiniteDifferences) {
  const Eigen::VectorXd c = (Eigen::VectorXd(5) << 0.25, 0.9, 0.4, 2.0, 1.49).finished();  // one beyond D
  for (double k : {3.0, 8.0}) {
    const SmoothMaxAt m = smoothMaxOf(c, k);
    ASSERT_GT(m.value, 0.0);
    auto f = [&](const Eigen::VectorXd& v) { return Eigen::VectorXd::Constant(1, smoothMaxOf(v, k).value); };
    EXPECT_TRUE(compareMatrices(m.gradient.transpose(), numericJacobian(f, c, kStep), kStep, Tol::Relative))
        << "k " << k;
    EXPECT_EQ(m.gradient[3], 0.0) << "a point beyond the detection distance adds nothing";
  }
}

TEST(SmoothTerms, SmoothMaxIsZeroWithoutPenaltiesAndApproachesTheMaximum) {
  SmoothMax none(3.0);
  EXPECT_EQ(none.add(0.0, -1.0), 0.0);
  EXPECT_EQ(none.value(), 0.0);
  SmoothMax sharp(200.0);
  sharp.add(2.0, 0.0);
  sharp.add(1.0, 0.0);
  EXPECT_NEAR(sharp.value(), 2.0, 0.01);
}

SoftMin softMinOf(const Eigen::VectorXd& d, double cap, std::vector<double>* weights = nullptr) {
  if (weights) weights->assign(d.size(), 0.0);
  return softMin(
      40.0, cap, static_cast<int>(d.size()), [&](int i) { return d[i]; },
      [&](int i, double w) {
        if (weights) (*weights)[i] = w;
      });
}

TEST(SmoothTerms, SoftMinIsConservativeAndItsWeightsAreItsGradient) {
  const Eigen::VectorXd d = (Eigen::VectorXd(4) << 0.31, 0.3, 0.45, 0.9).finished();
  for (double cap : {std::numeric_limits<double>::infinity(), 0.35}) {
    std::vector<double> w;
    const SoftMin m = softMinOf(d, cap, &w);
    const double exact = std::min(cap, d.minCoeff());
    EXPECT_LE(m.value(), exact);
    EXPECT_GE(m.value(), exact - std::log(d.size() + 1.0) / 40.0);
    Eigen::RowVectorXd grad(d.size());
    for (Eigen::Index i = 0; i < d.size(); ++i) grad[i] = w[i] / m.sum;
    auto f = [&](const Eigen::VectorXd& v) { return Eigen::VectorXd::Constant(1, softMinOf(v, cap).value()); };
    EXPECT_TRUE(compareMatrices(grad, numericJacobian(f, d, kStep), kStep, Tol::Relative)) << "cap " << cap;
  }
}

TEST(SmoothTerms, SoftMinWithoutCapIsTheLogSumExp) {
  const Eigen::VectorXd d = (Eigen::VectorXd(3) << 0.2, 0.25, 0.6).finished();
  double s = 0.0;
  for (Eigen::Index i = 0; i < d.size(); ++i) s += std::exp(-40.0 * d[i]);
  EXPECT_NEAR(softMinOf(d, std::numeric_limits<double>::infinity()).value(), -std::log(s) / 40.0, 1e-14);
}

TEST(SmoothTerms, AccelerationRowsBoundBothSidesAndRelaxWithTheIndicator) {
  // a τ = 0.5: a change of 0.4 is within, 0.6 is not (on the side of its sign).
  EXPECT_NEAR(accelerationRow(1.0, 0.5, 0.0, 0.0, 1, 0.4), 0.9, 1e-15);
  EXPECT_NEAR(accelerationRow(1.0, 0.5, 0.0, 0.0, 0, 0.4), 0.1, 1e-15);
  EXPECT_LT(accelerationRow(1.0, 0.5, 0.0, 0.0, 0, 0.6), 0.0);
  EXPECT_GT(accelerationRow(1.0, 0.5, 2.0, 0.5, 0, 0.6), 0.0) << "a maneuver's hover relaxes the row";
  // Its derivatives: a in τ, V in s, ∓1 in Δ.
  auto g = [](const Eigen::VectorXd& v) {
    return Eigen::VectorXd::Constant(1, accelerationRow(1.3, v[0], 2.0, v[1], 0, v[2]));
  };
  const Eigen::RowVector3d expected(1.3, 2.0, accelerationSign(0));
  EXPECT_TRUE(compareMatrices(expected, numericJacobian(g, Eigen::Vector3d(0.4, 0.3, -0.2), kStep), 1e-9));
}

}  // namespace
}  // namespace vleader
