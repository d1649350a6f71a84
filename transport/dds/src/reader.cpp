#include "deckhand/dds/reader.hpp"

#include <fastdds/dds/core/status/BaseStatus.hpp>
#include <fastdds/dds/core/status/DeadlineMissedStatus.hpp>
#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "deckhand/dds/dds_error.hpp"
#include "participant_core.hpp"

namespace deckhand::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

ReaderEndpoint::ReaderEndpoint(Participant& participant, const std::string& topic,
                               fdds::TypeSupport type, const std::string& profile)
    : core_(participant.core()), topic_(topic), profile_(endpoint_profile(topic, profile)) {
  fdds::Topic* t = participant.topic(topic, std::move(type));
  fdds::DataReaderQos qos;
  if (core_->subscriber->get_datareader_qos_from_profile(profile_, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("deckhand::dds: no data_reader profile '" + profile_ + "' in '" +
                   core_->profiles_file + "' (topic '" + topic + "')");
  }
  if (exclusive_topic(topic) && qos.ownership().kind != fdds::EXCLUSIVE_OWNERSHIP_QOS) {
    throw DdsError("deckhand::dds: topic '" + topic + "' has EXCLUSIVE ownership, but data_reader profile '" +
                   profile_ + "' of '" + core_->profiles_file + "' is SHARED (it would match no writer)");
  }
  reader_ = core_->subscriber->create_datareader(t, qos);
  if (reader_ == nullptr) {
    throw DdsError("deckhand::dds: cannot create the reader of topic '" + topic +
                   "' with data_reader profile '" + profile_ + "' of '" + core_->profiles_file +
                   "' (see the Fast DDS log above)");
  }
}

ReaderEndpoint::~ReaderEndpoint() {
  if (reader_ != nullptr) core_->subscriber->delete_datareader(reader_);
}

bool ReaderEndpoint::take_next_untyped(void* sample, fdds::SampleInfo* info) {
  fdds::SampleInfo local;
  fdds::SampleInfo* i = info != nullptr ? info : &local;
  while (reader_->take_next_sample(sample, i) == ReturnCode_t::RETCODE_OK) {
    if (i->valid_data) return true;  // else a dispose / unregister notice: skip
  }
  return false;
}

ReaderStatus ReaderEndpoint::status() const {
  ReaderStatus s;
  fdds::SubscriptionMatchedStatus matched;
  if (reader_->get_subscription_matched_status(matched) == ReturnCode_t::RETCODE_OK) {
    s.matched_writers = matched.current_count;
  }
  fdds::LivelinessChangedStatus liveliness;
  if (reader_->get_liveliness_changed_status(liveliness) == ReturnCode_t::RETCODE_OK) {
    s.alive_writers = liveliness.alive_count;
  }
  fdds::RequestedDeadlineMissedStatus deadline;
  if (reader_->get_requested_deadline_missed_status(deadline) == ReturnCode_t::RETCODE_OK) {
    s.deadline_missed = static_cast<std::uint64_t>(deadline.total_count);
  }
  fdds::SampleLostStatus lost;
  if (reader_->get_sample_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
    s.samples_lost = static_cast<std::uint64_t>(lost.total_count);
  }
  fdds::SampleRejectedStatus rejected;
  if (reader_->get_sample_rejected_status(rejected) == ReturnCode_t::RETCODE_OK) {
    s.samples_rejected = static_cast<std::uint64_t>(rejected.total_count);
  }
  return s;
}

}  // namespace deckhand::dds
