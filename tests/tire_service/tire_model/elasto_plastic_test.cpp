// The elasto-plastic element of the contact-point transient model (detail/elasto_plastic.hpp) on
// its own, against the behaviour of an ideal elasto-plastic (Prandtl) element: elastic below the
// onset, no further deflection while loading at the friction limit, elastic unloading from it, a
// deflection beyond the limit sliding back, and a hysteresis loop whose area is the energy the
// sliding dissipates and tends to the Prandtl parallelogram 4 F_top (X - d_top).
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/numeric/constants.hpp"
#include "deckhand/tire_model/detail/elasto_plastic.hpp"

namespace deckhand::tire_model::elasto_plastic {
namespace {

// Deflection units are arbitrary here (m or rad in the model): top = 1.
constexpr double kTop = 1.0;
constexpr double kSwitchWidth = 1e-4;

double rate(const Element& e, double d, double a) {
  double r = a;
  add_plastic_rate(e, d, a, r);
  return r;
}

TEST(ElastoPlastic, IsPurelyElasticBelowTheOnset) {
  const Element e = make_element(0.8, kTop, kSwitchWidth);
  for (double d : {-0.79, -0.3, 0.0, 0.5, 0.8})
    for (double a : {-2.0, -1e-5, 0.0, 1e-5, 3.0}) EXPECT_EQ(rate(e, d, a), a) << d << " " << a;
}

TEST(ElastoPlastic, HoldsTheFrictionLimitWhileLoading) {
  const Element e = make_element(0.8, kTop, kSwitchWidth);
  for (double a : {0.01, 1.0, 50.0}) {
    EXPECT_EQ(rate(e, kTop, a), 0.0) << a;     // sliding: the spring deflects no further
    EXPECT_EQ(rate(e, -kTop, -a), 0.0) << a;
  }
}

TEST(ElastoPlastic, UnloadsElasticallyFromTheFrictionLimit) {
  const Element e = make_element(0.8, kTop, kSwitchWidth);
  for (double a : {0.01, 1.0, 50.0}) {
    EXPECT_EQ(rate(e, kTop, -a), -a) << a;
    EXPECT_EQ(rate(e, -kTop, a), a) << a;
  }
}

// Beyond the top (the load dropped) the excess slides back at (excess - w_E / 2) / tau_E beyond
// the C1 band w_E, excess^2 / (2 w_E tau_E) inside it; odd in d.
TEST(ElastoPlastic, OverloadSlidesBackWithItsTimeConstant) {
  const Element e = make_element(0.8, kTop, kSwitchWidth);
  ASSERT_GT(e.overload_width, 0.0);
  const double far = kTop + 3.0 * e.overload_width;
  EXPECT_NEAR(rate(e, far, 0.0), -(far - kTop - 0.5 * e.overload_width) / kOverloadRelaxationTime_s, 1e-9);
  EXPECT_NEAR(rate(e, -far, 0.0), (far - kTop - 0.5 * e.overload_width) / kOverloadRelaxationTime_s, 1e-9);
  const double in_band = 0.5 * e.overload_width;
  EXPECT_NEAR(rate(e, kTop + in_band, 0.0), -0.5 * in_band * in_band / e.overload_width / kOverloadRelaxationTime_s,
              1e-9);
  double s1 = 0.0, s2 = 0.0;   // C1 at the band's edge
  const double h = 1e-9;
  const double v1 = overload(e.overload_width - h, e.overload_width, s1);
  const double v2 = overload(e.overload_width + h, e.overload_width, s2);
  EXPECT_NEAR(v2 - v1, 2.0 * h, 1e-12);
  EXPECT_NEAR(s1, s2, 1e-6);
}

// lambda: 0 with zero slope at the onset, 1 at the top with the same slope 2 / width on both sides,
// and its reported derivative is its slope.
TEST(ElastoPlastic, RampIsC1AtOnsetAndTopAndReachesOneAtTheTop) {
  const double onset = 0.8, width = kTop - onset, h = 1e-7;
  double dl = 0.0;
  EXPECT_EQ(ramp(onset, onset, kTop, dl), 0.0);
  EXPECT_EQ(dl, 0.0);
  EXPECT_NEAR(ramp(onset + h, onset, kTop, dl), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(ramp(kTop, onset, kTop, dl), 1.0);
  double below = 0.0, above = 0.0;
  ramp(kTop - h, onset, kTop, below);
  ramp(kTop + h, onset, kTop, above);
  EXPECT_NEAR(below, 2.0 / width, 1e-5);
  EXPECT_NEAR(above, 2.0 / width, 1e-12);
  for (double x : {0.85, 0.9, 0.97, 1.05}) {
    double d = 0.0;
    ramp(x, onset, kTop, d);
    double unused = 0.0;
    const double fd = (ramp(x + h, onset, kTop, unused) - ramp(x - h, onset, kTop, unused)) / (2.0 * h);
    EXPECT_NEAR(d, fd, 1e-6) << x;
  }
}

// The element driven through the slip displacement x(t) = X sin(w t) (a = dx/dt), unit spring
// (force = d). Returns the loop area (input work) over the second cycle and the energy the plastic
// part dissipates over it, -int d p dt (classic RK4, the state and the work together).
struct Loop {
  double area = 0.0;
  double dissipated = 0.0;
};
Loop hysteresis_loop(const Element& e, double amplitude) {
  const double w = 2.0 * numeric::kPi;   // one cycle a second
  const int steps = 40000;
  const double dt = 1.0 / steps;
  // y = (d, work in, dissipated)
  auto f = [&](double t, const double* y, double* dy) {
    const double a = amplitude * w * std::cos(w * t);
    double p = 0.0;
    add_plastic_rate(e, y[0], a, p);
    dy[0] = a + p;
    dy[1] = y[0] * a;
    dy[2] = -y[0] * p;
  };
  double y[3] = {0.0, 0.0, 0.0};
  Loop loop;
  for (int cycle = 0; cycle < 2; ++cycle) {
    y[1] = y[2] = 0.0;
    for (int i = 0; i < steps; ++i) {
      const double t = (cycle * steps + i) * dt;
      double k1[3], k2[3], k3[3], k4[3], tmp[3];
      f(t, y, k1);
      for (int j = 0; j < 3; ++j) tmp[j] = y[j] + 0.5 * dt * k1[j];
      f(t + 0.5 * dt, tmp, k2);
      for (int j = 0; j < 3; ++j) tmp[j] = y[j] + 0.5 * dt * k2[j];
      f(t + 0.5 * dt, tmp, k3);
      for (int j = 0; j < 3; ++j) tmp[j] = y[j] + dt * k3[j];
      f(t + dt, tmp, k4);
      for (int j = 0; j < 3; ++j) y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    loop = {y[1], y[2]};
  }
  return loop;
}

// Over a closed cycle the spring's energy d^2 / 2 returns: the loop area is what sliding dissipated.
TEST(ElastoPlastic, HysteresisLoopAreaIsTheDissipatedEnergy) {
  const Loop loop = hysteresis_loop(make_element(0.8, kTop, kSwitchWidth), 3.0);
  EXPECT_GT(loop.dissipated, 0.0);
  EXPECT_NEAR(loop.area, loop.dissipated, 1e-6 * loop.dissipated);
}

// Onset close to the top: the ideal elasto-plastic element, whose loop is the parallelogram
// 4 F_top (X - d_top) (unit spring: 4 top (X - top)).
TEST(ElastoPlastic, LoopTendsToThePrandtlParallelogramAsTheOnsetNearsTheTop) {
  const double amplitude = 3.0;
  const double prandtl = 4.0 * kTop * (amplitude - kTop);
  const Loop sharp = hysteresis_loop(make_element(0.999 * kTop, kTop, kSwitchWidth), amplitude);
  EXPECT_NEAR(sharp.area, prandtl, 1e-4 * prandtl);
  // A gradual onset starts sliding earlier: less area, above the parallelogram of a yield at the onset.
  const double onset = 0.8 * kTop;
  const Loop soft = hysteresis_loop(make_element(onset, kTop, kSwitchWidth), amplitude);
  EXPECT_LT(soft.area, sharp.area);
  EXPECT_GT(soft.area, 4.0 * onset * (amplitude - onset));
}

// Driven within the elastic range the element stores and returns all energy: no loop.
TEST(ElastoPlastic, NoLoopWithinTheElasticRange) {
  const Loop loop = hysteresis_loop(make_element(0.8, kTop, kSwitchWidth), 0.7);
  EXPECT_NEAR(loop.area, 0.0, 1e-9);
  EXPECT_EQ(loop.dissipated, 0.0);
}

}  // namespace
}  // namespace deckhand::tire_model::elasto_plastic
