// The post-peak solve's incremental tangent (detail/incremental_tangent.hpp) against std::tan along
// Newton-like sequences of angles: large first steps, then shrinking ones of both signs, near 0,
// mid-range and next to 90 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "deckhand/numeric/constants.hpp"
#include "deckhand/tire_model/detail/incremental_tangent.hpp"

namespace deckhand::tire_model::detail {
namespace {

using numeric::kHalfPi;

// A few ulps per step over a sequence of up to 12 steps (each step's relative error grows by at
// most 2 toward 90 deg and the steps there are held to half the distance left); near 0 the error is
// the previous tangent's rounding, absolute (the post-peak map starts at the peak slip angle, far above).
constexpr double kRelTol = 1e-13;
double tolerance(double ref) { return kRelTol * (std::abs(ref) + 0.1); }

TEST(IncrementalTangent, FollowsStdTanAlongNewtonLikeSequences) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> start(0.0, kHalfPi);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int incremental = 0;
  for (int seq = 0; seq < 2000; ++seq) {
    IncrementalTangent tangent;
    double theta = start(rng);
    double step = 0.5;
    for (int k = 0; k < 12; ++k) {
      const double t = tangent.at(theta);
      const double ref = std::tan(theta);
      ASSERT_NEAR(t, ref, tolerance(ref)) << seq << " " << k << " " << theta;
      if (k > 0 && std::abs(step) <= IncrementalTangent::kMaxStep_rad) ++incremental;
      step *= 0.1 * (1.0 + 4.0 * std::abs(unit(rng)));   // shrinking, as Newton's
      theta = std::clamp(theta + step * unit(rng), 0.0, std::nextafter(kHalfPi, 0.0));
    }
  }
  EXPECT_GT(incremental, 10000);   // most steps took the series path
}

TEST(IncrementalTangent, NextToNinetyDegreesStaysAccurate) {
  for (double gap : {1e-2, 1e-4, 1e-6, 1e-9}) {
    for (double fraction : {0.1, 0.45, 0.5, 0.9, -0.5, -3.0}) {
      IncrementalTangent tangent;
      const double theta0 = kHalfPi - gap;
      tangent.at(theta0);
      const double theta1 = theta0 + fraction * gap;
      const double ref = std::tan(theta1);
      EXPECT_NEAR(tangent.at(theta1), ref, tolerance(ref)) << gap << " " << fraction;
    }
  }
}

TEST(IncrementalTangent, AtNinetyDegreesIsTheTangentOfHalfPi) {
  IncrementalTangent tangent;
  tangent.at(1.2);
  EXPECT_EQ(tangent.at(kHalfPi), std::tan(kHalfPi));
  EXPECT_NEAR(tangent.at(kHalfPi - 1e-3), std::tan(kHalfPi - 1e-3), tolerance(std::tan(kHalfPi - 1e-3)));
}

}  // namespace
}  // namespace deckhand::tire_model::detail
