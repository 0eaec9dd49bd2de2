// Each objective term and each constraint family of the leader problem (thesis 4.4, 5.3) against
// central finite differences on its own: one term weighted, the others at weight 0, or one
// family's rows. The fixture's point has obstacles within the detection distance, maneuvers in
// two elements and followers near the wall, so every term is active (each test checks that
// first: a term that is 0 there would pass whatever its derivative).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>

#include "compare.hpp"
#include "leader_fixture.hpp"
#include "vleader/planner/kinematics.hpp"

namespace vleader {
namespace {

using test::compareMatrices;
using test::LeaderFixture;
using test::numericJacobian;
using test::someX;
using test::Tol;

const double kStep = test::kCentralStep;  // also the relative tolerance
const double kTol = test::kCentralStep;

enum class Term { Obstacle, Curvature, Length, Time, Goal, Rotation, Smoothness };

LeaderProblemSetup onlyTerm(const LeaderFixture& fx, Term term, bool include_followers = true) {
  LeaderProblemSetup s = fx.setup();
  s.settings.include_followers = include_followers;
  auto& w = s.settings.weights;
  w.obstacle = w.curvature = w.length = w.time = w.goal = w.rotation = w.smoothness = 0.0;
  switch (term) {
    case Term::Obstacle: w.obstacle = 1.0; break;
    case Term::Curvature: w.curvature = 1.0; break;
    case Term::Length: w.length = 1.0; break;
    case Term::Time: w.time = 1.0; break;
    case Term::Goal: w.goal = 1.0; break;
    case Term::Rotation: w.rotation = 1.0; break;
    case Term::Smoothness: w.smoothness = 1.0; break;
  }
  return s;
}

// The objective's gradient against finite differences of the objective, for the one term.
void expectGradient(const LeaderProblem& p, const Eigen::VectorXd& x) {
  NlpEvaluation e;
  p.evaluate(x, true, e);
  ASSERT_GT(e.grad.cwiseAbs().maxCoeff(), 1e-3) << "the term must be active at the test point";
  auto f = [&](const Eigen::VectorXd& v) {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return Eigen::VectorXd::Constant(1, q.f);
  };
  EXPECT_TRUE(compareMatrices(e.grad.transpose(), numericJacobian(f, x, kStep), kTol, Tol::Relative));
}

// One term alone: the value it must exceed at the test point (active there), its gradient.
struct TermCase {
  const char* name;
  Term term;
  bool include_followers;
  double LeaderTerms::*value;
  double active_above;
};

void PrintTo(const TermCase& c, std::ostream* os) { *os << c.name; }

class LeaderTermGradient : public ::testing::TestWithParam<TermCase> {};

TEST_P(LeaderTermGradient, MatchesFiniteDifferences) {
  const TermCase& c = GetParam();
  LeaderFixture fx;
  const LeaderProblem p(onlyTerm(fx, c.term, c.include_followers));
  ASSERT_GT(p.terms(someX()).*c.value, c.active_above);
  expectGradient(p, someX());
}

// Time: the fixture's Δt sum is 5.45 s, its two maneuvers add their hover (> 1 s). Curvature:
// element 5 has ω = 1e-6, inside |ω|'s smoothing. Obstacle: once the leader's samples alone, once
// with the followers' positions (FollowersAddPenaltyPoints: they do add points there).
INSTANTIATE_TEST_SUITE_P(
    LeaderTerms, LeaderTermGradient,
    ::testing::Values(TermCase{"goal", Term::Goal, true, &LeaderTerms::goal, 0.1},
                      TermCase{"time_with_hover", Term::Time, true, &LeaderTerms::time, 6.45},
                      TermCase{"length", Term::Length, true, &LeaderTerms::length, 1.0},
                      TermCase{"curvature", Term::Curvature, true, &LeaderTerms::curvature, 0.1},
                      TermCase{"rotation", Term::Rotation, true, &LeaderTerms::rotation, 1.0},
                      TermCase{"obstacle_leader", Term::Obstacle, false, &LeaderTerms::obstacle, 0.0},
                      TermCase{"obstacle_followers", Term::Obstacle, true, &LeaderTerms::obstacle, 0.0}),
    [](const ::testing::TestParamInfo<TermCase>& param_info) { return std::string(param_info.param.name); });

TEST(LeaderTerms, FollowersAddPenaltyPoints) {
  LeaderFixture fx;
  const LeaderProblem with(onlyTerm(fx, Term::Obstacle, true)), without(onlyTerm(fx, Term::Obstacle, false));
  EXPECT_GT(with.terms(someX()).obstacle, without.terms(someX()).obstacle);
}

// Smoothness is not among LeaderTerms (a regulariser, not reported): its gradient alone.
TEST(LeaderTerms, SmoothnessGradient) {
  LeaderFixture fx;
  expectGradient(LeaderProblem(onlyTerm(fx, Term::Smoothness)), someX());
}

// Rows [first, first + count) of the constraint Jacobian against finite differences of g.
void expectRows(const LeaderProblem& p, const Eigen::VectorXd& x, int first, int count, const std::string& family) {
  ASSERT_GT(count, 0) << family;
  NlpEvaluation e;
  p.evaluate(x, true, e);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  const auto& s = p.jacobianStructure();
  for (size_t k = 0; k < s.size(); ++k) J(s[k].first, s[k].second) += e.jac_values[k];
  auto g = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    NlpEvaluation q;
    p.evaluate(v, false, q);
    return q.g.segment(first, count);
  };
  EXPECT_GT(J.middleRows(first, count).cwiseAbs().maxCoeff(), 1e-3) << family << " rows must depend on x";
  EXPECT_TRUE(compareMatrices(J.middleRows(first, count), numericJacobian(g, x, kStep), kTol, Tol::Relative))
      << family;
}

TEST(LeaderTerms, ObstacleRowsJacobian) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  NlpEvaluation e;
  p.evaluate(someX(), false, e);
  ASSERT_LT(e.g.head(p.numObstacleConstraints()).minCoeff(), 1.0) << "an obstacle within the detection distance";
  expectRows(p, someX(), 0, p.numObstacleConstraints(), "obstacle");
}

TEST(LeaderTerms, GoalRowsJacobian) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  expectRows(p, someX(), p.goalConstraintIndex(), 3, "goal");
}

TEST(LeaderTerms, AccelerationRowsJacobianWithTheManeuverRelaxation) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  expectRows(p, someX(), p.goalConstraintIndex() + 3, 6 * p.numElements(), "acceleration");
}

TEST(LeaderTerms, FormationRowsJacobian) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  NlpEvaluation e;
  p.evaluate(someX(), false, e);
  // Below safety + reach (1.2 m) a row is not the constant cap.
  ASSERT_LT(e.g.segment(p.formationConstraintIndex(), p.numFormationConstraints()).minCoeff(), 1.0);
  expectRows(p, someX(), p.formationConstraintIndex(), p.numFormationConstraints(), "formation");
}

}  // namespace
}  // namespace vleader

namespace vleader {
namespace {

// Flight volume rows (x, y, z of each element's end, leader_problem.cpp): exact chain-rule
// derivatives through the maneuvers of the fixture's point, and the values are the end points'
// coordinates (the rows are positions, so they can be checked against the sampled trajectory).
TEST(LeaderTerms, VolumeRowsJacobian) {
  LeaderFixture fx;
  LeaderProblemSetup s = fx.setup();
  s.flight_volume.min = Eigen::Vector3d(-20.0, -20.0, 0.0);
  s.flight_volume.max = Eigen::Vector3d(20.0, 20.0, 2.5);
  const LeaderProblem p(s);
  ASSERT_EQ(p.numVolumeConstraints(), 3 * p.numElements());
  NlpEvaluation e;
  p.evaluate(someX(), false, e);
  SamplingOptions so;
  so.samples_per_element = s.settings.samples_per_element;
  so.jacobian = false;
  const auto poses = sampleTrajectory(s.start, unpackElements(someX()), s.formation.migration, so).poses;
  for (int j = 0; j < p.numElements(); ++j)
    for (int a = 0; a < 3; ++a)  // 1e-12 m: the same arithmetic, only reordered
      EXPECT_NEAR(e.g[p.volumeConstraintIndex() + 3 * j + a],
                  poses[(j + 1) * s.settings.samples_per_element].position[a], 1e-9);
  expectRows(p, someX(), p.volumeConstraintIndex(), p.numVolumeConstraints(), "volume");
  // The bounds are the volume less the robot's radius and, in z, the followers' heights r above
  // and below the leader (thesis 4.5: a follower flies at the leader's z + r).
  double below = 0.0, above = 0.0;
  for (const auto& o : s.formation.offsets) {
    below = std::max(below, -o.r);
    above = std::max(above, o.r);
  }
  Eigen::VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  const int last = p.volumeConstraintIndex() + p.numVolumeConstraints() - 1;  // z of the last element
  EXPECT_DOUBLE_EQ(gl[last], 0.0 + s.robot_radius + below);
  EXPECT_DOUBLE_EQ(gu[last], 2.5 - s.robot_radius - above);
  EXPECT_DOUBLE_EQ(gl[last - 2], -20.0 + s.robot_radius);  // x
}

TEST(LeaderTerms, NoVolumeRowsWithoutAFlightVolume) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  EXPECT_EQ(p.numVolumeConstraints(), 0);
}

// A point whose trajectory is not finite is not queried (distance queries throw on one): NaN
// values, which every backend treats as a failed point.
TEST(LeaderTerms, NonFinitePointGivesNaNNotAnException) {
  LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  Eigen::VectorXd x = someX();
  x[1] = std::numeric_limits<double>::quiet_NaN();
  NlpEvaluation e;
  EXPECT_NO_THROW(p.evaluate(x, true, e));
  EXPECT_TRUE(std::isnan(e.f));
}

}  // namespace
}  // namespace vleader
