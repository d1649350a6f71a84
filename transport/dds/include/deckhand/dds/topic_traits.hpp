// TopicTraits<T>: the topic name and QoS profiles each IDL type travels with, so a node
// writes `Writer<msg::VehicleState> w(participant);` and gets the contract's topic and QoS.
//
//   type          topic                    writer / reader profile (deckhand_profiles.xml)
//   VehicleState  deckhand/VehicleState    deckhand_frame_writer / _reader
//   TireForces    deckhand/TireForces      deckhand_frame_writer / _reader
//   RsdState      deckhand/RsdState        deckhand_frame_writer / _reader
//   RsdCommand    deckhand/RsdCommand      deckhand_command_writer / _reader
//   SimControl    deckhand/SimControl      deckhand_control_writer / _reader
//   ShipMotion    deckhand/ShipMotion      deckhand_stream_writer / _reader
//   SimClock      deckhand/SimClock        deckhand_stream_writer / _reader
//   Health        deckhand/Health          deckhand_stream_writer / _reader
// Lockstep runs pass kLockstepWriterProfile / kLockstepReaderProfile for the frame topics.
//
// RsdCommand is an EXCLUSIVE-ownership topic (one controller at a time: every reader takes a
// vehicle's commands only from the strongest live writer; docs/dds_contract.md). An
// EXCLUSIVE endpoint does not match a SHARED one, so each role profile used on it has an
// EXCLUSIVE variant: endpoint_profile() maps deckhand_lockstep_writer/_reader,
// deckhand_recorder_reader and deckhand_replay_writer to their _command_ profiles for that
// topic; Writer / Reader / RawWriter / RawReader call it, so no call site names them, and
// refuse an endpoint of an exclusive topic whose profile is not EXCLUSIVE.
//
// Also vehicle_key(sample): the @key vehicle_id, 0 for unkeyed types.
// Copying any of these types never allocates: arrays are std::array and bounded strings
// are eprosima::fastrtps::fixed_string<N> (inline storage).
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include "deckhand_idl/deckhandPubSubTypes.h"

namespace deckhand::dds {

inline constexpr const char* kLockstepWriterProfile = "deckhand_lockstep_writer";
inline constexpr const char* kLockstepReaderProfile = "deckhand_lockstep_reader";
inline constexpr const char* kRecorderReaderProfile = "deckhand_recorder_reader";
inline constexpr const char* kReplayWriterProfile = "deckhand_replay_writer";

// Ownership strengths on RsdCommand: every controller's base (deckhand_command_writer and
// its variants) and the station's while a browser holds control.
inline constexpr std::uint32_t kCommandBaseStrength = 10;
inline constexpr std::uint32_t kCommandTakeoverStrength = 100;

// true for the topics of EXCLUSIVE ownership (deckhand/RsdCommand).
inline bool exclusive_topic(const std::string& topic) { return topic == "deckhand/RsdCommand"; }

// The profile an endpoint of `topic` uses for the role profile `profile` (see the header).
inline std::string endpoint_profile(const std::string& topic, const std::string& profile) {
  if (!exclusive_topic(topic)) return profile;
  if (profile == "deckhand_lockstep_writer") return "deckhand_lockstep_command_writer";
  if (profile == "deckhand_lockstep_reader") return "deckhand_lockstep_command_reader";
  if (profile == "deckhand_recorder_reader") return "deckhand_recorder_command_reader";
  if (profile == "deckhand_replay_writer") return "deckhand_replay_command_writer";
  return profile;
}

template <class T>
struct TopicTraits;  // specialised for each IDL topic type below

#define DECKHAND_DDS_TOPIC(Type, role)                                      \
  template <>                                                               \
  struct TopicTraits<msg::Type> {                                           \
    using PubSubType = msg::Type##PubSubType;                               \
    static constexpr const char* topic = "deckhand/" #Type;                 \
    static constexpr const char* writer_profile = "deckhand_" role "_writer"; \
    static constexpr const char* reader_profile = "deckhand_" role "_reader"; \
  };

DECKHAND_DDS_TOPIC(VehicleState, "frame")
DECKHAND_DDS_TOPIC(TireForces, "frame")
DECKHAND_DDS_TOPIC(RsdState, "frame")
DECKHAND_DDS_TOPIC(RsdCommand, "command")
DECKHAND_DDS_TOPIC(SimControl, "control")
DECKHAND_DDS_TOPIC(ShipMotion, "stream")
DECKHAND_DDS_TOPIC(SimClock, "stream")
DECKHAND_DDS_TOPIC(Health, "stream")

#undef DECKHAND_DDS_TOPIC

namespace detail {
template <class T, class = void>
struct HasVehicleId : std::false_type {};
template <class T>
struct HasVehicleId<T, std::void_t<decltype(std::declval<const T&>().vehicle_id())>>
    : std::true_type {};
}  // namespace detail

// The vehicle a sample belongs to (its @key), 0 for types without a vehicle_id.
template <class T>
std::uint32_t vehicle_key(const T& sample) noexcept {
  if constexpr (detail::HasVehicleId<T>::value) {
    return sample.vehicle_id();
  } else {
    (void)sample;
    return 0;
  }
}

}  // namespace deckhand::dds
