// SimControl commands of a replay: the core's time commands and the replay_* parameters map to
// the key actions; everything else is refused with a reason.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/replay/replay_commands.hpp"

namespace deckhand::replay {
namespace {

using Kind = ReplayCommand::Kind;

ReplayCommand parse(msg::SimCommand c, const std::string& argument = "", double value = 0.0) {
  msg::SimControl s;
  s.command(c);
  s.argument(argument);
  s.value(value);
  return replay_command(s);
}

TEST(ReplayCommands, StartPauseResetArePlayPauseAndBackToTheStart) {
  EXPECT_EQ(parse(msg::SimCommand::START).kind, Kind::kPlay);
  EXPECT_EQ(parse(msg::SimCommand::PAUSE).kind, Kind::kPause);
  EXPECT_EQ(parse(msg::SimCommand::RESET).kind, Kind::kRestart);
}

TEST(ReplayCommands, ReplayParametersCarryTheirValue) {
  const ReplayCommand rate = parse(msg::SimCommand::SET_PARAMETER, "replay_rate", 2.5);
  EXPECT_EQ(rate.kind, Kind::kRate);
  EXPECT_EQ(rate.value, 2.5);
  const ReplayCommand seek = parse(msg::SimCommand::SET_PARAMETER, "replay_seek_s", 12.0);
  EXPECT_EQ(seek.kind, Kind::kSeek);
  EXPECT_EQ(seek.value, 12.0);
  EXPECT_EQ(parse(msg::SimCommand::SET_PARAMETER, "replay_step", 4.0).value, 4.0);
  EXPECT_EQ(parse(msg::SimCommand::SET_PARAMETER, "replay_step", 0.0).value, 1.0) << "0 steps one message";
}

TEST(ReplayCommands, OutOfRangeValuesAndTheCoresCommandsAreRefusedWithAReason) {
  for (const ReplayCommand& c : {parse(msg::SimCommand::SET_PARAMETER, "replay_rate", 0.0),
                                 parse(msg::SimCommand::SET_PARAMETER, "replay_rate", 1e6),
                                 parse(msg::SimCommand::SET_PARAMETER, "replay_seek_s", -1.0),
                                 parse(msg::SimCommand::SET_PARAMETER, "replay_step", 1.5),
                                 parse(msg::SimCommand::SET_PARAMETER, "replay_rate", std::nan("")),
                                 parse(msg::SimCommand::SET_PARAMETER, "deck_mu", 0.3),
                                 parse(msg::SimCommand::INJECT_FAULT, "clear_all"),
                                 parse(msg::SimCommand::LOAD_SCENARIO, "case3_straighten.yaml")}) {
    EXPECT_EQ(c.kind, Kind::kRefused);
    EXPECT_FALSE(c.refusal.empty());
  }
}

}  // namespace
}  // namespace deckhand::replay
