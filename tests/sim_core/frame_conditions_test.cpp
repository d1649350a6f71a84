// Conditions set on a running simulation (ConditionOverride, what SimControl SET_PARAMETER and
// INJECT_FAULT change): each must be the same physics as the scenario written that way, or
// do what the fault says to the carriage.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/sim_core/batch/frame_session.hpp"
#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

using testing::reference_scenario;

// Runs a session to `steps` with the in-process tire side (the batch-frame loop).
void run_steps(FrameSession& s, std::uint64_t steps, const RsdOverride* cmd = nullptr) {
  tire_model::VehicleTires tires = s.make_tire_side();
  WheelAnswers answers;
  while (s.step() < steps) {
    if (cmd != nullptr) s.set_rsd_command(*cmd);
    tires.step(s.request(), s.dt_s(), answers);
    s.set_tire_answers(answers);
    ASSERT_TRUE(s.advance()) << s.diagnostic();
  }
}

FrameSessionOptions frame_options() {
  FrameSessionOptions o;
  o.run.coupling = Coupling::kFrame;
  return o;
}

// Setting deck_mu on the running session is exactly the scenario with that deck friction.
TEST(FrameConditions, DeckFrictionSetOnTheRunEqualsTheScenarioWrittenWithIt) {
  const Scenario dry = reference_scenario("case1_lateral");
  Scenario wet = dry;
  wet.inputs.mu = Signal{};
  wet.inputs.mu.constant = 0.3;
  FrameSession set(dry, frame_options());
  ConditionOverride c;
  c.deck_mu_set = true;
  c.deck_mu = 0.3;
  set.set_conditions(c);
  FrameSession written(wet, frame_options());
  for (const auto& k : set.request()) EXPECT_EQ(k.mu, 0.3);
  run_steps(set, 3000);
  run_steps(written, 3000);
  ASSERT_EQ(set.state().size(), written.state().size());
  for (std::size_t i = 0; i < set.state().size(); ++i) EXPECT_EQ(set.state()[i], written.state()[i]) << "state " << i;
  EXPECT_EQ(set.outputs().input.mu, 0.3);
  // and it is not the dry run (the friction matters in this lateral drag)
  FrameSession dry_run(dry, frame_options());
  run_steps(dry_run, 3000);
  EXPECT_GT(std::abs(dry_run.outputs().f_probe_B.y - set.outputs().f_probe_B.y), 100.0);
}

// The ship motion level scales the deck attitude the vehicle feels: 0 is a calm deck, 2
// doubles the scenario's roll and pitch at the same time.
TEST(FrameConditions, ShipMotionScaleScalesTheDeckAttitude) {
  const Scenario sc = reference_scenario("ship_motion_hold");
  FrameSession s(sc, frame_options());
  run_steps(s, 2000);  // t = 2 s: roll and pitch both non-zero
  const InputSample one = s.outputs().input;
  ASSERT_GT(std::abs(one.deck_roll_rad), 0.01);
  ASSERT_GT(std::abs(one.deck_pitch_rad), 0.005);
  ConditionOverride c;
  c.deck_motion_scale = 2.0;
  s.set_conditions(c);
  EXPECT_DOUBLE_EQ(s.outputs().input.deck_roll_rad, 2.0 * one.deck_roll_rad);
  EXPECT_DOUBLE_EQ(s.outputs().input.deck_pitch_rad, 2.0 * one.deck_pitch_rad);
  c.deck_motion_scale = 0.0;
  s.set_conditions(c);
  EXPECT_EQ(s.outputs().input.deck_roll_rad, 0.0);
  EXPECT_EQ(s.outputs().input.deck_pitch_rad, 0.0);
}

// A stuck deck-x axis holds the carriage in x (braked) while the y axis follows its command;
// the same command without the fault moves the carriage in both.
TEST(FrameConditions, StuckCarriageAxisIsBrakedWhileTheOtherFollowsItsCommand) {
  const Scenario sc = reference_scenario("case1_command");
  FrameSessionOptions o = frame_options();
  o.external_rsd_command = true;
  RsdOverride cmd;
  cmd.active = true;
  cmd.cmd_D = {0.1, 0.1};
  FrameSession free_run(sc, o);
  const Vec2 p0 = free_run.outputs().p_DK_D;
  run_steps(free_run, 3000, &cmd);
  const Vec2 free_moved = free_run.outputs().p_DK_D - p0;
  ASSERT_GT(free_moved.x, 0.03);
  ASSERT_GT(free_moved.y, 0.03);

  FrameSession stuck(sc, o);
  ConditionOverride c;
  c.rsd_axis_stuck[0] = true;
  stuck.set_conditions(c);
  run_steps(stuck, 3000, &cmd);
  const Vec2 stuck_moved = stuck.outputs().p_DK_D - p0;
  EXPECT_LT(std::abs(stuck_moved.x), 0.02 * free_moved.x) << "x is braked";
  EXPECT_LT(std::abs(stuck.outputs().v_DK_D.x), 1e-3);
  EXPECT_GT(stuck_moved.y, 0.5 * free_moved.y) << "y follows its command";
}

}  // namespace
}  // namespace deckhand::sim_core
