// The recorder's SimControl commands: only its own SET_PARAMETER arguments act on it.
#include <gtest/gtest.h>

#include <cmath>

#include "deckhand/record/recorder_commands.hpp"

namespace deckhand::record {
namespace {

msg::SimControl command(msg::SimCommand c, const std::string& argument = "", double value = 0.0) {
  msg::SimControl s;
  s.command(c);
  s.argument(argument);
  s.value(value);
  return s;
}

TEST(RecorderCommands, RecorderPauseOnePausesZeroResumesAndEventMarks) {
  EXPECT_EQ(recorder_command(command(msg::SimCommand::SET_PARAMETER, "recorder_pause", 1.0)), RecorderCommand::kPause);
  EXPECT_EQ(recorder_command(command(msg::SimCommand::SET_PARAMETER, "recorder_pause", 0.0)), RecorderCommand::kResume);
  EXPECT_EQ(recorder_command(command(msg::SimCommand::SET_PARAMETER, "recorder_event")), RecorderCommand::kMarkEvent);
}

TEST(RecorderCommands, TheCoresCommandsAndParametersAreNotTheRecorders) {
  for (auto c : {msg::SimCommand::START, msg::SimCommand::PAUSE, msg::SimCommand::RESET, msg::SimCommand::LOAD_SCENARIO,
                 msg::SimCommand::INJECT_FAULT}) {
    EXPECT_EQ(recorder_command(command(c, "recorder_pause", 1.0)), RecorderCommand::kNone);
  }
  EXPECT_EQ(recorder_command(command(msg::SimCommand::SET_PARAMETER, "deck_mu", 0.3)), RecorderCommand::kNone);
  EXPECT_EQ(recorder_command(command(msg::SimCommand::SET_PARAMETER, "recorder_pause", std::nan(""))),
            RecorderCommand::kNone);
}

}  // namespace
}  // namespace deckhand::record
