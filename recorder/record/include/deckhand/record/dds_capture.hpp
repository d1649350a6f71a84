// DdsCapture: the recorder's DDS side. One Participant of its own (raw payload types need one:
// raw_payload.hpp), one RawReader per selected contract topic (QoS profile
// deckhand_recorder_reader: BEST_EFFORT, which matches best-effort and reliable writers and
// never slows a writer), and one thread that waits on a WaitSet over all readers and takes
// every sample into a SampleQueue, stamped with its DDS reception time (log time) and its
// source timestamp (publish time). The thread never touches a file.
//
// Losses are counted where they can happen: gaps in each writer's DDS sequence numbers as
// the samples are taken (the recorder's own count: it also sees samples a KEEP_LAST reader
// history overwrote, which DDS does not report), SAMPLE_LOST and SAMPLE_REJECTED as DDS
// reports them, and the queue's own drops (the writing thread fell behind by max_samples).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/raw_payload.hpp"
#include "deckhand/record/sample_queue.hpp"
#include "deckhand/record/topic_catalog.hpp"
#include "deckhand/record/topic_filter.hpp"

namespace deckhand::record {

// The recorder's participant profile (transport/dds/deckhand_profiles.xml): deckhand_local
// with a 4 MiB UDP receive buffer, because each same-host sample arrives over SHM and UDP and
// a drop on either path while the other lags loses it (recorder/README.md).
inline constexpr const char* kRecorderParticipantProfile = "deckhand_recorder_local";

// Participant options with a name and profile and every other field at its default.
inline dds::ParticipantOptions named(const std::string& name, const std::string& profile = dds::kLocalProfile) {
  dds::ParticipantOptions o;
  o.name = name;
  o.profile = profile;
  return o;
}

struct CaptureOptions {
  dds::ParticipantOptions participant = named("deckhand_recorder", kRecorderParticipantProfile);
  std::string reader_profile = dds::kRecorderReaderProfile;
  TopicFilter filter;
  // Sleep between drains while samples keep coming, s; 0: back to the WaitSet after each
  // drain (a wake-up per sample when the thread keeps up). `deckhand record` uses 1 ms
  // (--take-poll; measured by record_bench); `launch --record` keeps 0 (a real-time run at
  // 1 kHz: not yet measured with polling on a heavily loaded machine).
  double take_poll_period_s = 0.0;
};

struct TopicCounters {
  std::string topic;
  std::string type_name;
  std::uint64_t received = 0;
  std::uint64_t sequence_gaps = 0;  // samples missing between those taken, summed over writers
  dds::ReaderStatus status;  // matched writers, lost and rejected samples
};

class DdsCapture {
 public:
  // Creates the participant and the readers (throws dds::DdsError; std::invalid_argument when
  // the filter selects no contract topic). Samples flow into `queue` once start() is called.
  DdsCapture(const CaptureOptions& options, SampleQueue& queue);
  ~DdsCapture();  // stops the thread, then deletes the readers
  DdsCapture(const DdsCapture&) = delete;
  DdsCapture& operator=(const DdsCapture&) = delete;

  void start();
  void stop();

  // The selected topics, in the order of CapturedSample::topic_index.
  const std::vector<const ContractTopic*>& topics() const { return topics_; }
  std::vector<TopicCounters> counters() const;
  std::int32_t matched_writers(std::size_t topic_index) const;
  std::uint32_t domain_id() const { return participant_->domain_id(); }

 private:
  struct Impl;
  void run();
  std::chrono::microseconds poll_period_;
  std::unique_ptr<dds::Participant> participant_;
  std::vector<const ContractTopic*> topics_;
  std::vector<std::unique_ptr<dds::RawReader>> readers_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> received_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> gaps_;
  SampleQueue& queue_;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
};

}  // namespace deckhand::record
