#include "deckhand/record/dds_capture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "deckhand/dds/thread_options.hpp"

namespace deckhand::record {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::uint64_t wall_now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// Samples per loaned take: one history lock per batch instead of one per sample.
constexpr std::int32_t kTakeBatch = 256;

std::uint64_t time_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  const std::int64_t ns = t.to_ns();
  return ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
}

}  // namespace

struct DdsCapture::Impl {
  fdds::WaitSet wait_set;
  fdds::GuardCondition stop;
  std::atomic<bool> running{false};
};

DdsCapture::DdsCapture(const CaptureOptions& options, SampleQueue& queue)
    : poll_period_(std::chrono::microseconds(std::llround(std::max(0.0, options.take_poll_period_s) * 1e6))),
      queue_(queue),
      impl_(std::make_unique<Impl>()) {
  for (const auto& t : contract_topics()) {
    if (options.filter.selects(t.topic)) topics_.push_back(&t);
  }
  if (topics_.empty()) {
    throw std::invalid_argument("record: the topic selection (" + options.filter.describe() +
                                ") matches no topic of the contract");
  }
  participant_ = std::make_unique<dds::Participant>(options.participant);
  received_ = std::make_unique<std::atomic<std::uint64_t>[]>(topics_.size());
  gaps_ = std::make_unique<std::atomic<std::uint64_t>[]>(topics_.size());
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    received_[i].store(0);
    gaps_[i].store(0);
    readers_.push_back(std::make_unique<dds::RawReader>(*participant_, topics_[i]->topic, topics_[i]->make_raw_type(),
                                                        options.reader_profile));
  }
}

DdsCapture::~DdsCapture() {
  stop();
  readers_.clear();
}

void DdsCapture::start() {
  if (impl_->running.exchange(true)) return;
  for (auto& r : readers_) {
    fdds::StatusCondition& c = r->native()->get_statuscondition();
    c.set_enabled_statuses(fdds::StatusMask::data_available());
    impl_->wait_set.attach_condition(c);
  }
  impl_->stop.set_trigger_value(false);
  impl_->wait_set.attach_condition(impl_->stop);
  thread_ = std::thread([this] { run(); });
}

void DdsCapture::stop() {
  if (!impl_->running.exchange(false)) return;
  impl_->stop.set_trigger_value(true);
  if (thread_.joinable()) thread_.join();
  for (auto& r : readers_) impl_->wait_set.detach_condition(r->native()->get_statuscondition());
  impl_->wait_set.detach_condition(impl_->stop);
}

void DdsCapture::run() {
  dds::apply_to_current_thread(dds::ThreadOptions{"rec-dds-take", 0});
  fdds::ConditionSeq active;
  const eprosima::fastrtps::Duration_t timeout(0, 100000000);  // 100 ms: notices stop() even without data
  fdds::LoanableSequence<dds::RawSample> data;
  fdds::SampleInfoSeq infos;
  std::vector<CapturedSample> batch;
  // Newest sequence number taken per (topic, writer).
  std::vector<std::map<eprosima::fastrtps::rtps::GUID_t, std::uint64_t>> newest(readers_.size());
  // Takes everything reader i holds, in loans of up to kTakeBatch samples (one history lock
  // per loan instead of one per sample), into `batch`. Returns the number taken.
  auto drain = [&](std::size_t i) {
    std::size_t n = 0;
    fdds::DataReader* reader = readers_[i]->native();
    while (reader->take(data, infos, kTakeBatch) == ReturnCode_t::RETCODE_OK) {
      std::uint64_t taken = 0;
      for (fdds::LoanableCollection::size_type j = 0; j < infos.length(); ++j) {
        const fdds::SampleInfo& info = infos[j];
        if (!info.valid_data) continue;  // a dispose / unregister notice
        CapturedSample s;
        s.topic_index = static_cast<std::uint16_t>(i);
        const std::uint64_t rx = time_ns(info.reception_timestamp);
        s.log_time_ns = rx != 0 ? rx : wall_now_ns();
        s.publish_time_ns = time_ns(info.source_timestamp);
        const std::uint64_t seq = info.sample_identity.sequence_number().to64long();
        s.sequence = static_cast<std::uint32_t>(seq);
        auto [it, first] = newest[i].try_emplace(info.sample_identity.writer_guid(), seq);
        if (!first) {
          if (seq > it->second + 1) gaps_[i].fetch_add(seq - it->second - 1, std::memory_order_relaxed);
          if (seq > it->second) it->second = seq;
        }
        const auto& bytes = data[j].bytes;
        s.bytes.assign(bytes.begin(), bytes.end());
        batch.push_back(std::move(s));
        ++taken;
      }
      reader->return_loan(data, infos);
      received_[i].fetch_add(taken, std::memory_order_relaxed);
      n += taken;
    }
    return n;
  };
  for (;;) {
    active.clear();
    impl_->wait_set.wait(active, timeout);
    if (impl_->stop.get_trigger_value()) {
      // What DDS delivered before the stop is part of the recording: one last drain.
      for (std::size_t i = 0; i < readers_.size(); ++i) drain(i);
      if (!batch.empty()) queue_.push_batch(batch);
      break;
    }
    // Drain every reader, hand the batch over, and while samples keep coming, let them gather
    // in the reader histories for a poll period instead of waking up once per sample.
    for (;;) {
      std::size_t taken = 0;
      for (std::size_t i = 0; i < readers_.size(); ++i) taken += drain(i);
      if (!batch.empty()) queue_.push_batch(batch);
      if (poll_period_.count() == 0) break;  // wake-up per sample (measurement only)
      if (taken == 0 || impl_->stop.get_trigger_value()) break;
      std::this_thread::sleep_for(poll_period_);
    }
  }
}

std::vector<TopicCounters> DdsCapture::counters() const {
  std::vector<TopicCounters> out;
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    TopicCounters c;
    c.topic = topics_[i]->topic;
    c.type_name = topics_[i]->type_name;
    c.received = received_[i].load(std::memory_order_relaxed);
    c.sequence_gaps = gaps_[i].load(std::memory_order_relaxed);
    c.status = readers_[i]->status();
    out.push_back(c);
  }
  return out;
}

std::int32_t DdsCapture::matched_writers(std::size_t topic_index) const {
  return readers_.at(topic_index)->status().matched_writers;
}

}  // namespace deckhand::record
