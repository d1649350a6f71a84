// The one-parameter polish (workbench/polish_1d.hpp) on costs with a known minimum.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/numeric/constants.hpp"
#include "deckhand/workbench/polish_1d.hpp"

namespace wb = deckhand::workbench;

namespace {

// A kink at 0.35 (cost |mu - 0.35|, as where a sliding wheel breaks away moves with the deck
// friction) plus a ripple of period 2e-4 and depth 2e-4, as CVODE's step selection leaves on a
// simulated cost: the ripple's slope (pi) beats the kink's (1), so there is a local minimum
// every 2e-4.
constexpr double kTruth = 0.35, kPeriod = 2e-4, kDepth = 2e-4;

double rippled_kink(double v) {
  return std::abs(v - kTruth) + 0.5 * kDepth * (1.0 - std::cos(2.0 * deckhand::numeric::kPi * (v - kTruth) / kPeriod));
}

bool residual(double v, Eigen::VectorXd& r) {
  r.resize(1);
  r(0) = std::sqrt(rippled_kink(v));
  return true;
}

wb::Polish1dPoint at(double v) {
  Eigen::VectorXd r;
  residual(v, r);
  return {v, r.squaredNorm(), r, 0};
}

wb::Polish1dOptions options() {
  wb::Polish1dOptions o;
  o.lower = 0.2;
  o.upper = 1.3;
  o.start_step = 0.02 * (o.upper - o.lower);
  o.min_step = 1.1e-5;
  o.max_evaluations = 32;
  return o;
}

}  // namespace

TEST(Polish1d, LeavesADentOfTheRippleAndEndsAtTheKink) {
  // Start in the dent 16 periods off (3.2e-3, where a deck-mu fit once stopped): at the
  // finite-difference scale (1.1e-4, half a period) both neighbours are worse, so a search
  // that starts at that scale cannot leave it.
  const double start = kTruth + 16 * kPeriod;
  const double h_fd = 1.1e-4;
  ASSERT_GT(rippled_kink(start - h_fd), rippled_kink(start));
  ASSERT_GT(rippled_kink(start + h_fd), rippled_kink(start));
  const wb::Polish1dPoint p = wb::polish_1d(residual, options(), at(start));
  EXPECT_NEAR(p.x, kTruth, 3e-4);
  EXPECT_LE(p.evaluations, options().max_evaluations);
  EXPECT_LT(p.rss, at(start).rss);
}

TEST(Polish1d, NeverLeavesTheMinimumItStartsAt) {
  const wb::Polish1dPoint p = wb::polish_1d(residual, options(), at(kTruth));
  EXPECT_EQ(p.x, kTruth);
  EXPECT_EQ(p.rss, 0.0);
  EXPECT_GT(p.evaluations, 0);
}

TEST(Polish1d, StopsAtTheBoundAndWithinItsBudget) {
  // The minimum (0.35) lies below the lower bound 0.4: the polish ends on the bound.
  wb::Polish1dOptions o = options();
  o.lower = 0.4;
  const wb::Polish1dPoint p = wb::polish_1d(residual, o, at(0.6));
  EXPECT_EQ(p.x, 0.4);
  o.max_evaluations = 5;
  EXPECT_EQ(wb::polish_1d(residual, o, at(0.6)).evaluations, 5);
}

TEST(Polish1d, SkipsPointsWhereTheModelFails) {
  // The model fails above 0.5: from 0.45 the polish still finds the kink below.
  const auto failing_above = [](double v, Eigen::VectorXd& r) { return v <= 0.5 && residual(v, r); };
  const wb::Polish1dPoint p = wb::polish_1d(failing_above, options(), at(0.45));
  EXPECT_NEAR(p.x, kTruth, 3e-4);
}
