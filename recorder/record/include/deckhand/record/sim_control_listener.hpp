// SimControlListener: hears the SimControl commands a station or `deckhand control` sends, for
// the recorder and the replay (docs/dds_contract.md, "SimControl for the recorder and the
// replay"). A reader of the generated SimControl type with sim_core's own QoS
// (deckhand_control_reader: reliable, so a command is not lost) on a participant of its own:
// the recorder's and the replay's participants register SimControl as a raw type, and one
// participant holds one type support per name (raw_payload.hpp). `on_command` runs on the
// listener's thread, once per command, in the order sent; it must be quick and not throw.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "deckhand/dds/participant.hpp"
#include "deckhand_idl/deckhand.h"

namespace deckhand::record {

class SimControlListener {
 public:
  using Callback = std::function<void(const msg::SimControl& command)>;
  // Joins the domain of `participant` (name and profile as given). Throws dds::DdsError.
  SimControlListener(const dds::ParticipantOptions& participant, Callback on_command);
  ~SimControlListener();  // stops the thread before the reader goes
  SimControlListener(const SimControlListener&) = delete;
  SimControlListener& operator=(const SimControlListener&) = delete;

  std::uint64_t received() const;
  std::int32_t matched_writers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deckhand::record
