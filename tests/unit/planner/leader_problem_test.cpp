#include "vleader/planner/leader_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "compare.hpp"
#include "leader_fixture.hpp"

namespace vleader {
namespace {

using test::compareMatrices;
using test::LeaderFixture;
using test::someX;
using test::numericJacobian;
using test::Tol;

TEST(LeaderProblem, ObjectiveGradientMatchesFiniteDifferences) {
  LeaderFixture fx;
  LeaderProblem p(fx.setup());
  const Eigen::VectorXd x = someX();
  NlpEvaluation e;
  p.evaluate(x, true, e);
  ASSERT_GT(p.terms(x).obstacle, 0.0) << "the test point must exercise the obstacle term";
  auto f = [&](const Eigen::VectorXd& v) {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return Eigen::VectorXd::Constant(1, q.f);
  };
  // The objective mixes terms of size ~1–100; FD with h = 1e-6 has round-off ~1e-10·|f|/h.
  EXPECT_TRUE(compareMatrices(e.grad.transpose(), numericJacobian(f, x, 1e-6), 2e-5, Tol::Relative));
}

TEST(LeaderProblem, ConstraintJacobianMatchesFiniteDifferences) {
  LeaderFixture fx;
  LeaderProblem p(fx.setup());
  const Eigen::VectorXd x = someX();
  NlpEvaluation e;
  p.evaluate(x, true, e);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  const auto& s = p.jacobianStructure();
  ASSERT_EQ(static_cast<size_t>(e.jac_values.size()), s.size());
  for (size_t k = 0; k < s.size(); ++k) J(s[k].first, s[k].second) += e.jac_values[k];
  // The formation rows (one per element and follower) must see an obstacle at this point, or
  // the comparison would not exercise them: below safety + reach (1.2 m) the row is not constant.
  ASSERT_EQ(p.numFormationConstraints(), 6 * 4);
  EXPECT_LT(e.g.segment(p.formationConstraintIndex(), p.numFormationConstraints()).minCoeff(), 1.0);
  auto g = [&](const Eigen::VectorXd& v) {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return q.g;
  };
  EXPECT_TRUE(compareMatrices(J, numericJacobian(g, x, 1e-6), 2e-5, Tol::Relative));
}

TEST(LeaderProblem, ManeuverMakesHoverTime) {
  LeaderFixture fx;
  LeaderProblem p(fx.setup());
  Eigen::VectorXd x = someX();
  for (int j = 0; j < 6; ++j) x[5 * j + kAlpha] = 0.0;
  const double t0 = p.terms(x).time;
  x[5 * 3 + kAlpha] = M_PI / 2;
  const double t1 = p.terms(x).time;
  // Hover: decelerate from 0.8 at a_max = 1, migrate 0.5 s, accelerate to 0.7: 2.0 s, times the
  // smooth maneuver indicator s(π/2) = 0.99899.
  const double s = LeaderProblem::maneuverIndicator(M_PI / 2);
  EXPECT_NEAR(s, 0.999, 1e-3);
  EXPECT_NEAR(t1 - t0, s * ((0.8 + 0.7) / 1.0 + 0.5), 1e-12);
}

}  // namespace
}  // namespace vleader
