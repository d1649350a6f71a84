// SimControl steering of a replay (docs/dds_contract.md, "SimControl for the recorder and the
// replay"): a replay stands where a live core would, so the core's own time commands steer it,
// and SET_PARAMETER arguments of the replay's own do what the keys do:
//   START                           play (resume)            key space
//   PAUSE                           pause                    key space
//   RESET                           back to the start        key 0
//   SET_PARAMETER replay_rate v     rate factor v, 0 < v <= 1000 (x real time)   keys + -
//   SET_PARAMETER replay_seek_s v   to position v s after the first message, v >= 0   keys ] [
//   SET_PARAMETER replay_step n     while paused: publish the next n messages, 1 <= n <= 10000
//                                   (n = 0 counts as 1)      key n
// Any vehicle_id is accepted. LOAD_SCENARIO, INJECT_FAULT and other parameters (deck_mu, ...)
// are a live core's: the replay refuses them (counted, nothing changes), as a core refuses
// replay_* (an unknown parameter to it).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "deckhand/dds/participant.hpp"
#include "deckhand/replay/replayer.hpp"
#include "deckhand_idl/deckhand.h"

namespace deckhand::record {
class SimControlListener;
}

namespace deckhand::replay {

inline constexpr const char* kReplayRateParameter = "replay_rate";
inline constexpr const char* kReplaySeekParameter = "replay_seek_s";
inline constexpr const char* kReplayStepParameter = "replay_step";

struct ReplayCommand {
  enum class Kind { kRefused, kPlay, kPause, kRestart, kRate, kSeek, kStep };
  Kind kind = Kind::kRefused;
  double value = 0.0;   // kRate: factor; kSeek: position, s; kStep: messages
  std::string refusal;  // kRefused: why
};

// What `c` asks of a replay (pure: no DDS).
ReplayCommand replay_command(const msg::SimControl& c);
// Applies a command that is not refused to `replayer` (any thread).
void apply(const ReplayCommand& command, Replayer& replayer);

// Listens to SimControl (a participant of its own, SimControlListener) and applies every
// command to `replayer`, which must outlive this object.
class SimControlSteering {
 public:
  SimControlSteering(Replayer& replayer, const dds::ParticipantOptions& participant);
  ~SimControlSteering();
  SimControlSteering(const SimControlSteering&) = delete;
  SimControlSteering& operator=(const SimControlSteering&) = delete;

  std::uint64_t applied() const { return applied_.load(); }
  std::uint64_t refused() const { return refused_.load(); }
  std::int32_t matched_writers() const;

 private:
  std::atomic<std::uint64_t> applied_{0};
  std::atomic<std::uint64_t> refused_{0};
  std::unique_ptr<record::SimControlListener> listener_;
};

}  // namespace deckhand::replay
