#include "deckhand/record/recorder_commands.hpp"

#include <cmath>
#include <string_view>

namespace deckhand::record {

RecorderCommand recorder_command(const msg::SimControl& c) {
  if (c.command() != msg::SimCommand::SET_PARAMETER) return RecorderCommand::kNone;
  const std::string_view name(c.argument().c_str(), c.argument().size());
  if (name == kRecorderPauseParameter) {
    if (!std::isfinite(c.value())) return RecorderCommand::kNone;
    return c.value() != 0.0 ? RecorderCommand::kPause : RecorderCommand::kResume;
  }
  if (name == kRecorderEventParameter) return RecorderCommand::kMarkEvent;
  return RecorderCommand::kNone;
}

}  // namespace deckhand::record
