// The Goldfarb–Idnani QP solver of the SQP backend. A convex QP's solution is certified by its
// KKT conditions, so random problems are checked against them (stationarity, primal and dual
// feasibility, complementarity) rather than against another solver; plus hand-worked cases.

#include "dense_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

namespace {

using namespace vleader;
constexpr double kInf = 2e19;

// Largest KKT residual of a claimed solution (0 for an exact optimum).
double kktResidual(const DenseQp& qp, const DenseQpResult& r) {
  double worst = (qp.H * r.x + qp.g - qp.C.transpose() * r.y - r.z).lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd cx = qp.C * r.x;
  for (int i = 0; i < cx.size(); ++i) {
    worst = std::max({worst, qp.c_l[i] - cx[i], cx[i] - qp.c_u[i]});
    // y_i > 0 only at the lower bound, < 0 only at the upper bound.
    if (r.y[i] > 0) worst = std::max(worst, std::min(r.y[i], cx[i] - qp.c_l[i]));
    if (r.y[i] < 0) worst = std::max(worst, std::min(-r.y[i], qp.c_u[i] - cx[i]));
  }
  for (int j = 0; j < r.x.size(); ++j) {
    worst = std::max({worst, qp.x_l[j] - r.x[j], r.x[j] - qp.x_u[j]});
    if (r.z[j] > 0) worst = std::max(worst, std::min(r.z[j], r.x[j] - qp.x_l[j]));
    if (r.z[j] < 0) worst = std::max(worst, std::min(-r.z[j], qp.x_u[j] - r.x[j]));
  }
  return worst;
}

DenseQp randomQp(std::mt19937& rng, int n, int m, bool equalities) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  DenseQp qp;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return N(rng); });
  qp.H = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * N(rng); });
  qp.C = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return N(rng); });
  // Feasible by construction: every constraint holds at x_f.
  const Eigen::VectorXd xf = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.5 * N(rng); });
  const Eigen::VectorXd cf = qp.C * xf;
  qp.c_l.resize(m);
  qp.c_u.resize(m);
  for (int i = 0; i < m; ++i) {
    const double kind = U(rng);
    if (equalities && kind < 0.1) {
      qp.c_l[i] = qp.c_u[i] = cf[i];
    } else if (kind < 0.5) {
      qp.c_l[i] = cf[i] - U(rng);
      qp.c_u[i] = kInf;
    } else if (kind < 0.8) {
      qp.c_l[i] = -kInf;
      qp.c_u[i] = cf[i] + U(rng);
    } else {
      qp.c_l[i] = cf[i] - U(rng);
      qp.c_u[i] = cf[i] + 0.1 * U(rng);
    }
  }
  qp.x_l = xf.array() - 1.0;
  qp.x_u = xf.array() + 0.5;
  return qp;
}

TEST(DenseQp, RandomFeasibleProblemsMeetTheirKktConditions) {
  std::mt19937 rng(7);
  int active_total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 40, m = 1 + (trial * 7) % 90;
    const DenseQp qp = randomQp(rng, n, m, trial % 2 == 0);
    const DenseQpResult r = solveDenseQp(qp);
    ASSERT_EQ(r.status, DenseQpStatus::Optimal) << "trial " << trial;
    // Residuals of a backward-stable solve with condition numbers ~1e3: 1e-8 is ample.
    EXPECT_LE(kktResidual(qp, r), 1e-8) << "trial " << trial << " n " << n << " m " << m;
    active_total += (r.y.array() != 0).count() + (r.z.array() != 0).count();
  }
  EXPECT_GT(active_total, 100);  // the problems do exercise the active set
}

// A guess of the active bounds (the SQP hands in its last iteration's) is only a hint: right,
// partly wrong or all wrong, the solution is the QP's. Each random problem is solved without a
// guess, then with its own active bounds as the guess, with every bound's side flipped, and with
// random guesses; all must meet the KKT conditions and agree with the unguided solution (the
// strictly convex QP has one).
TEST(DenseQp, AGuessOfTheActiveBoundsNeverChangesTheSolution) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> side(-1, 1);
  int exact_guesses = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 30, m = 1 + (trial * 5) % 60;
    DenseQp qp = randomQp(rng, n, m, trial % 2 == 0);
    const DenseQpResult plain = solveDenseQp(qp);
    ASSERT_EQ(plain.status, DenseQpStatus::Optimal);
    std::vector<signed char> own(n), flipped(n), random(n);
    for (int j = 0; j < n; ++j) {
      own[j] = plain.z[j] > 0 ? -1 : (plain.z[j] < 0 ? 1 : 0);
      flipped[j] = static_cast<signed char>(-own[j]);
      random[j] = static_cast<signed char>(side(rng));
    }
    exact_guesses += std::count_if(own.begin(), own.end(), [](signed char c) { return c != 0; }) > 0;
    for (const auto& guess : {own, flipped, random}) {
      qp.bound_guess = guess;
      const DenseQpResult r = solveDenseQp(qp);
      ASSERT_EQ(r.status, DenseQpStatus::Optimal) << "trial " << trial;
      EXPECT_LE(kktResidual(qp, r), 1e-8) << "trial " << trial;
      // Two backward-stable solves of a problem with condition ~1e3: agreement to 1e-7.
      EXPECT_LE((r.x - plain.x).lpNorm<Eigen::Infinity>(), 1e-7) << "trial " << trial;
    }
    qp.bound_guess.clear();
  }
  EXPECT_GE(exact_guesses, 15);  // about half the problems have active bounds to guess (19 of 40)
}

// The same for a guess of the active rows, alone and with a guess of the bounds: the guessed
// rows' QP is solved directly and corrected a few times, and the dual method takes over when the
// guess stays wrong. The exact guess must be taken (the direct solve is what the guess is for):
// the result then says 0 dual steps.
TEST(DenseQp, AGuessOfTheActiveRowsNeverChangesTheSolution) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> side(-1, 1);
  int direct = 0, guessed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 30, m = 1 + (trial * 5) % 60;
    DenseQp qp = randomQp(rng, n, m, trial % 2 == 0);
    const DenseQpResult plain = solveDenseQp(qp);
    ASSERT_EQ(plain.status, DenseQpStatus::Optimal);
    std::vector<signed char> own(m), flipped(m), random(m), none(m, 0), bounds(n);
    for (int i = 0; i < m; ++i) {
      own[i] = plain.y[i] > 0 ? -1 : (plain.y[i] < 0 ? 1 : 0);
      flipped[i] = static_cast<signed char>(-own[i]);
      random[i] = static_cast<signed char>(side(rng));
    }
    for (int j = 0; j < n; ++j) bounds[j] = plain.z[j] > 0 ? -1 : (plain.z[j] < 0 ? 1 : 0);
    const bool rows_active = std::count_if(own.begin(), own.end(), [](signed char c) { return c != 0; }) > 0;
    const std::vector<std::vector<signed char>> guesses = {own, flipped, random, none};
    for (size_t gi = 0; gi < guesses.size(); ++gi) {
      for (bool with_bounds : {false, true}) {
        qp.row_guess = guesses[gi];
        qp.bound_guess = with_bounds ? bounds : std::vector<signed char>{};
        const DenseQpResult r = solveDenseQp(qp);
        ASSERT_EQ(r.status, DenseQpStatus::Optimal) << "trial " << trial;
        EXPECT_LE(kktResidual(qp, r), 1e-8) << "trial " << trial;
        EXPECT_LE((r.x - plain.x).lpNorm<Eigen::Infinity>(), 1e-7) << "trial " << trial;
        // The exact guess of rows and bounds: solved directly. (Without the bounds' guess a
        // problem with active bounds is the dual method's.)
        if (gi == 0 && with_bounds && rows_active) {
          ++guessed;
          direct += r.iterations == 0;
        }
      }
    }
  }
  EXPECT_GE(guessed, 15);
  // Dependent active rows (more than n, or a singular VᵀV) leave a few to the dual method.
  EXPECT_GE(direct, guessed * 9 / 10);
}

// min ½|x|² + gᵀx over two unbounded variables; the tests add their rows.
DenseQp twoVariables(const Eigen::Vector2d& g) {
  DenseQp qp;
  qp.H = Eigen::Matrix2d::Identity();
  qp.g = g;
  qp.x_l = Eigen::Vector2d::Constant(-kInf);
  qp.x_u = Eigen::Vector2d::Constant(kInf);
  return qp;
}

TEST(DenseQp, HandWorkedProjectionOntoAHalfPlane) {
  // min ½|x − (2, 2)|² s.t. x₁ + x₂ ≤ 2: the projection (1, 1), multiplier −2 on the upper side.
  DenseQp qp = twoVariables(Eigen::Vector2d(-2, -2));
  qp.C = Eigen::RowVector2d(1, 1);
  qp.c_l = Eigen::VectorXd::Constant(1, -kInf);
  qp.c_u = Eigen::VectorXd::Constant(1, 2.0);
  const DenseQpResult r = solveDenseQp(qp);
  ASSERT_EQ(r.status, DenseQpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.y[0], -1.0, 1e-12);  // H x + g = (−1, −1) = Cᵀ y
}

TEST(DenseQp, DegenerateActiveSetsAndRedundantEqualities) {
  // Three constraints through the optimum of a 2-variable problem (one is redundant), and an
  // equality given twice: the solver must not stall or call it infeasible.
  DenseQp qp = twoVariables(Eigen::Vector2d(-3, -3));
  qp.C.resize(5, 2);
  qp.C << 1, 0, 0, 1, 1, 1, 1, -1, 2, -2;
  qp.c_l = Eigen::VectorXd::Constant(5, -kInf);
  qp.c_u.resize(5);
  qp.c_u << 1, 1, 2, kInf, kInf;
  qp.c_l[3] = qp.c_u[3] = 0.0;  // x₁ = x₂ ...
  qp.c_l[4] = qp.c_u[4] = 0.0;  // ... twice
  const DenseQpResult r = solveDenseQp(qp);
  ASSERT_EQ(r.status, DenseQpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_LE(kktResidual(qp, r), 1e-10);
}

TEST(DenseQp, InfeasibleConstraintsAndANonConvexHessianAreReported) {
  DenseQp qp = twoVariables(Eigen::Vector2d::Zero());
  qp.C.resize(2, 2);
  qp.C << 1, 1, 1, 1;
  qp.c_l = Eigen::Vector2d(1.0, -kInf);
  qp.c_u = Eigen::Vector2d(kInf, 0.0);  // x₁ + x₂ ≥ 1 and ≤ 0
  EXPECT_EQ(solveDenseQp(qp).status, DenseQpStatus::Infeasible);
  qp.c_u[1] = kInf;
  qp.x_u = Eigen::Vector2d(0.2, 0.2);  // the bounds make x₁ + x₂ ≥ 1 impossible
  EXPECT_EQ(solveDenseQp(qp).status, DenseQpStatus::Infeasible);
  qp.H(1, 1) = -1.0;
  EXPECT_EQ(solveDenseQp(qp).status, DenseQpStatus::NotConvex);
}

}  // namespace
