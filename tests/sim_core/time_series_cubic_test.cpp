// TimeSeries kCubic: the natural cubic spline that carries a smoothed measured input into
// the model. Checked against its definition (interpolates, C1 rate and C2 value at the
// samples, exact on straight lines) and against the interpolation error of a smooth
// function (de Boor: |f - s| <= 5/384 h^4 max|f''''| away from the natural ends).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "deckhand/sim_core/model/input_schedule.hpp"

namespace deckhand::sim_core {
namespace {

using Interp = TimeSeries::Interpolation;

// Uneven 50 Hz-like sample times (jitter 30 % of the interval).
std::vector<double> jittered_times(std::size_t n, double dt, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = (static_cast<double>(i) + (i == 0 ? 0.0 : u(rng))) * dt;
  return t;
}

TEST(TimeSeriesCubic, PassesThroughEverySampleAndIsExactOnAStraightLine) {
  const auto t = jittered_times(200, 0.02, 1);
  std::vector<double> y;
  for (double ti : t) y.push_back(0.3 - 0.12 * ti);
  const TimeSeries s(t, y, Interp::kCubic);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.value(t[i]), y[i], 1e-12);
  for (double ti = 0.011; ti < t.back(); ti += 0.037) {
    EXPECT_NEAR(s.value(ti), 0.3 - 0.12 * ti, 1e-12);
    EXPECT_NEAR(s.slope(ti), -0.12, 1e-10);
  }
}

TEST(TimeSeriesCubic, RateIsContinuousAndItsDerivativeTooAtTheSamples) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const auto t = jittered_times(100, 0.02, 2);
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i) y.push_back(noise(rng));  // rough data: the worst case
  const TimeSeries s(t, y, Interp::kCubic);
  const double e = 1e-7, d = 1e-5;
  // Scales of the rate and its derivative over the record (the jumps are checked against them).
  double rate_scale = 0.0, acc_scale = 0.0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    rate_scale = std::max(rate_scale, std::abs(s.slope(t[i] + d)));
    acc_scale = std::max(acc_scale, std::abs((s.slope(t[i] + d) - s.slope(t[i] + e)) / (d - e)));
  }
  ASSERT_GT(acc_scale, 0.0);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(s.slope(t[i] - e), s.slope(t[i] + e), 1e-4 * rate_scale) << "rate jumps at sample " << i;
    // Acceleration from one-sided differences of the rate.
    const double acc_left = (s.slope(t[i] - e) - s.slope(t[i] - d)) / (d - e);
    const double acc_right = (s.slope(t[i] + d) - s.slope(t[i] + e)) / (d - e);
    EXPECT_NEAR(acc_left, acc_right, 1e-2 * acc_scale) << "acceleration jumps at sample " << i;
  }
  // The linear interpolation of the same samples does jump (the check can fail).
  const TimeSeries lin(t, y, Interp::kLinear);
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) worst = std::max(worst, std::abs(lin.slope(t[i] - e) - lin.slope(t[i] + e)));
  EXPECT_GT(worst, 1e-2 * rate_scale);
}

TEST(TimeSeriesCubic, ConvergesToASmoothSignalAtTheFourthPowerOfTheInterval) {
  // f = A sin(w t): |f''''| = A w^4; check midpoints away from the natural ends.
  const double A = 0.4, w = 2.0 * 3.14159265358979323846 / 3.0;
  const auto max_error = [&](double dt) {
    std::vector<double> t, y;
    for (double ti = 0.0; ti <= 12.0 + 1e-9; ti += dt) {
      t.push_back(ti);
      y.push_back(A * std::sin(w * ti));
    }
    const TimeSeries s(t, y, Interp::kCubic);
    double err = 0.0;
    for (std::size_t i = t.size() / 4; i < 3 * t.size() / 4; ++i) {
      const double tm = 0.5 * (t[i] + t[i + 1]);
      err = std::max(err, std::abs(s.value(tm) - A * std::sin(w * tm)));
      EXPECT_NEAR(s.slope(tm), A * w * std::cos(w * tm), A * w * w * w * dt * dt);
    }
    return err;
  };
  const double e1 = max_error(0.1), e2 = max_error(0.05);
  EXPECT_LE(e1, 5.0 / 384.0 * std::pow(0.1, 4) * A * std::pow(w, 4) * 1.05);
  EXPECT_NEAR(e1 / e2, 16.0, 3.0);
}

TEST(TimeSeriesCubic, ADenseSplineInputStopsTheIntegratorOnlyAtItsEnds) {
  const auto t = jittered_times(1500, 0.02, 3);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = std::sin(t[i]);
  InputSchedule in;
  in.claw_x_m = TimeSeries(t, y, Interp::kCubic);
  in.claw_y_m = TimeSeries(t, y, Interp::kCubic);
  const auto b = in.breakpoints_s();
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.front(), t.front());
  EXPECT_EQ(b.back(), t.back());
  // A polyline with as few samples would stop at each one.
  in.claw_x_m = TimeSeries({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, Interp::kLinear);
  EXPECT_EQ(in.breakpoints_s().size(), 4u);  // 0, 1, 2 and the spline's last sample
}

}  // namespace
}  // namespace deckhand::sim_core
