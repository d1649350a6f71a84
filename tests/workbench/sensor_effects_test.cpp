// The measurement effects against independent expectations, not against their own code: a
// delayed step arrives later by the delay, a gain scales every value, a bias shifts every
// value; the other channels are untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/sim_core/effects/effect_registry.hpp"
#include "deckhand/sim_core/model/output_table.hpp"

namespace sc = deckhand::sim_core;

namespace {

// A unit step at t = 1 s sampled at 100 Hz, and a ramp.
sc::OutputTable step_table() {
  sc::OutputTable t({"time_s", "probe_fy_N", "heading_deg"});
  for (int i = 0; i <= 300; ++i) {
    const double ti = 0.01 * i;
    t.append_row({ti, ti >= 1.0 ? 1000.0 : 0.0, 10.0 * ti});
  }
  return t;
}

// Time of the first sample at or above half the step.
double arrival_s(const sc::OutputTable& t) {
  const auto& time = t.column("time_s");
  const auto& y = t.column("probe_fy_N");
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] >= 500.0) return time[i];
  }
  return NAN;
}

void apply(const char* effect, double value, const std::string& channel, sc::OutputTable& t) {
  const sc::Effect* e = sc::find_effect(effect);
  ASSERT_NE(e, nullptr) << effect;
  ASSERT_TRUE(e->acts_on_channel());
  e->transform_outputs(t, sc::EffectSettings{{value}, channel});
}

}  // namespace

TEST(SensorEffects, ADelayedStepArrivesLaterByTheDelay) {
  for (const double d : {0.05, 0.15, 0.4}) {
    sc::OutputTable t = step_table();
    const double before = arrival_s(t);
    apply("sensor_delay", d, "probe_fy_N", t);
    EXPECT_NEAR(arrival_s(t) - before, d, 0.0101) << d;  // one sample of resolution
    // A ramp is shifted: y(t) = 10 (t - d) after the start.
    const auto& time = t.column("time_s");
    sc::OutputTable r = step_table();
    apply("sensor_delay", d, "heading_deg", r);
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] > d + 0.01) {
        ASSERT_NEAR(r.column("heading_deg")[i], 10.0 * (time[i] - d), 1e-9) << time[i];
      }
    }
    // Other channels are untouched.
    EXPECT_EQ(r.column("probe_fy_N"), step_table().column("probe_fy_N"));
  }
}

TEST(SensorEffects, AGainScalesAndABiasShifts) {
  sc::OutputTable g = step_table();
  apply("sensor_gain", 1.1, "heading_deg", g);
  sc::OutputTable b = step_table();
  apply("sensor_bias", -250.0, "probe_fy_N", b);
  const sc::OutputTable ref = step_table();
  for (std::size_t i = 0; i < ref.rows(); ++i) {
    EXPECT_DOUBLE_EQ(g.column("heading_deg")[i], 1.1 * ref.column("heading_deg")[i]);
    EXPECT_DOUBLE_EQ(b.column("probe_fy_N")[i], ref.column("probe_fy_N")[i] - 250.0);
  }
}
