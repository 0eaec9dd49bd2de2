#include "vleader/planner/follower_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "compare.hpp"
#include "vleader/planner/kinematics.hpp"
#include "vleader/scene/distance_field.hpp"

namespace vleader {
namespace {

using test::compareMatrices;
using test::numericJacobian;
using test::Tol;

constexpr int kN = 4;

// A box and a sphere within the detection distance of the samples and two other robots close to
// the element ends, so every penalty point and every constraint block is non-trivial.
struct Fixture {
  DistanceField field{
      {makeBox("wall", {1.0, 0.75, 1.0}, {0.6, 0.3, 1.0}, 0.2), makeSphere("ball", {0.6, -0.7, 1.2}, 0.2)}};
  FollowerProblemSetup setup() const {
    FollowerProblemSetup s;
    s.start = Pose{{0.0, 0.0, 1.0}, 0.1};
    s.current = {0.0, 0.5, 0.0, 0.1, 0.25};
    s.horizon = kN;
    s.dt = 0.25;
    s.samples_per_element = 3;
    s.field = &field;
    for (int k = 1; k <= kN; ++k) {
      s.desired.emplace_back(0.18 * k, 0.1, 1.05);
      s.reference.push_back({0.0, 0.7, 0.0, 0.0, 0.25});
    }
    s.others.resize(2);
    for (int k = 1; k <= kN; ++k) {
      s.others[0].emplace_back(0.15 * k, 0.45, 1.0);
      s.others[1].emplace_back(0.2 * k - 0.1, -0.35, 1.1);
    }
    s.settings.detection_distance = 1.0;
    s.settings.max_deviation = 0.5;
    s.settings.weights.curvature = 0.7;
    s.settings.weights.control = 0.3;
    return s;
  }
};

// Speeds that change by ~accel·Δt between elements, so the acceleration rows are near their bound.
Eigen::VectorXd someX(double omega_scale = 1.0) {
  Eigen::VectorXd x(3 * kN);
  x << 0.7, 0.05, 0.3 * omega_scale, 0.9, -0.1, -0.4 * omega_scale, 0.75, 0.1, 0.2 * omega_scale, 0.8, 0.0,
      -0.3 * omega_scale;
  return x;
}

Eigen::MatrixXd denseJacobian(const FollowerProblem& p, const NlpEvaluation& e) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  const auto& s = p.jacobianStructure();
  for (size_t k = 0; k < s.size(); ++k) J(s[k].first, s[k].second) += e.jac_values[k];
  return J;
}

void checkDerivatives(const FollowerProblem& p, const Eigen::VectorXd& x) {
  NlpEvaluation e;
  p.evaluate(x, true, e);
  ASSERT_EQ(static_cast<size_t>(e.jac_values.size()), p.jacobianStructure().size());
  auto f = [&](const Eigen::VectorXd& v) {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return Eigen::VectorXd::Constant(1, q.f);
  };
  auto g = [&](const Eigen::VectorXd& v) {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return q.g;
  };
  // central differences with h = 1e-6; the terms are of size ~1–10.
  EXPECT_TRUE(compareMatrices(e.grad.transpose(), numericJacobian(f, x, 1e-6), 2e-5, Tol::Relative));
  EXPECT_TRUE(compareMatrices(denseJacobian(p, e), numericJacobian(g, x, 1e-6), 2e-5, Tol::Relative));
}

TEST(FollowerProblem, Layout) {
  Fixture fx;
  FollowerProblem p(fx.setup());
  EXPECT_EQ(p.numVariables(), 3 * kN);
  // N·K obstacle + 2 robots · N separation + N deviation + 6N acceleration rows.
  EXPECT_EQ(p.numConstraints(), kN * 3 + 2 * kN + kN + 6 * kN);
  const Eigen::VectorXd x = someX();
  const auto el = p.elements(x);
  ASSERT_EQ(el.size(), static_cast<size_t>(kN));
  EXPECT_DOUBLE_EQ(el[1].vt, 0.9);
  EXPECT_DOUBLE_EQ(el[1].vn, -0.1);
  EXPECT_DOUBLE_EQ(el[1].omega, -0.4);
  EXPECT_DOUBLE_EQ(el[1].dt, 0.25);
  EXPECT_DOUBLE_EQ(el[1].alpha, 0.0);
  EXPECT_TRUE(compareMatrices(p.pack(el), x, 0.0));
  Eigen::VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  EXPECT_EQ(xu[0], fx.setup().limits.vt_max);
  EXPECT_EQ(xl[1], -fx.setup().limits.vn_max);
  EXPECT_EQ(xu[2], fx.setup().limits.omega_max);
}

TEST(FollowerProblem, TestPointExercisesEveryTermAndRow) {
  Fixture fx;
  FollowerProblem p(fx.setup());
  const Eigen::VectorXd x = someX();
  const FollowerTerms t = p.terms(x);
  EXPECT_GT(t.obstacle, 0.0);
  EXPECT_GT(t.formation, 0.0);
  EXPECT_GT(t.curvature, 0.0);
  EXPECT_GT(t.control, 0.0);
  NlpEvaluation e;
  p.evaluate(x, false, e);
  EXPECT_NEAR(t.total, e.f, 1e-12);
  // Each obstacle row has a finite clearance, and some acceleration row is within 0.1 of its bound.
  for (int s = 0; s < 3 * kN; ++s) EXPECT_LT(e.g[s], 1.0) << s;
  const Eigen::VectorXd acc = e.g.tail(6 * kN);
  EXPECT_LT(acc.minCoeff(), 0.1);
}

TEST(FollowerProblem, ObjectiveAndConstraintDerivativesMatchFiniteDifferences) {
  Fixture fx;
  FollowerProblem p(fx.setup());
  checkDerivatives(p, someX());
}

TEST(FollowerProblem, DerivativesMatchFiniteDifferencesNearStraightFlight) {
  Fixture fx;
  FollowerProblem p(fx.setup());
  checkDerivatives(p, someX(1e-7));  // S(φ), C(φ) series and the smoothed |ω| near ω = 0
}

TEST(FollowerProblem, TermsAreUnweightedAndSumToTheWeightedTotal) {
  Fixture fx;
  const FollowerProblemSetup s = fx.setup();
  FollowerProblem p(s);
  const FollowerTerms t = p.terms(someX());
  const auto& W = s.settings.weights;
  EXPECT_NEAR(
      t.total,
      W.obstacle * t.obstacle + W.formation * t.formation + W.curvature * t.curvature + W.control * t.control,
      1e-12);
}

// A straight leader at 0.5 m/s along +X; the follower's desired positions are on that line.
FollowerProblemSetup straightSetup(const DistanceField* field, double lateral_offset) {
  FollowerProblemSetup s;
  s.horizon = 6;
  s.dt = 0.25;
  s.start = Pose{{0.0, lateral_offset, 1.0}, 0.0};
  s.current = {0.0, 0.5, 0.0, 0.0, 0.25};
  s.field = field;
  for (int k = 1; k <= s.horizon; ++k) {
    s.desired.emplace_back(0.5 * 0.25 * k, 0.0, 1.0);
    s.reference.push_back({0.0, 0.5, 0.0, 0.0, 0.25});
  }
  return s;
}

Eigen::VectorXd referenceX(const FollowerProblem& p) { return p.pack(p.setup().reference); }

// Another robot flying alongside, 0.4 m to the left.
FollowerProblemSetup withNeighbourOnTheLeft(FollowerProblemSetup s) {
  s.others.resize(1);
  for (int k = 1; k <= s.horizon; ++k) s.others[0].emplace_back(0.5 * 0.25 * k, 0.4, 1.0);
  return s;
}

TEST(FollowerProblem, SolveReturnsTowardsTheDesiredPositions) {
  const DistanceField empty{{}};
  FollowerProblem p(straightSetup(&empty, 0.3));
  const Eigen::VectorXd x0 = referenceX(p);
  NlpSolver solver;
  const SolveSummary r = solver.solve(p, x0);
  ASSERT_TRUE(usable(r.status)) << r.message;
  EXPECT_LT(r.max_violation, 1e-6);
  const double before = p.terms(x0).formation, after = p.terms(r.x).formation;
  EXPECT_LT(after, 0.5 * before) << "before " << before << " after " << after;
  // The last element end is closer to its desired position than the start was (0.3 m).
  const Pose end = endPose(p.setup().start, p.elements(r.x), MigrationModel{}, false);
  EXPECT_LT((end.position - p.setup().desired.back()).norm(), 0.3);
}

TEST(FollowerProblem, SolveKeepsClearanceAndSeparation) {
  // A ball the straight flight would graze (robot sphere inside it) and another robot flying
  // alongside on the left; passing above needs ~0.25 m of the 0.5 m allowed deviation.
  const DistanceField field{{makeSphere("ball", {0.65, 0.0, 0.8}, 0.1)}};
  const FollowerProblemSetup s = withNeighbourOnTheLeft(straightSetup(&field, 0.0));
  FollowerProblem p(s);
  NlpEvaluation e0;
  p.evaluate(referenceX(p), false, e0);
  ASSERT_LT(e0.g.head(6 * s.samples_per_element).minCoeff(), 0.0) << "the straight line must hit the ball";

  NlpSolver solver;
  const SolveSummary r = solver.solve(p, referenceX(p));
  ASSERT_TRUE(usable(r.status)) << r.message;
  // Clearance at every obstacle sample, checked with a direct query, not the constraint rows.
  SamplingOptions so;
  so.samples_per_element = s.samples_per_element;
  so.include_start = false;
  so.jacobian = false;
  so.migrations = false;
  const auto traj = sampleTrajectory(s.start, p.elements(r.x), MigrationModel{}, so);
  for (size_t i = 0; i < traj.poses.size(); ++i)
    EXPECT_GE(field.query(traj.poses[i].position, s.robot_radius).distance, s.safety_distance - 1e-6) << i;
  for (int k = 0; k < s.horizon; ++k) {
    const Eigen::Vector3d P = traj.poses[(k + 1) * s.samples_per_element - 1].position;
    EXPECT_GE((P - s.others[0][k]).norm(), s.min_separation - 1e-6) << k;
    EXPECT_LE((P - s.desired[k]).norm(), s.settings.max_deviation + 1e-6) << k;
  }
}

TEST(FollowerProblem, RejectsMismatchedInputs) {
  const DistanceField empty{{}};
  FollowerProblemSetup s = straightSetup(&empty, 0.0);
  s.desired.pop_back();
  EXPECT_THROW(FollowerProblem{s}, std::invalid_argument);
}

}  // namespace
// The closed loop solves follower steps with SLSQP; Ipopt must find the same optimum (both are
// local methods started from the same point on a problem whose only non-convexity here is the
// ball, so the costs agree to the solvers' tolerances: 1e-3 relative is loose for both).
TEST(FollowerProblem, SqpAndIpoptAgreeOnTheStepsOptimum) {
  const DistanceField field{{makeSphere("ball", {0.65, 0.0, 0.8}, 0.1)}};
  FollowerProblem p(withNeighbourOnTheLeft(straightSetup(&field, 0.1)));
  NlpSolverOptions o;
  o.tolerance = 1e-8;
  NlpSolver ipopt(o);
  o.algorithm = NlpAlgorithm::Slsqp;
  NlpSolver sqp(o);
  const SolveSummary a = ipopt.solve(p, referenceX(p)), b = sqp.solve(p, referenceX(p));
  ASSERT_TRUE(usable(a.status)) << a.message;
  ASSERT_TRUE(usable(b.status)) << b.message;
  EXPECT_LT(b.max_violation, 1e-6);
  EXPECT_NEAR(b.cost, a.cost, 1e-3 * std::abs(a.cost)) << a.message << " / " << b.message;
  EXPECT_EQ(b.message.rfind("slsqp", 0), 0u) << "SLSQP itself solved it, no Ipopt retry: " << b.message;
}

}  // namespace vleader

namespace vleader {
namespace {

// Flight volume rows (follower_problem.cpp): per element end and axis, distance to the lower and
// the upper bound, against finite differences; the volume 1 m above the fixture's follower start
// makes the z rows the ones to check (x, y unbounded: far, constant rows).
TEST(FollowerProblem, VolumeRowsMatchFiniteDifferences) {
  Fixture fx;
  FollowerProblemSetup s = fx.setup();
  s.flight_volume.min.z() = 0.5;
  s.flight_volume.max.z() = 1.4;
  const FollowerProblem p(s);
  EXPECT_EQ(p.numConstraints(), kN * 3 + 2 * kN + kN + 6 * kN + 6 * kN);
  checkDerivatives(p, someX());
  NlpEvaluation e;
  p.evaluate(someX(), false, e);
  const Eigen::VectorXd v = e.g.tail(6 * kN);
  // z rows: z − (0.5 + 0.15) and (1.4 − 0.15) − z sum to the room between them at every element.
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(v[6 * j + 4] + v[6 * j + 5], 1.4 - 0.5 - 2 * 0.15, 1e-12);
}

// A non-finite point (a solver's NaN step) is never handed to a distance query, which would throw:
// the evaluation is NaN, and an SLSQP solve that meets one ends as a numerical failure, no exception.
TEST(FollowerProblem, NonFinitePointFailsTheSolveCleanly) {
  Fixture fx;
  const FollowerProblem p(fx.setup());
  Eigen::VectorXd x = someX();
  x[4] = std::numeric_limits<double>::quiet_NaN();
  NlpEvaluation e;
  EXPECT_NO_THROW(p.evaluate(x, true, e));
  EXPECT_TRUE(std::isnan(e.f));
  NlpSolverOptions o;
  o.algorithm = NlpAlgorithm::Slsqp;
  o.sqp_retry = false;
  NlpSolver solver(o);
  SolveSummary r;
  EXPECT_NO_THROW(r = solver.solve(p, x));
  EXPECT_EQ(r.status, SolveStatus::NumericalFailure);
}

}  // namespace
}  // namespace vleader
