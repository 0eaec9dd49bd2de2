#include <gtest/gtest.h>

#include "vleader/render/plot.hpp"

namespace vr = vleader::render;

TEST(NiceTicks, CoverRangeWithNiceSteps) {
  const auto t = vr::niceTicks(0.3, 9.7, 6);
  ASSERT_GE(t.size(), 3u);
  EXPECT_LE(t.front(), 0.3);
  EXPECT_GE(t.back(), 9.7);
  EXPECT_DOUBLE_EQ(vr::niceStep(0.3, 9.7, 6), 2.0);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 10.0);
}

TEST(NiceTicks, StepsAreOneTwoFiveTimesPowerOfTen) {
  for (double hi : {0.013, 0.7, 3.0, 17.0, 240.0, 12345.0}) {
    const double s = vr::niceStep(0, hi, 6);
    const double m = s / std::pow(10.0, std::floor(std::log10(s)));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << hi << " " << s;
  }
}

TEST(NiceTicks, NegativeAndDegenerateRanges) {
  const auto t = vr::niceTicks(-3.2, -0.1, 5);
  EXPECT_LE(t.front(), -3.2);
  EXPECT_GE(t.back(), -0.1);
  const auto d = vr::niceTicks(5, 5, 5);  // a constant series still gets an axis
  EXPECT_GE(d.size(), 2u);
  EXPECT_LT(d.front(), 5);
  EXPECT_GT(d.back(), 5);
  for (double v : vr::niceTicks(-1, 1, 5)) EXPECT_FALSE(std::signbit(v) && v == 0) << "negative zero";
}

TEST(FormatTick, DecimalsFollowTheStep) {
  EXPECT_EQ(vr::formatTick(10, 5), "10");
  EXPECT_EQ(vr::formatTick(0.5, 0.5), "0.5");
  EXPECT_EQ(vr::formatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(vr::formatTick(-0.0000001, 0.1), "0.0");
  EXPECT_EQ(vr::formatTick(-2, 1), "\u22122");
}

TEST(BoxStats, QuartilesWhiskersOutliers) {
  std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 100};
  const auto b = vr::boxStats(v, 1.5);
  EXPECT_DOUBLE_EQ(b.median, 5.5);
  EXPECT_DOUBLE_EQ(b.q1, 3.25);
  EXPECT_DOUBLE_EQ(b.q3, 7.75);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(b.outliers[0], 100);
  EXPECT_DOUBLE_EQ(b.whisker_high, 9);
  EXPECT_DOUBLE_EQ(b.whisker_low, 1);
}
