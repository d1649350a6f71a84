// Writer<T>: a DataWriter of the process's Publisher for IDL type T on its contract topic
// (TopicTraits<T>), with QoS from a named data_writer profile of the profiles file.
//
// write() is DataWriter::write. Debian's Fast DDS 2.9 is built without STRICT_REALTIME:
// write() takes mutexes and may block (RELIABLE writers up to max_blocking_time), so never
// call it on a frame thread -- use PublishThread<T>. WriterEndpoint is the untyped base
// (used by RawWriter for recorded bytes).
//
// Ownership (EXCLUSIVE topics: RsdCommand, topic_traits.hpp): set_ownership_strength()
// changes the writer's strength at run time (DataWriter::set_qos; OWNERSHIP_STRENGTH is a
// mutable policy, Fast DDS 2.9 announces it through discovery and its readers re-elect the
// owner of each instance); unregister() tells the readers this writer no longer writes that
// instance (the owner unregistering hands the instance to the next writer at once).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/topic_traits.hpp"

namespace eprosima::fastdds::dds {
class DataWriter;
}

namespace deckhand::dds {

class WriterEndpoint {
 public:
  // Throws DdsError naming the profile and the profiles file when the profile is missing or
  // its QoS is rejected.
  WriterEndpoint(Participant& participant, const std::string& topic,
                 eprosima::fastdds::dds::TypeSupport type, const std::string& profile);
  ~WriterEndpoint();
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  // Readers currently matched (discovery complete, QoS compatible).
  std::int32_t matched_readers() const;
  // Polls matched_readers() until it reaches `count` or `timeout` passes. Set-up helper.
  bool wait_for_readers(std::int32_t count, std::chrono::milliseconds timeout) const;

  // false when the writer is not EXCLUSIVE or Fast DDS refuses the new QoS. Takes DDS locks.
  bool set_ownership_strength(std::uint32_t strength);
  std::uint32_t ownership_strength() const;

  const std::string& topic_name() const { return topic_; }
  // The profile in use (for an exclusive topic, the EXCLUSIVE variant: endpoint_profile()).
  const std::string& profile() const { return profile_; }
  eprosima::fastdds::dds::DataWriter* native() const { return writer_; }

 protected:
  bool write_untyped(const void* sample);
  bool unregister_untyped(const void* sample);

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string topic_;
  std::string profile_;
};

template <class T>
class Writer : public WriterEndpoint {
 public:
  explicit Writer(Participant& participant,
                  const std::string& profile = TopicTraits<T>::writer_profile,
                  const std::string& topic = TopicTraits<T>::topic)
      : WriterEndpoint(participant, topic,
                       eprosima::fastdds::dds::TypeSupport(new typename TopicTraits<T>::PubSubType()),
                       profile) {}

  // DataWriter::write: true when accepted. May block; not for a frame thread.
  bool write(const T& sample) { return write_untyped(&sample); }
  // DataWriter::unregister_instance of the sample's key: true when accepted.
  bool unregister(const T& sample) { return unregister_untyped(&sample); }
};

}  // namespace deckhand::dds
