// The rate at which the station writes RsdCommand while it commands, derived from the
// deadline its command writer's QoS profile offers (deckhand_command_writer: 20 ms; sim_core's
// reader requests the same deadline and skips an owner silent past it). Pure, no DDS.
//   requested 0:          two samples per deadline, 2 / deadline_s (100 Hz for 20 ms), so
//                         one lost or late sample does not yet miss the deadline;
//   requested > 0:        kept if its period 1 / requested is shorter than the deadline,
//                         refused otherwise (std::runtime_error naming the profile, the
//                         deadline and the rate it needs);
//   no deadline (inf):    requested, or kNoDeadlineCommandHz if 0;
//   negative or not finite requested, deadline not positive: refused (std::runtime_error).
#pragma once

#include <string>

namespace deckhand::station {

constexpr double kNoDeadlineCommandHz = 100.0;

// requested_hz: the configured rate (0 = derive); deadline_s: the offered deadline period,
// +inf if the profile offers none; profile: its name, for the message.
double command_rate_hz(double requested_hz, double deadline_s, const std::string& profile);

}  // namespace deckhand::station
