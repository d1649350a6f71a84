#include "deckhand/numeric/smooth.hpp"

#include <gtest/gtest.h>

namespace {

using deckhand::numeric::smooth_sign;
using deckhand::numeric::smoothstep;

TEST(Smoothstep, IsZeroBelowAndOneAboveTheUnitInterval) {
  EXPECT_EQ(smoothstep(-3.0), 0.0);
  EXPECT_EQ(smoothstep(0.0), 0.0);
  EXPECT_EQ(smoothstep(1.0), 1.0);
  EXPECT_EQ(smoothstep(7.0), 1.0);
  EXPECT_DOUBLE_EQ(smoothstep(0.5), 0.5);
}

TEST(Smoothstep, HasZeroSlopeAtBothEndsAndIsPointSymmetric) {
  const double h = 1e-6;
  EXPECT_NEAR((smoothstep(h) - smoothstep(0.0)) / h, 0.0, 1e-5);
  EXPECT_NEAR((smoothstep(1.0) - smoothstep(1.0 - h)) / h, 0.0, 1e-5);
  for (double x = 0.0; x <= 1.0; x += 0.125) EXPECT_NEAR(smoothstep(x) + smoothstep(1.0 - x), 1.0, 1e-15) << x;
}

TEST(SmoothSign, IsOddAndSaturatesAtTheWidth) {
  const double w = 0.05;
  EXPECT_EQ(smooth_sign(w, w), 1.0);
  EXPECT_EQ(smooth_sign(-2.0 * w, w), -1.0);
  EXPECT_EQ(smooth_sign(0.0, w), 0.0);
  for (double v = 0.0; v <= 2.0 * w; v += 0.01) EXPECT_DOUBLE_EQ(smooth_sign(-v, w), -smooth_sign(v, w)) << v;
}

TEST(SmoothSign, IsC1AtTheWidthWithSlopeOnePointFiveOverWidthAtZero) {
  const double w = 0.2, h = 1e-7;
  EXPECT_NEAR((smooth_sign(h, w) - smooth_sign(-h, w)) / (2.0 * h), 1.5 / w, 1e-6);
  EXPECT_NEAR((smooth_sign(w, w) - smooth_sign(w - h, w)) / h, 0.0, 1e-5);
}

}  // namespace
