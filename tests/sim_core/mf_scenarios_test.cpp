// Reference scenarios with the project's real tires (Magic Formula, transient), and the
// integrator's reduced system (inactive states really are inert).
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

using testing::at;
using testing::reference_scenario;

RunResult mf(const std::string& name, RunOptions o = {}) {
  auto r = run_scenario(reference_scenario(name), o);
  EXPECT_TRUE(r.integration.ok) << name << ": " << r.integration.diagnostic;
  return r;
}

TEST(ScenariosWithMagicFormula, Case4EndsAsTheMirrorImageOfCase3) {
  const auto r3 = mf("case3_straighten");
  const auto r4 = mf("case4_straighten_opposite");
  // The tolerances allow for the history the transient tires keep.
  testing::expect_mirror_end_states(r3, r4);
}

TEST(ScenariosWithMagicFormula, Case7CastorTrailsTheTravelAndFlipsOutAndBack) {
  const auto r = mf("case7_traverse_reverse");
  testing::expect_case7_castor_trails_and_flips(r);
}

TEST(ScenariosWithMagicFormula, ShipMotionHoldStaysBounded) {
  const auto r = mf("ship_motion_hold");
  testing::expect_ship_motion_hold_bounded(r);
}

TEST(ScenariosWithMagicFormula, Case5LockedTailHoldsAnElasticPreloadWithoutCreep) {
  const auto r = mf("case5_locked_tail_lateral");
  testing::expect_case5_preload_without_creep(r);
}

// Sum of the tire forces in body axes (tail force turned by the castor angle).
Vec2 tire_sum_B(const RunResult& r, double t) {
  const double c = at(r, "castor_deg", t) * kRadPerDeg;
  const Vec2 tail = rotate({at(r, "fx_tail_N", t), at(r, "fy_tail_N", t)}, c);
  return {at(r, "fx_left_N", t) + at(r, "fx_right_N", t) + tail.x, at(r, "fy_left_N", t) + at(r, "fy_right_N", t) + tail.y};
}

TEST(ScenariosWithMagicFormula, ClawForceEqualsSumOfTireForcesInQuasiStaticMotion) {
  RunOptions o;
  o.duration_s = 4.0;
  const auto r = mf("case5_locked_tail_lateral", o);
  const double t = 4.0;  // steady claw motion at 0.0375 m/s, tires scrubbing
  const Vec2 sum = tire_sum_B(r, t);
  const double fy = at(r, "probe_fy_N", t);
  ASSERT_GT(std::abs(fy), 1000.0);
  constexpr double kQuasiStaticTol = 0.03;  // m a / F below 3 % in steady claw motion
  EXPECT_NEAR(at(r, "probe_fx_N", t), -sum.x, kQuasiStaticTol * std::abs(fy));
  EXPECT_NEAR(fy, -sum.y, kQuasiStaticTol * std::abs(fy));
}

// Deck friction varying along the run: a wet patch (mu 0.9 -> 0.45) during the scrub
// of case5 lowers the scrubbing force; with all tires sliding the force is mu-bound.
TEST(ScenariosWithMagicFormula, DeckFrictionVaryingAlongTheRunScalesTheScrubForce) {
  Scenario dry = reference_scenario("case5_locked_tail_lateral");
  Scenario wet = dry;
  wet.inputs.mu.constant = 0.0;
  wet.inputs.mu.series = TimeSeries({0.0, 2.0, 2.5}, {0.9, 0.9, 0.45}, TimeSeries::Interpolation::kLinear);
  RunOptions o;
  o.duration_s = 4.5;
  const auto rd = run_scenario(dry, o);
  const auto rw = run_scenario(wet, o);
  ASSERT_TRUE(rd.integration.ok && rw.integration.ok);
  EXPECT_DOUBLE_EQ(at(rw, "deck_mu", 1.0), 0.9);
  EXPECT_DOUBLE_EQ(at(rw, "deck_mu", 4.0), 0.45);
  // Before the patch: identical.
  EXPECT_NEAR(at(rw, "probe_fy_N", 1.9), at(rd, "probe_fy_N", 1.9), 1e-6 * std::abs(at(rd, "probe_fy_N", 1.9)) + 1e-3);
  // On it: lower, and at most the mu ratio above it (a force bound by friction scales
  // with mu; elastic parts of the patch make it lower still, never higher).
  const double ratio = at(rw, "probe_fy_N", 4.4) / at(rd, "probe_fy_N", 4.4);
  EXPECT_LT(ratio, 1.0);
  EXPECT_GT(ratio, 0.3);
}

// The states the integrator leaves out are inert: zero derivative, and perturbing them
// changes no derivative (checked at a state from the middle of a run, MF and brush).
TEST(Integration, InactiveStatesAreInert) {
  for (const std::string tire : {"mf", "brush"}) {
    const Scenario sc = reference_scenario("case3_straighten");
    RunOptions opt;
    opt.tire_model = tire;
    opt.duration_s = 3.0;
    std::vector<double> mid;
    const auto v = testing::reference_vehicle();
    const auto res = testing::trace_run(sc, opt, true, v, [&](double t, const double* x, const ModelOutputs&) {
      if (std::abs(t - 2.0) < 1e-9) mid.assign(x, x + kStateSize);
    });
    ASSERT_TRUE(res.ok) << res.diagnostic;
    ASSERT_EQ(mid.size(), static_cast<std::size_t>(kStateSize));
    // Rebuild the same model to evaluate derivatives directly.
    const PreparedRun p = prepare_run(sc, opt, v, tire_io::load_tire_data(v.main_tire_file),
                                      tire_io::load_tire_data(v.tail_tire_file));
    const TireModels tires = build_tire_models(p);  // as trace_run built them
    const HelicopterModel model(p.vehicle, p.config, tires.set, sc.inputs, sc.castor_locked, p.effects.get());
    const auto active = model.active_states();
    std::vector<double> d0(kStateSize), d1(kStateSize);
    ASSERT_TRUE(model.derivatives(2.0, mid.data(), d0.data(), nullptr));
    int inactive = 0;
    for (int i = 0; i < kStateSize; ++i) {
      if (active[static_cast<std::size_t>(i)]) continue;
      ++inactive;
      EXPECT_EQ(d0[static_cast<std::size_t>(i)], 0.0) << tire << " " << state_name(i);
      std::vector<double> xp = mid;
      xp[static_cast<std::size_t>(i)] += 0.01;  // a large perturbation (1 cm, 0.01 rad, ...)
      ASSERT_TRUE(model.derivatives(2.0, xp.data(), d1.data(), nullptr));
      EXPECT_EQ(d0, d1) << tire << ": perturbing " << state_name(i) << " changed a derivative";
    }
    EXPECT_GT(inactive, 0);
  }
}

}  // namespace
}  // namespace deckhand::sim_core
