// Each objective term and each constraint family of the leader problem (thesis 4.4, 5.3) against
// central finite differences on its own: one term weighted, the others at weight 0, or one
// family's rows. The fixture's point has obstacles within the detection distance, maneuvers in
// two elements and followers near the wall, so every term is active (each test checks that
// first: a term that is 0 there would pass whatever its derivative).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <string>

#include "compare.hpp"
#include "leader_fixture.hpp"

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
