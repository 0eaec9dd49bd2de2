// LeaderProblem::lagrangianHessian against central differences of the exact Lagrangian gradient
// σ∇f + Jᵀλ (evaluate with derivatives), with random multipliers, on the shipped scenarios set up
// the way `vleader plan` does (bench/bench_leader.cpp's corridor) and on the test fixture.
//
// Step and tolerance: column k of the reference is (∇L(x + h e_k) − ∇L(x − h e_k))/2h, h = 1e-6.
// Its error is h²/6 · ∂³L (truncation) plus δ/h for noise δ in the evaluated gradient.
//  - Truncation: the sharpest term is the rotation penalty's funnel at α = 0 (scale 1/b = 1e-3 rad,
//    pen'' = b² − 3b⁴α² + …): relative error (bh)² = 1e-6 on entries of ~1e8, seen exactly so;
//    elsewhere (soft minima with k = 40, the smooth maximum) below 1e-8 relative.
//  - Noise: the evaluation's own first derivatives use sincTerms' closed forms above |φ| = 1e-3,
//    where (φ cos φ − sin φ)/φ² cancels to ε/φ² ≈ 3e-11 relative; a sample with φ = ωτ just
//    above 1e-3 (rotation_maneuver's element 16) gives 1.4e-5 relative in its (ω, Δt) entries at
//    h = 1e-6, growing as 1/h (4.5e-5 at h = 3e-7): noise of the reference, not of the Hessian.
// Entries are compared per column relative to 1 + the column's largest entry (the Hessian's scale
// there): 5e-5 is 3.5× the worst noise seen and far below a dropped or wrong term (O(1) relative).
// The points are the initial guesses moved by a small random step (general position: no control
// exactly 0, no sample on a feature boundary of a distance).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "vleader/planner/kinematics.hpp"
#include "vleader/planner/leader_problem.hpp"
#include "vleader/scenarios/scenario_loader.hpp"
#include "vleader/scenarios/scenario_setup.hpp"
#include "vleader/scene/distance_field.hpp"
#include "leader_fixture.hpp"

namespace vleader {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 5e-5;

// A scenario as `vleader plan` sets its leader problem up (bench/bench_leader.cpp's Corridor).
struct ScenarioProblem {
  explicit ScenarioProblem(const std::string& file)
      : s(loadScenario(std::string(VLEADER_SCENARIOS_DIR) + "/" + file)), field(s.obstacles),
        formation(scenarioFormation(s)) {
    initial = scenarioInitialTrajectory(s, formation, field, &M);
    setup = scenarioLeaderSetup(s, formation, field, M);
    setup.alpha_free.resize(initial.size());
    for (size_t j = 0; j < initial.size(); ++j) setup.alpha_free[j] = std::abs(initial[j].alpha) > 0.05;
  }
  Scenario s;
  DistanceField field;
  FormationGeometry formation;
  int M = 0;
  std::vector<ControlElement> initial;
  LeaderProblemSetup setup;
};

Eigen::VectorXd lagrangianGradient(const LeaderProblem& p, const Eigen::VectorXd& x, double sigma,
                                   const Eigen::VectorXd& lambda) {
  NlpEvaluation e;
  p.evaluate(x, true, e);
  Eigen::VectorXd g = sigma * e.grad;
  const auto& st = p.jacobianStructure();
  for (size_t k = 0; k < st.size(); ++k) g[st[k].second] += lambda[st[k].first] * e.jac_values[k];
  return g;
}

// The largest column-relative difference between the Hessian and the differences of the gradient.
double hessianError(const LeaderProblem& p, const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                    std::string* where) {
  Eigen::MatrixXd H;
  EXPECT_TRUE(p.lagrangianHessian(x, sigma, lambda, H));
  const int n = p.numVariables();
  EXPECT_EQ(H.rows(), n);
  EXPECT_EQ((H - H.transpose()).cwiseAbs().maxCoeff(), 0.0) << "both triangles, symmetric";
  double worst = 0.0;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += kStep;
    xm[k] -= kStep;
    const Eigen::VectorXd fd =
        (lagrangianGradient(p, xp, sigma, lambda) - lagrangianGradient(p, xm, sigma, lambda)) / (2 * kStep);
    const double scale = 1.0 + std::max(fd.cwiseAbs().maxCoeff(), H.col(k).cwiseAbs().maxCoeff());
    Eigen::Index i = 0;
    const double err = (H.col(k) - fd).cwiseAbs().maxCoeff(&i) / scale;
    if (err > worst) {
      worst = err;
      if (where)
        *where = "H(" + std::to_string(i) + ", " + std::to_string(k) + ") = " + std::to_string(H(i, k)) +
                 ", differences " + std::to_string(fd[i]);
    }
  }
  return worst;
}

// The initial guess moved by a small random step within the bounds (α only where it is free).
Eigen::VectorXd generalPoint(const LeaderProblem& p, const Eigen::VectorXd& x0, unsigned seed) {
  Eigen::VectorXd xl, xu, gl, gu;
  p.bounds(xl, xu, gl, gu);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = x0;
  for (int k = 0; k < x.size(); ++k) {
    if (xu[k] == xl[k]) continue;
    x[k] = std::clamp(x[k] + 0.02 * u(rng) * (1.0 + std::abs(x[k])), xl[k] + 1e-3, xu[k] - 1e-3);
  }
  return x;
}

// Every group of rows alone (multipliers in [−1, 1] on it, σ = 0), the objective alone, then all.
void checkGroups(const LeaderProblem& p, const Eigen::VectorXd& x, unsigned seed) {
  const int m = p.numConstraints();
  struct Group {
    const char* name;
    int first, count;
  };
  const Group groups[] = {{"obstacle rows", 0, p.numObstacleConstraints()},
                          {"goal rows", p.goalConstraintIndex(), 3},
                          {"acceleration rows", p.goalConstraintIndex() + 3, 6 * p.numElements()},
                          {"formation rows", p.formationConstraintIndex(), p.numFormationConstraints()},
                          {"volume rows", p.volumeConstraintIndex(), p.numVolumeConstraints()}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd all(m);
  for (int i = 0; i < m; ++i) all[i] = u(rng);
  std::string where;
  EXPECT_LT(hessianError(p, x, 1.0, Eigen::VectorXd::Zero(m), &where), kTolerance) << "objective: " << where;
  for (const Group& g : groups) {
    if (g.count == 0) continue;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
    lambda.segment(g.first, g.count) = all.segment(g.first, g.count);
    EXPECT_LT(hessianError(p, x, 0.0, lambda, &where), kTolerance) << g.name << ": " << where;
  }
  EXPECT_LT(hessianError(p, x, 0.7, all, &where), kTolerance) << "the whole Lagrangian: " << where;
}

// What a scenario's test point must exercise, or the comparison would not test those parts.
struct Expect {
  bool obstacle_rows = true, formation_rows = false, volume_rows = false, maneuvers = false;
};

// `margin`: the candidate margin of the rows (LeaderProblem's; the planner's is 1 m). The office's
// initial path keeps more than that from every wall, so its test widens it: its rows then see the
// imported hulls' faces, edges and corners.
void checkScenario(const std::string& file, unsigned seed, Expect expect, double margin = 1.0) {
  const ScenarioProblem sp(file);
  const LeaderProblem p(sp.setup, sp.initial, margin);
  const Eigen::VectorXd x = generalPoint(p, packElements(sp.initial), seed);
  EXPECT_GT(p.terms(x).obstacle, 0.0) << file << ": the obstacle term must be active";
  // Braced: a gtest assertion is an if-else of its own.
  if (expect.obstacle_rows) {
    EXPECT_GT(p.numObstacleConstraints(), 0) << file;
  }
  if (expect.formation_rows) {
    EXPECT_GT(p.numFormationConstraints(), 0) << file;
  }
  if (expect.volume_rows) {
    EXPECT_GT(p.numVolumeConstraints(), 0) << file;
  }
  if (expect.maneuvers) {
    int maneuvers = 0;
    for (int j = 0; j < p.numElements(); ++j) maneuvers += std::abs(x[kElementVars * j + kAlpha]) > 0.05;
    EXPECT_GT(maneuvers, 0) << file;
  }
  checkGroups(p, x, seed);
}

TEST(LeaderHessian, FixtureWithManeuversAndFormationRows) {
  const test::LeaderFixture fx;
  const LeaderProblem p(fx.setup());
  ASSERT_GT(p.numFormationConstraints(), 0);
  checkGroups(p, test::someX(), 3);
}

TEST(LeaderHessian, Corridor) { checkScenario("corridor.yaml", 1, {}); }
TEST(LeaderHessian, RotationManeuver) { checkScenario("rotation_maneuver.yaml", 2, {true, true, false, true}); }
TEST(LeaderHessian, LargeFormationRows) { checkScenario("large_formation.yaml", 4, {true, true, false, true}); }
TEST(LeaderHessian, OfficeHulls) { checkScenario("office.yaml", 5, {}, 3.0); }
TEST(LeaderHessian, OfficeDoorFlightVolume) { checkScenario("office_door.yaml", 6, {true, false, true, false}); }

}  // namespace
}  // namespace vleader
