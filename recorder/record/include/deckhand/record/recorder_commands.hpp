// The recorder's SimControl commands (docs/dds_contract.md, "SimControl for the recorder and
// the replay"): SET_PARAMETER with an argument of the recorder's own, so that a START or PAUSE
// meant for the core never pauses a recording, and a core (whose parameters are deck_mu and
// ship_motion_scale, sim_core/node sim_commands.hpp) refuses them without any other effect:
//   recorder_pause   value != 0 pauses, 0 resumes (samples arriving meanwhile are counted as
//                    "discarded while paused", not as lost)
//   recorder_event   marks an event (value ignored), as SIGUSR1 does
// Any vehicle_id is accepted (send them to vehicle 0, which no core uses, to keep a core's
// refusal count clean). Every other command is not the recorder's: kNone.
#pragma once

#include "deckhand_idl/deckhand.h"

namespace deckhand::record {

inline constexpr const char* kRecorderPauseParameter = "recorder_pause";
inline constexpr const char* kRecorderEventParameter = "recorder_event";

enum class RecorderCommand { kNone, kPause, kResume, kMarkEvent };

RecorderCommand recorder_command(const msg::SimControl& c);

}  // namespace deckhand::record
