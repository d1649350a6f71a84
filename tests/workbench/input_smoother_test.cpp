// The input smoother (RTS on a constant-acceleration model, q by maximum likelihood) on
// signals whose truth is known: a claw-like path (rest, blended ramp, hold) logged at 100 Hz
// with uneven sampling and Gaussian noise of a known sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "deckhand/workbench/input_smoother.hpp"
#include "deckhand/workbench/polyline.hpp"

namespace wb = deckhand::workbench;

namespace {

// 0 until 1 s, then 0.1 m/s blended in and out over 0.3 s (smoothstep on the speed), 4 s
// leg, then hold: the shape of the reference scenarios' claw legs.
double speed(double t) {
  const auto blend = [](double x) { return x <= 0 ? 0.0 : x >= 1 ? 1.0 : x * x * (3 - 2 * x); };
  return 0.1 * (blend((t - 1.0) / 0.3) - blend((t - 5.0) / 0.3));
}
double position(double t) {  // integral of speed by fine midpoint sums (independent of the smoother)
  double p = 0.0;
  const double h = 1e-4;
  for (double s = 0.5 * h; s < t; s += h) p += speed(s) * h;
  return p;
}

}  // namespace

TEST(InputSmoother, RecoversAClawPathAndItsSpeedFarBelowTheNoise) {
  constexpr double kSigma = 2e-4;  // 0.2 mm, the claw sensor
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, kSigma);
  std::uniform_real_distribution<double> jit(-0.3, 0.3);
  std::vector<double> t, y, truth, v_truth;
  for (int k = 0; k < 800; ++k) {
    const double tk = 0.01 * (k + (k > 0 ? jit(rng) : 0.0));
    t.push_back(tk);
    truth.push_back(position(tk));
    v_truth.push_back(speed(tk));
    y.push_back(truth.back() + noise(rng));
  }
  const wb::SmoothedInput s = wb::smooth_input(t, y, kSigma);
  double e2 = 0.0, ev2 = 0.0, raw_v2 = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    e2 += std::pow(s.values[k] - truth[k], 2);
    ev2 += std::pow(s.rates[k] - v_truth[k], 2);
    if (k > 0) raw_v2 += std::pow((y[k] - y[k - 1]) / (t[k] - t[k - 1]) - v_truth[k], 2);
  }
  const double n = static_cast<double>(t.size());
  // Position: well below the noise (an average over many samples).
  EXPECT_LT(std::sqrt(e2 / n), 0.4 * kSigma);
  // Speed: the finite difference of the raw samples is ~sqrt(2) sigma / 10 ms = 28 mm/s of
  // noise; the smoothed speed must be at least 20 times better.
  EXPECT_LT(std::sqrt(ev2 / n), std::sqrt(raw_v2 / n) / 20.0);
  // The residual is the noise: the maximum-likelihood q neither follows the noise nor cuts
  // the blends (RMS of y - smoothed about sigma, a little less for the fitted dof).
  EXPECT_NEAR(s.residual_rms, kSigma, 0.15 * kSigma);
  EXPECT_GT(s.jerk_psd, 0.0);
}

TEST(InputSmoother, AStraightLineStaysAStraightLine) {
  std::vector<double> t, y;
  for (int k = 0; k < 50; ++k) {
    t.push_back(0.02 * k);
    y.push_back(1.0 + 0.5 * t.back());
  }
  const wb::SmoothedInput s = wb::smooth_input(t, y, 1e-3);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(s.values[k], y[k], 1e-6);
    EXPECT_NEAR(s.rates[k], 0.5, 1e-3);
  }
}

TEST(InputSmoother, RejectsBadInput) {
  EXPECT_THROW(wb::smooth_input({0.0, 1.0}, {0.0, 1.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(wb::smooth_input({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(wb::smooth_input({0.0, 1.0, 2.0}, {0.0, NAN, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(wb::smooth_input({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, 0.0), std::invalid_argument);
}

TEST(Polyline, StraightLegsCollapseAndEverySampleStaysWithinTheTolerance) {
  std::vector<double> t, y;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(0.01 * k);
    const double x = t.back();
    y.push_back(x < 3.0 ? 0.1 * x : x < 4.0 ? 0.3 + 0.05 * (x - 3.0) * (x - 3.0) : 0.35 + 0.1 * (x - 4.0));
  }
  const double tol = 1e-5;
  const wb::Polyline p = wb::simplify_polyline(t, y, tol);
  EXPECT_LT(p.time_s.size(), 60u);  // two lines and a parabola: few knots
  EXPECT_EQ(p.time_s.front(), t.front());
  EXPECT_EQ(p.time_s.back(), t.back());
  std::size_t j = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    while (j + 2 < p.time_s.size() && p.time_s[j + 1] < t[k]) ++j;
    const double w = (t[k] - p.time_s[j]) / (p.time_s[j + 1] - p.time_s[j]);
    EXPECT_LE(std::abs(p.values[j] + w * (p.values[j + 1] - p.values[j]) - y[k]), tol * (1 + 1e-9)) << t[k];
  }
  EXPECT_THROW(wb::simplify_polyline({0.0, 0.0}, {1.0, 2.0}, tol), std::invalid_argument);
}
