#include "deckhand/record/recorder.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <thread>

#include "deckhand/mcap/records.hpp"
#include "deckhand/record/event_window.hpp"
#include "deckhand/record/idl_text.hpp"
#include "deckhand/record/recorder_commands.hpp"
#include "deckhand/record/sim_control_listener.hpp"

namespace deckhand::record {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t wall_now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

}  // namespace

Recorder::Recorder(RecorderOptions options) : options_(std::move(options)), queue_(options_.queue_max_samples) {
  capture_ = std::make_unique<DdsCapture>(options_.capture, queue_);
  const auto& topics = capture_->topics();
  written_ = std::make_unique<std::atomic<std::uint64_t>[]>(topics.size());
  discarded_ = std::make_unique<std::atomic<std::uint64_t>[]>(topics.size());
  if (options_.writer.profile.empty()) options_.writer.profile = "deckhand";
  writer_ = std::make_unique<mcap::RotatingWriter>(options_.out_path, options_.writer, options_.rotation);
  std::map<std::string, std::uint16_t> schema_of_type;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    written_[i].store(0);
    discarded_[i].store(0);
    const ContractTopic& t = *topics[i];
    auto it = schema_of_type.find(t.type_name);
    if (it == schema_of_type.end()) {
      it = schema_of_type.emplace(t.type_name, writer_->add_schema(t.type_name, mcap::kSchemaEncodingOmgIdl, idl_text()))
               .first;
    }
    std::map<std::string, std::string> meta = options_.channel_metadata;
    meta["dds_type"] = t.type_name;
    meta["dds_reader_profile"] = options_.capture.reader_profile;
    channel_of_topic_.push_back(writer_->add_channel(it->second, t.topic, mcap::kMessageEncodingCdr, meta));
  }
  event_channel_ = writer_->add_channel(0, kEventTopic, "json", options_.channel_metadata);
  paused_.store(options_.start_paused);
  capture_->start();
  if (options_.sim_control) {
    dds::ParticipantOptions po = options_.capture.participant;
    po.name += "_control";
    control_ = std::make_unique<SimControlListener>(po, [this](const msg::SimControl& c) {
      const RecorderCommand rc = recorder_command(c);
      if (rc == RecorderCommand::kPause) pause();
      if (rc == RecorderCommand::kResume) resume();
      if (rc == RecorderCommand::kMarkEvent) mark_event();
      if (rc != RecorderCommand::kNone) control_commands_.fetch_add(1);
    });
  }
}

Recorder::~Recorder() {
  control_.reset();
  if (thread_.joinable()) finish();
  capture_->stop();
  if (!finished_) {
    try {
      writer_->close();
    } catch (...) {
      // destructor: the .part file stays (recoverable)
    }
  }
}

void Recorder::write_sample(const CapturedSample& s) {
  writer_->write(channel_of_topic_[s.topic_index], s.sequence, s.log_time_ns, s.publish_time_ns, s.bytes.data(),
                 s.bytes.size());
  written_[s.topic_index].fetch_add(1, std::memory_order_relaxed);
  written_total_.fetch_add(1, std::memory_order_relaxed);
}

void Recorder::write_event(std::uint64_t n, std::uint64_t log_time_ns) {
  std::ostringstream os;
  os << "{\"event\": " << n << ", \"label\": \"mark\"}";
  const std::string text = os.str();
  writer_->write(event_channel_, static_cast<std::uint32_t>(n), log_time_ns, log_time_ns,
                 reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

RecorderReport Recorder::run(const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  const auto until = options_.duration_s ? t0 + std::chrono::duration_cast<Clock::duration>(
                                                    std::chrono::duration<double>(*options_.duration_s))
                                         : Clock::time_point::max();
  std::unique_ptr<EventWindow> window;
  if (options_.event_window_s > 0.0) window = std::make_unique<EventWindow>(options_.event_window_s);
  std::vector<CapturedSample> batch;
  auto handle = [&](std::vector<CapturedSample>& b) {
    for (auto& s : b) {
      if (paused_.load(std::memory_order_relaxed)) {
        discarded_[s.topic_index].fetch_add(1, std::memory_order_relaxed);
      } else if (window) {
        written_[s.topic_index].fetch_add(1, std::memory_order_relaxed);
        window->push(std::move(s));
      } else {
        write_sample(s);
      }
    }
    b.clear();
  };
  auto handle_events = [&] {
    const std::uint64_t want = events_requested_.load();
    while (events_done_.load() < want) {
      const std::uint64_t n = events_done_.fetch_add(1) + 1;
      if (window) {
        for (const auto& s : window->take_all()) {
          writer_->write(channel_of_topic_[s.topic_index], s.sequence, s.log_time_ns, s.publish_time_ns, s.bytes.data(),
                         s.bytes.size());
          written_total_.fetch_add(1, std::memory_order_relaxed);
        }
      }
      write_event(n, wall_now_ns());
      writer_->flush();  // an event is worth a chunk of its own on disk at once
    }
  };
  while (!stop.load() && !stop_requested_.load() && Clock::now() < until) {
    queue_.pop_all(batch, std::chrono::milliseconds(50));
    handle(batch);
    handle_events();
    writer_->tick();
  }
  // Whatever DDS has handed over: stop taking, then write the rest.
  capture_->stop();
  queue_.pop_all(batch, std::chrono::milliseconds(0));
  handle(batch);
  handle_events();
  if (window) window_dropped_ = window->dropped_for_size();
  final_ = report();  // counters before close (matched writers still known)
  writer_->close();
  finished_ = true;
  final_.files = writer_->closed_files();
  return final_;
}

void Recorder::start() {
  own_stop_.store(false);
  thread_ = std::thread([this] { run(own_stop_); });
}

RecorderReport Recorder::finish() {
  own_stop_.store(true);
  queue_.notify();
  if (thread_.joinable()) thread_.join();
  return final_;
}

std::int32_t Recorder::matched_writers(const std::string& topic) const {
  const auto& t = capture_->topics();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i]->topic == topic) return capture_->matched_writers(i);
  }
  return 0;
}

namespace {

// Polls `done` every 10 ms until it holds (true) or `timeout_s` has passed (false).
template <class Predicate>
bool poll_until(Predicate done, double timeout_s) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    if (done()) return true;
    if (Clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

bool Recorder::wait_for_writers(const std::vector<std::string>& topics, double timeout_s) const {
  return poll_until([&] { return std::all_of(topics.begin(), topics.end(), [&](const std::string& t) { return matched_writers(t) > 0; }); },
                    timeout_s);
}

bool Recorder::wait_for_writers_gone(const std::vector<std::string>& topics, double timeout_s) const {
  return poll_until([&] { return std::none_of(topics.begin(), topics.end(), [&](const std::string& t) { return matched_writers(t) > 0; }); },
                    timeout_s);
}

RecorderReport Recorder::report() const {
  RecorderReport r;
  const auto counters = capture_->counters();
  for (std::size_t i = 0; i < counters.size(); ++i) {
    TopicReport t;
    t.topic = counters[i].topic;
    t.received = counters[i].received;
    t.written = written_[i].load(std::memory_order_relaxed);
    t.discarded_paused = discarded_[i].load(std::memory_order_relaxed);
    t.matched_writers = counters[i].status.matched_writers;
    t.sequence_gaps = counters[i].sequence_gaps;
    t.dds_lost = counters[i].status.samples_lost;
    t.dds_rejected = counters[i].status.samples_rejected;
    r.topics.push_back(t);
  }
  r.written = written_total_.load(std::memory_order_relaxed);
  r.queue_dropped = queue_.dropped();
  r.queue_high_water = queue_.high_water();
  r.events = events_done_.load();
  r.window_dropped = window_dropped_;
  r.sim_control_commands = control_commands_.load();
  if (finished_) r.files = writer_->closed_files();
  return r;
}

bool RecorderReport::lossless() const {
  if (queue_dropped != 0 || window_dropped != 0) return false;
  for (const auto& t : topics) {
    if (t.sequence_gaps != 0 || t.dds_lost != 0 || t.dds_rejected != 0) return false;
  }
  return true;
}

std::string RecorderReport::describe() const {
  std::ostringstream os;
  os << "record: " << written << " messages written";
  if (events) os << ", " << events << " event marks";
  if (sim_control_commands) os << ", " << sim_control_commands << " SimControl commands";
  os << "; queue high water " << queue_high_water << ", dropped " << queue_dropped << "\n";
  for (const auto& t : topics) {
    os << "  " << t.topic << ": received " << t.received << ", written " << t.written;
    if (t.discarded_paused) os << ", discarded while paused " << t.discarded_paused;
    os << ", missing from the writers' sequence " << t.sequence_gaps << ", DDS lost " << t.dds_lost << ", rejected "
       << t.dds_rejected << "\n";
  }
  for (const auto& f : files) os << "  file " << f << "\n";
  os << (lossless() ? "record: nothing lost\n" : "record: LOSSES (see above)\n");
  return os.str();
}

}  // namespace deckhand::record
