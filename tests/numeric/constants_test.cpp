#include "deckhand/numeric/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace deckhand::numeric;

TEST(AngleConstants, PiIsTheDoubleNearestPiAndTheFactorsAreInverse) {
  EXPECT_EQ(kPi, std::acos(-1.0));
  EXPECT_EQ(kHalfPi, std::asin(1.0));
  EXPECT_NEAR(180.0 * kRadPerDeg, kPi, 1e-15);
  EXPECT_NEAR(kDegPerRad * kRadPerDeg, 1.0, 1e-15);
}

}  // namespace
