// Every solver backend on problems with known answers: Hock–Schittkowski problem 71 (the classic
// test with an equality, an inequality and bounds; f* = 17.0140173 at x* = (1, 4.743, 3.821, 1.379))
// and a problem without a feasible point, which must come back as a reported status.

#include <gtest/gtest.h>

#include <cmath>

#include "vleader/planner/nlp.hpp"

namespace {

using namespace vleader;

class Hs071 : public NlpProblem {
 public:
  Hs071() {
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 4; ++c) structure_.emplace_back(r, c);
  }
  int numVariables() const override { return 4; }
  int numConstraints() const override { return 2; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl.setConstant(4, 1.0);
    xu.setConstant(4, 5.0);
    gl.resize(2);
    gu.resize(2);
    gl << 25.0, 40.0;
    gu << 2e19, 40.0;
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& o) const override {
    o.f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    o.g.resize(2);
    o.g << x[0] * x[1] * x[2] * x[3], x.squaredNorm();
    if (!deriv) return;
    o.grad.resize(4);
    o.grad << x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1, x[0] * (x[0] + x[1] + x[2]);
    o.jac_values.resize(8);
    o.jac_values << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2], 2 * x[0],
        2 * x[1], 2 * x[2], 2 * x[3];
  }

 private:
  std::vector<std::pair<int, int>> structure_;
};

// x ≥ 1 as a constraint row and x ≤ −1 as a bound: no feasible point.
class NoFeasiblePoint : public NlpProblem {
 public:
  int numVariables() const override { return 1; }
  int numConstraints() const override { return 1; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl.setConstant(1, -5.0);
    xu.setConstant(1, -1.0);
    gl.setConstant(1, 1.0);
    gu.setConstant(1, 2e19);
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& o) const override {
    o.f = x[0] * x[0];
    o.g.setConstant(1, x[0]);
    if (!deriv) return;
    o.grad.setConstant(1, 2 * x[0]);
    o.jac_values.setConstant(1, 1.0);
  }

 private:
  std::vector<std::pair<int, int>> structure_{{0, 0}};
};

class EverySolver : public ::testing::TestWithParam<NlpAlgorithm> {};

TEST_P(EverySolver, SolveHockSchittkowski71ToItsKnownOptimum) {
  NlpSolverOptions o;
  o.algorithm = GetParam();
  o.tolerance = 1e-10;
  NlpSolver solver(o);
  const Hs071 p;
  const SolveSummary s = solver.solve(p, Eigen::Vector4d(1.0, 5.0, 5.0, 1.0));
  ASSERT_TRUE(usable(s.status)) << s.message;
  // f* to 7 digits as published; both methods are asked for far more than that.
  EXPECT_NEAR(s.cost, 17.0140173, 1e-5);
  EXPECT_LE(s.max_violation, 1e-6);
  EXPECT_NEAR(s.x[0], 1.0, 1e-4);
}

TEST_P(EverySolver, AProblemWithoutAFeasiblePointIsAReportedFailure) {
  NlpSolverOptions o;
  o.algorithm = GetParam();
  o.max_iterations = 50;
  NlpSolver solver(o);
  const NoFeasiblePoint p;
  SolveSummary s;
  ASSERT_NO_THROW(s = solver.solve(p, Eigen::VectorXd::Constant(1, -2.0)));
  EXPECT_FALSE(usable(s.status)) << s.message;
  EXPECT_GT(s.max_violation, 1.0);  // the closest points are 2 away from each other
  EXPECT_FALSE(s.message.empty());
}

std::string algorithmName(const ::testing::TestParamInfo<NlpAlgorithm>& p) {
  switch (p.param) {
    case NlpAlgorithm::Slsqp:
      return "Slsqp";
    case NlpAlgorithm::Sqp:
      return "Sqp";
    default:
      return "Ipopt";
  }
}

INSTANTIATE_TEST_SUITE_P(Nlp, EverySolver,
                         ::testing::Values(NlpAlgorithm::InteriorPoint, NlpAlgorithm::Slsqp,
                                           NlpAlgorithm::Sqp),
                         algorithmName);

}  // namespace
