// The quasi-Newton matrix carried between leader MPC steps (hessian_shift.hpp): blocks follow
// their elements the way shiftExtendedVector moves them, the result stays symmetric positive
// definite, and the shift with no variable element left (a hover appended) reads nothing past
// the old matrix (the AddressSanitizer found that once).

#include "hessian_shift.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace {

using namespace vleader;
constexpr int kV = 5;  // variables per element

Eigen::MatrixXd randomSpd(int elements, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  const int n = kV * elements;
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return N(rng); });
  return A * A.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

bool spd(const Eigen::MatrixXd& h) {
  return h.isApprox(h.transpose()) && Eigen::LLT<Eigen::MatrixXd>(h).info() == Eigen::Success;
}

TEST(HessianShift, SameLengthMovesTheFixedPartUpAndKeepsTheVariablePart) {
  const int N = 3, E = 7;
  const Eigen::MatrixXd old = randomSpd(E, 1);
  const Eigen::MatrixXd h = shiftedHessian(old, N, E, N);
  ASSERT_EQ(h.rows(), kV * E);
  EXPECT_TRUE(spd(h));
  // New element 0 is old element 1; new N−1 (the new last fixed one) is old N; new N+1 is old N+1.
  EXPECT_EQ(h.block(0, 0, kV, kV), old.block(kV, kV, kV, kV));
  EXPECT_EQ(h.block(kV * (N - 1), kV * (N - 1), kV, kV), old.block(kV * N, kV * N, kV, kV));
  EXPECT_EQ(h.block(kV * (N + 1), 0, kV, kV), old.block(kV * (N + 1), kV, kV, kV));
  // New element N (what is left of the first variable one) has only a positive diagonal.
  const Eigen::MatrixXd rest = h.block(kV * N, 0, kV, kV * E);
  EXPECT_EQ((rest.array() != 0).count(), kV);
}

TEST(HessianShift, OneElementShorterMovesEverythingUp) {
  const int N = 3, E = 7;
  const Eigen::MatrixXd old = randomSpd(E, 2);
  const Eigen::MatrixXd h = shiftedHessian(old, N, E - 1, N);
  ASSERT_EQ(h.rows(), kV * (E - 1));
  EXPECT_TRUE(spd(h));
  EXPECT_EQ(h, old.bottomRightCorner(kV * (E - 1), kV * (E - 1)));
}

TEST(HessianShift, OnlyFixedElementsLeftAppendsAHoverWithoutReadingPastTheMatrix) {
  const int N = 6;
  const Eigen::MatrixXd old = randomSpd(N, 3);
  const Eigen::MatrixXd h = shiftedHessian(old, N, N, N);
  ASSERT_EQ(h.rows(), kV * N);
  EXPECT_TRUE(spd(h));
  EXPECT_EQ(h.topLeftCorner(kV * (N - 1), kV * (N - 1)), old.bottomRightCorner(kV * (N - 1), kV * (N - 1)));
}

TEST(HessianShift, ShapesThatAreNotOneShiftGiveNoGuess) {
  const Eigen::MatrixXd old = randomSpd(5, 4);
  EXPECT_EQ(shiftedHessian(old, 2, 8, 2).size(), 0);  // grew
  EXPECT_EQ(shiftedHessian(old, 2, 3, 2).size(), 0);  // lost two elements
  EXPECT_EQ(shiftedHessian(old, 2, 5, 3).size(), 0);  // N changed
  EXPECT_EQ(shiftedHessian(Eigen::MatrixXd(), 2, 5, 2).size(), 0);
}

}  // namespace
