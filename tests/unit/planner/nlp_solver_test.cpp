// Every solver backend on problems with known answers: Hock–Schittkowski problem 71 (the classic
// test with an equality, an inequality and bounds; f* = 17.0140173 at x* = (1, 4.743, 3.821, 1.379))
// and a problem without a feasible point, which must come back as a reported status.

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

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

// A problem with two variables and no constraint rows (m = 0): only bounds, ±2e19 for none.
class TwoVariablesNoRows : public NlpProblem {
 public:
  explicit TwoVariablesNoRows(Eigen::Vector2d upper = Eigen::Vector2d::Constant(2e19)) : upper_(upper) {}
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 0; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl.setConstant(2, -2e19);
    xu = upper_;
    gl.resize(0);
    gu.resize(0);
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& o) const override {
    Eigen::Vector2d grad;
    o.f = value(x, grad);
    o.g.resize(0);
    if (!deriv) return;
    o.grad = grad;
    o.jac_values.resize(0);
  }

 protected:
  virtual double value(const Eigen::VectorXd& x, Eigen::Vector2d& grad) const = 0;

 private:
  Eigen::Vector2d upper_;
  std::vector<std::pair<int, int>> structure_;
};

// Rosenbrock's function, bounded below in x1 so that the bound is active at the optimum:
// min 100 (x2 − x1²)² + (1 − x1)²  s.t.  x1 ≤ 0.5 — no constraint rows (m = 0). At the optimum
// x1 = 0.5, x2 = 0.25 (x2 free, so x2 = x1²), f* = 0.25, with the bound's multiplier
// −∂f/∂x1 = −(−400 x1 (x2 − x1²) − 2 (1 − x1)) = −1 (upper bound active).
class BoundedRosenbrock : public TwoVariablesNoRows {
 public:
  BoundedRosenbrock() : TwoVariablesNoRows(Eigen::Vector2d(0.5, 2e19)) {}

 protected:
  double value(const Eigen::VectorXd& x, Eigen::Vector2d& grad) const override {
    const double a = x[1] - x[0] * x[0], b = 1.0 - x[0];
    grad << -400.0 * x[0] * a - 2.0 * b, 200.0 * a;
    return 100.0 * a * a + b * b;
  }
};

// f = ½ Σ c_i x_i² with c = (1, 100): unconstrained, stationary only at 0, badly scaled.
class IllScaledQuadratic : public TwoVariablesNoRows {
 protected:
  double value(const Eigen::VectorXd& x, Eigen::Vector2d& grad) const override {
    grad << x[0], 100.0 * x[1];
    return 0.5 * (x[0] * x[0] + 100.0 * x[1] * x[1]);
  }
};

TEST(SqpKktTest, AStationaryStartIsSuccessAtOnce) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  NlpSolver solver(o);
  const BoundedRosenbrock p;
  const SolveSummary s = solver.solve(p, Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(s.status, SolveStatus::Success) << s.message;
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.stopped_by, "kkt");
  EXPECT_LE(s.kkt.stationarity, 1e-12);  // exact: ∇f = (−1, 0) balanced by the bound alone
}

// A quasi-Newton matrix 10⁸ times too stiff makes the steps (and the predicted decrease |∇fᵀd|,
// the old stopping test) tiny far from the optimum; the KKT test measures ∇f − Jᵀy − z = B d and
// must not call such a point a solution.
TEST(SqpKktTest, ATinyStepFarFromTheOptimumIsNotSuccess) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  o.max_iterations = 2;
  o.sqp_retry = false;
  NlpSolver solver(o);
  const IllScaledQuadratic p;
  const SolveSummary s = solver.solve(p, WarmStart{Eigen::Vector2d(3.0, 1.0), 1e8 * Eigen::Matrix2d::Identity()});
  EXPECT_FALSE(usable(s.status)) << s.message;
  EXPECT_GT(s.kkt.stationarity, 0.5);  // |∇f − 0| / |∇f| = 1 at any non-stationary point
  EXPECT_EQ(s.stopped_by, "iteration cap");
}

TEST(SqpKktTest, SuccessMeansTheResidualsAreWithinTolerance) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  o.tolerance = 1e-8;
  NlpSolver solver(o);
  const Hs071 p;
  const SolveSummary s = solver.solve(p, Eigen::Vector4d(1.0, 5.0, 5.0, 1.0));
  ASSERT_EQ(s.status, SolveStatus::Success) << s.message;
  EXPECT_LE(s.kkt.stationarity, 1e-8);
  EXPECT_LE(s.kkt.complementarity, 1e-8);
  EXPECT_LE(s.kkt.feasibility, o.constraint_tolerance);
  EXPECT_NEAR(s.cost, 17.0140173, 1e-6);
}

// The Maratos effect (Nocedal & Wright, example 15.4): min 2(x1² + x2² − 1) − x1 on the unit
// circle x1² + x2² = 1; x* = (1, 0), λ* = 3/2, and the Lagrangian's Hessian is I everywhere. From
// a point of the circle the exact Newton step (B = I) heads for x* but leaves the circle by |d|²,
// which raises the L1 merit: without a second-order correction every full step is rejected and the
// line search crawls along the circle (each backtrack halves the step); with it, steps are full
// and convergence is fast.
class CircleMaratos : public NlpProblem {
 public:
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 1; }
  void bounds(Eigen::VectorXd& xl, Eigen::VectorXd& xu, Eigen::VectorXd& gl,
              Eigen::VectorXd& gu) const override {
    xl.setConstant(2, -2e19);
    xu.setConstant(2, 2e19);
    gl.setZero(1);
    gu.setZero(1);
  }
  const std::vector<std::pair<int, int>>& jacobianStructure() const override { return structure_; }
  void evaluate(const Eigen::VectorXd& x, bool deriv, NlpEvaluation& o) const override {
    const double c = x.squaredNorm() - 1.0;
    o.f = 2.0 * c - x[0];
    o.g.setConstant(1, c);
    if (!deriv) return;
    o.grad = Eigen::Vector2d(4.0 * x[0] - 1.0, 4.0 * x[1]);
    o.jac_values = Eigen::Vector2d(2.0 * x[0], 2.0 * x[1]);
  }

 private:
  std::vector<std::pair<int, int>> structure_{{0, 0}, {0, 1}};
};

TEST(SqpSecondOrderCorrection, TakesFullStepsAlongACurvedConstraint) {
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Sqp;
  o.tolerance = 1e-10;
  o.sqp_retry = false;
  NlpSolver solver(o);
  const CircleMaratos p;
  const double theta = 1.0;  // 57° round the circle from x*
  const SolveSummary s =
      solver.solve(p, WarmStart{Eigen::Vector2d(std::cos(theta), std::sin(theta)), Eigen::Matrix2d::Identity()});
  ASSERT_EQ(s.status, SolveStatus::Success) << s.message;
  EXPECT_NEAR(s.x[0], 1.0, 1e-8);
  EXPECT_NEAR(s.x[1], 0.0, 1e-8);
  EXPECT_LE(s.iterations, 8) << s.message;
}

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

// m = 0: only bounds (once crashed vleader's SQP on an empty violation vector).
TEST_P(EverySolver, SolveAProblemWithoutConstraintRows) {
  NlpSolverOptions o;
  o.algorithm = GetParam();
  o.tolerance = 1e-10;
  NlpSolver solver(o);
  const BoundedRosenbrock p;
  const SolveSummary s = solver.solve(p, Eigen::Vector2d(-1.2, 1.0));  // the classic start
  ASSERT_TRUE(usable(s.status)) << s.message;
  EXPECT_NEAR(s.cost, 0.25, 1e-6);
  EXPECT_NEAR(s.x[0], 0.5, 1e-5);
  EXPECT_NEAR(s.x[1], 0.25, 1e-4);  // f is flat in x2 to first order: 100 (x2 − ¼)² ~ 1e-6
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

// One NlpSolver per thread is the rule for every backend, Ipopt included: MUMPS keeps global
// state, so Ipopt's solves take a process-wide lock. Four threads solving HS71 many times each
// (three Ipopts and vleader's SQP side by side) get the serial answer every time and never
// crash (without the lock, MUMPS aborted in dmumps_load.F in two runs of three).
TEST(SolversInThreads, IpoptAndSqpSolveSideBySideAsTheyDoAlone) {
  const Hs071 p;
  const Eigen::Vector4d x0(1.0, 5.0, 5.0, 1.0);
  std::vector<double> alone;
  for (NlpAlgorithm a : {NlpAlgorithm::InteriorPoint, NlpAlgorithm::Sqp}) {
    NlpSolverOptions o;
    o.algorithm = a;
    alone.push_back(NlpSolver(o).solve(p, x0).cost);
  }
  std::vector<std::vector<double>> costs(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t]() {
      NlpSolverOptions o;
      o.algorithm = t < 3 ? NlpAlgorithm::InteriorPoint : NlpAlgorithm::Sqp;  // three Ipopts at once
      NlpSolver solver(o);
      for (int k = 0; k < 25; ++k) costs[t].push_back(solver.solve(p, x0).cost);
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t)
    for (double c : costs[t]) EXPECT_EQ(c, alone[t < 3 ? 0 : 1]) << "thread " << t;  // same bits: same arithmetic
}

}  // namespace
