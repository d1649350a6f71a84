#include "deckhand/dds/writer.hpp"

#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "deckhand/dds/dds_error.hpp"
#include "participant_core.hpp"

namespace deckhand::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

WriterEndpoint::WriterEndpoint(Participant& participant, const std::string& topic,
                               fdds::TypeSupport type, const std::string& profile)
    : core_(participant.core()), topic_(topic), profile_(endpoint_profile(topic, profile)) {
  fdds::Topic* t = participant.topic(topic, std::move(type));
  fdds::DataWriterQos qos;
  if (core_->publisher->get_datawriter_qos_from_profile(profile_, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("deckhand::dds: no data_writer profile '" + profile_ + "' in '" +
                   core_->profiles_file + "' (topic '" + topic + "')");
  }
  if (exclusive_topic(topic) && qos.ownership().kind != fdds::EXCLUSIVE_OWNERSHIP_QOS) {
    throw DdsError("deckhand::dds: topic '" + topic + "' has EXCLUSIVE ownership, but data_writer profile '" +
                   profile_ + "' of '" + core_->profiles_file + "' is SHARED (it would match no reader)");
  }
  writer_ = core_->publisher->create_datawriter(t, qos);
  if (writer_ == nullptr) {
    throw DdsError("deckhand::dds: cannot create the writer of topic '" + topic +
                   "' with data_writer profile '" + profile_ + "' of '" + core_->profiles_file +
                   "' (see the Fast DDS log above)");
  }
}

WriterEndpoint::~WriterEndpoint() {
  if (writer_ != nullptr) core_->publisher->delete_datawriter(writer_);
}

bool WriterEndpoint::write_untyped(const void* sample) {
  return writer_->write(const_cast<void*>(sample));
}

bool WriterEndpoint::set_ownership_strength(std::uint32_t strength) {
  fdds::DataWriterQos qos = writer_->get_qos();
  if (qos.ownership().kind != fdds::EXCLUSIVE_OWNERSHIP_QOS) return false;
  if (qos.ownership_strength().value == strength) return true;
  qos.ownership_strength().value = strength;
  return writer_->set_qos(qos) == ReturnCode_t::RETCODE_OK;
}

std::uint32_t WriterEndpoint::ownership_strength() const { return writer_->get_qos().ownership_strength().value; }

bool WriterEndpoint::unregister_untyped(const void* sample) {
  return writer_->unregister_instance(const_cast<void*>(sample), fdds::HANDLE_NIL) == ReturnCode_t::RETCODE_OK;
}

std::int32_t WriterEndpoint::matched_readers() const {
  fdds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

bool WriterEndpoint::wait_for_readers(std::int32_t count, std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (matched_readers() < count) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace deckhand::dds
