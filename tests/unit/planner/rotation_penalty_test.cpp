#include "vleader/planner/rotation_penalty.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vleader {
namespace {

TEST(RotationPenalty, MatchesThesisFormula) {
  const RotationPenaltyParams p;  // b = 1000, c = 20, α_min = 0.7 (thesis 5.3 footnote)
  EXPECT_DOUBLE_EQ(rotationPenalty(0.0, p), 0.0);
  EXPECT_DOUBLE_EQ(rotationPenalty(0.01, p), std::log(11.0));
  EXPECT_DOUBLE_EQ(rotationPenalty(-0.5, p), std::log(501.0));
  EXPECT_DOUBLE_EQ(rotationPenalty(0.7, p), 0.7 / 20 + std::log(701.0));
  EXPECT_DOUBLE_EQ(rotationPenalty(-M_PI, p), M_PI / 20 + std::log(701.0));
  EXPECT_DOUBLE_EQ(rotationPenalty(M_PI / 2, p), M_PI / 40 + std::log(701.0));
}

TEST(RotationPenalty, SmoothVersionStaysCloseAndHasExactDerivative) {
  const RotationPenaltyParams p;
  for (double a = -3.1; a <= 3.1; a += 0.01) {
    // Close to the thesis' values away from 0 and α_min: the inner log differs by < 2e-3 for
    // |bα| > 20, the outer ramp adds at most (s0 − 1/c)·0.05 ≈ 0.07.
    if (std::abs(a) > 0.02) {
      EXPECT_NEAR(rotationPenaltySmooth(a, p), rotationPenalty(a, p), 0.11) << a;
    }
    double d;
    rotationPenaltySmooth(a, p, &d);
    const double h = 1e-7;
    const double fd = (rotationPenaltySmooth(a + h, p) - rotationPenaltySmooth(a - h, p)) / (2 * h);
    EXPECT_NEAR(d, fd, 1e-5 * std::max(1.0, std::abs(fd))) << a;
  }
  EXPECT_DOUBLE_EQ(rotationPenaltySmooth(0.0, p), 0.0);
  // Monotone in |α|: the solver is always pushed towards removing a maneuver.
  double prev = -1;
  for (double a = 0; a <= M_PI; a += 0.001) {
    const double v = rotationPenaltySmooth(a, p);
    EXPECT_GE(v, prev);
    prev = v;
  }
}

}  // namespace
}  // namespace vleader
