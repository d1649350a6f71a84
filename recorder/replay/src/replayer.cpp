#include "deckhand/replay/replayer.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "deckhand/dds/raw_payload.hpp"
#include "deckhand/dds/writer.hpp"
#include "deckhand/mcap/reader.hpp"
#include "deckhand/realtime/log_histogram.hpp"
#include "deckhand/record/cdr_decode.hpp"
#include "deckhand/record/topic_catalog.hpp"

namespace deckhand::replay {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kClockTopic = "deckhand/SimClock";
constexpr const char* kStateTopic = "deckhand/VehicleState";

}  // namespace

struct Replayer::Impl {
  ReplayOptions o;
  mcap::McapReader reader;
  std::unique_ptr<dds::Participant> participant;
  struct Out {
    std::size_t index;  // into topics
    std::unique_ptr<dds::RawWriter> writer;
  };
  std::map<std::uint16_t, Out> by_channel;
  std::vector<ReplayTopicCount> counts;
  std::vector<std::string> topic_names;
  std::unique_ptr<dds::Writer<msg::SimClock>> clock_writer;
  std::unique_ptr<dds::RawReader> await_reader;
  std::uint64_t first_ns = 0, last_ns = 0;

  // Commands (guarded by m).
  std::mutex m;
  std::condition_variable cv;
  double rate = 1.0;
  std::optional<double> rate_request;
  std::optional<double> seek_request;
  int step_requests = 0;
  bool pause_changed = false;

  explicit Impl(ReplayOptions options) : o(std::move(options)), reader(mcap::McapReader::open(o.path)) {}
};

Replayer::Replayer(ReplayOptions options) {
  if (!(options.rate > 0.0) || !std::isfinite(options.rate)) throw std::invalid_argument("replay: --rate must be > 0");
  if (options.start_s < 0.0) throw std::invalid_argument("replay: --start must be >= 0 s");
  impl_ = std::make_unique<Impl>(std::move(options));
  Impl& im = *impl_;
  im.rate = im.o.rate;
  const auto& stats = im.reader.statistics();
  if (!stats || stats->message_count == 0) throw std::invalid_argument("replay: " + im.o.path + " holds no message");
  im.first_ns = stats->message_start_time_ns;
  im.last_ns = stats->message_end_time_ns;
  im.participant = std::make_unique<dds::Participant>(im.o.participant);
  for (const auto& [id, ch] : im.reader.channels()) {
    const mcap::Schema* schema = im.reader.schema_of(ch);
    if (schema == nullptr || ch.message_encoding != mcap::kMessageEncodingCdr) continue;
    const record::ContractTopic* ct = record::find_contract_type(schema->name);
    if (ct == nullptr || ct->topic != ch.topic || !im.o.filter.selects(ch.topic)) continue;
    if (im.o.publish_clock && ch.topic == kClockTopic) continue;  // the replay's own clock replaces it
    Impl::Out out;
    out.index = im.counts.size();
    out.writer = std::make_unique<dds::RawWriter>(*im.participant, ch.topic, ct->make_raw_type(), im.o.writer_profile);
    im.counts.push_back({ch.topic, 0, 0});
    im.topic_names.push_back(ch.topic);
    im.by_channel.emplace(id, std::move(out));
  }
  if (im.by_channel.empty()) {
    throw std::invalid_argument("replay: " + im.o.path + " has no channel of a contract topic selected by " +
                                im.o.filter.describe());
  }
  if (!im.o.await_topic.empty()) {
    const record::ContractTopic* at = record::find_contract_topic(im.o.await_topic);
    if (at == nullptr || (at->topic != "deckhand/TireForces" && at->topic != "deckhand/RsdCommand")) {
      throw std::invalid_argument("replay: --await takes deckhand/TireForces or deckhand/RsdCommand, not '" +
                                  im.o.await_topic + "'");
    }
    for (const auto& t : im.topic_names) {
      if (t == at->topic) throw std::invalid_argument("replay: --await " + t + " is also replayed (exclude it)");
    }
    im.await_reader = std::make_unique<dds::RawReader>(*im.participant, at->topic, at->make_raw_type(),
                                                       dds::kRecorderReaderProfile);
  }
  if (im.o.publish_clock) im.clock_writer = std::make_unique<dds::Writer<msg::SimClock>>(*im.participant);
  paused_.store(im.o.start_paused);
}

Replayer::~Replayer() = default;

std::vector<std::string> Replayer::topics() const { return impl_->topic_names; }
double Replayer::duration_s() const { return static_cast<double>(impl_->last_ns - impl_->first_ns) * 1e-9; }
double Replayer::rate() const {
  std::lock_guard<std::mutex> lk(impl_->m);
  return impl_->rate;
}

void Replayer::pause() {
  std::lock_guard<std::mutex> lk(impl_->m);
  if (!paused_.exchange(true)) impl_->pause_changed = true;
  impl_->cv.notify_all();
}
void Replayer::resume() {
  std::lock_guard<std::mutex> lk(impl_->m);
  if (paused_.exchange(false)) impl_->pause_changed = true;
  impl_->cv.notify_all();
}
void Replayer::toggle_pause() {
  if (paused()) resume();
  else pause();
}
void Replayer::step() {
  std::lock_guard<std::mutex> lk(impl_->m);
  ++impl_->step_requests;
  impl_->cv.notify_all();
}
void Replayer::seek(double position_s) {
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->seek_request = std::max(0.0, position_s);
  impl_->cv.notify_all();
}
void Replayer::set_rate(double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) return;
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->rate_request = rate;
  impl_->cv.notify_all();
}

ReplayReport Replayer::run(const std::atomic<bool>& stop) {
  Impl& im = *impl_;
  ReplayReport rep;
  rep.duration_s = duration_s();
  auto stopping = [&] { return stop.load() || stop_requested_.load(); };
  if (im.o.wait_readers > 0) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(im.o.wait_timeout_s));
    for (;;) {
      bool all = true;
      for (const auto& [id, out] : im.by_channel) all = all && out.writer->matched_readers() >= im.o.wait_readers;
      if (all) break;
      if (Clock::now() >= until || stopping()) {
        rep.readers_found = false;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::vector<std::string> topics = im.topic_names;
  realtime::LogHistogram timing;
  std::uint64_t newest_step = 0;
  const auto clock_period_ns = static_cast<std::uint64_t>(std::llround(im.o.clock_period_s * 1e9));
  std::uint64_t next_clock_ns = 0;  // log time of the next SimClock
  Clock::time_point anchor_wall;
  std::uint64_t anchor_log = 0;
  std::uint64_t pos_ns = im.first_ns + static_cast<std::uint64_t>(std::llround(im.o.start_s * 1e9));
  const std::optional<std::uint64_t> end_ns =
      im.o.end_s ? std::optional<std::uint64_t>(im.first_ns + static_cast<std::uint64_t>(std::llround(*im.o.end_s * 1e9)))
                 : std::nullopt;
  double rate = im.o.rate;
  auto reanchor = [&](std::uint64_t log_ns) {
    anchor_log = log_ns;
    anchor_wall = Clock::now();
  };
  auto position_now = [&]() -> std::uint64_t {
    if (paused_.load()) return anchor_log;
    const double dt = std::chrono::duration<double>(Clock::now() - anchor_wall).count() * rate;
    return anchor_log + static_cast<std::uint64_t>(std::max(0.0, dt) * 1e9);
  };
  auto publish_clock = [&](std::uint64_t log_ns) {
    if (!im.clock_writer) return;
    msg::SimClock c;
    c.stamp().step(newest_step);
    c.stamp().sim_time_s(static_cast<double>(log_ns - std::min(log_ns, im.first_ns)) * 1e-9);
    c.rate_factor(rate);
    c.paused(paused_.load());
    im.clock_writer->write(c);
    next_clock_ns = log_ns + clock_period_ns;
  };

  bool done = false;
  while (!done && !stopping()) {
    mcap::MessageCursor cursor = im.reader.messages({topics, pos_ns, end_ns});
    reanchor(pos_ns);
    publish_clock(pos_ns);
    mcap::MessageView msgv;
    bool restart = false;
    dds::RawSample sample;
    while (!restart && !stopping() && cursor.next(msgv)) {
      auto it = im.by_channel.find(msgv.channel->id);
      if (it == im.by_channel.end()) continue;
      bool stepped = false;
      Clock::time_point due;
      // Wait until the message is due, applying commands.
      for (;;) {
        std::unique_lock<std::mutex> lk(im.m);
        if (im.seek_request) {
          pos_ns = im.first_ns + static_cast<std::uint64_t>(std::llround(*im.seek_request * 1e9));
          im.seek_request.reset();
          restart = true;
          break;
        }
        if (im.rate_request) {
          const std::uint64_t p = position_now();
          rate = *im.rate_request;
          im.rate = rate;
          im.rate_request.reset();
          reanchor(p);
          lk.unlock();
          publish_clock(p);
          continue;
        }
        if (im.pause_changed) {
          im.pause_changed = false;
          // Pausing freezes the position where it is; resuming continues from there.
          const double dt = std::chrono::duration<double>(Clock::now() - anchor_wall).count() * rate;
          const std::uint64_t p = paused_.load() ? anchor_log + static_cast<std::uint64_t>(std::max(0.0, dt) * 1e9)
                                                 : anchor_log;
          reanchor(std::min(p, std::max(anchor_log, msgv.log_time_ns)));
          lk.unlock();
          publish_clock(anchor_log);
          continue;
        }
        if (stopping()) break;
        if (paused_.load()) {
          if (im.step_requests > 0) {
            --im.step_requests;
            stepped = true;
            break;
          }
          im.cv.wait_for(lk, std::chrono::milliseconds(50));
          continue;
        }
        due = anchor_wall + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(static_cast<double>(msgv.log_time_ns - std::min(msgv.log_time_ns, anchor_log)) * 1e-9 / rate));
        const auto now = Clock::now();
        if (now >= due) break;
        lk.unlock();
        // Clock samples that fall before this message.
        const std::uint64_t p = position_now();
        if (im.clock_writer && p >= next_clock_ns) publish_clock(p);
        const auto wake = std::min(due, now + std::chrono::milliseconds(20));
        std::unique_lock<std::mutex> lk2(im.m);
        im.cv.wait_until(lk2, wake, [&] {
          return im.seek_request.has_value() || im.rate_request.has_value() || im.pause_changed || stopping();
        });
      }
      if (restart || stopping()) break;
      sample.bytes.assign(msgv.data, msgv.data + msgv.size);
      Impl::Out& out = it->second;
      if (out.writer->write(sample)) {
        ++im.counts[out.index].published;
        ++rep.published;
      } else {
        ++im.counts[out.index].write_failures;
      }
      if (!stepped) timing.add(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - due).count());
      if (im.await_reader) {
        std::optional<std::uint64_t> k;
        if (msgv.channel->topic == kStateTopic) {
          msg::VehicleState s;
          if (record::decode_cdr(msgv.data, msgv.size, s)) k = s.stamp().step();
        } else if (msgv.channel->topic == "deckhand/RsdState") {
          msg::RsdState s;
          if (record::decode_cdr(msgv.data, msgv.size, s)) k = s.stamp().step();
        }
        if (k) {
          ++rep.answers_awaited;
          const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(im.o.await_timeout_s));
          bool answered = false;
          dds::RawSample answer;
          while (!answered && !stopping()) {
            while (im.await_reader->take_next(answer)) {
              msg::RsdCommand c;
              msg::TireForces f;
              const bool cmd = im.await_reader->topic_name() == "deckhand/RsdCommand";
              const bool ok = cmd ? record::decode_cdr(answer.bytes.data(), answer.bytes.size(), c)
                                  : record::decode_cdr(answer.bytes.data(), answer.bytes.size(), f);
              if (ok && (cmd ? c.stamp().step() : f.stamp().step()) >= *k) answered = true;
            }
            if (answered) break;
            if (Clock::now() >= until) {
              ++rep.answer_timeouts;
              break;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(50));
          }
          // The wait is the consumer's time, not the replay's lateness: continue from here.
          reanchor(msgv.log_time_ns);
        }
      }
      if (msgv.channel->topic == kStateTopic) {
        msg::VehicleState s;
        if (record::decode_cdr(msgv.data, msgv.size, s)) newest_step = s.stamp().step();
      }
      position_s_.store(static_cast<double>(msgv.log_time_ns - im.first_ns) * 1e-9);
      if (stepped) {
        reanchor(msgv.log_time_ns);
        publish_clock(msgv.log_time_ns);
      } else if (im.clock_writer && msgv.log_time_ns >= next_clock_ns) {
        publish_clock(msgv.log_time_ns);
      }
    }
    if (restart) continue;
    if (im.o.loop && !stopping()) {
      ++rep.loops;
      pos_ns = im.first_ns + static_cast<std::uint64_t>(std::llround(im.o.start_s * 1e9));
      continue;
    }
    done = true;
  }
  rep.topics = im.counts;
  rep.timing_p50_ns = timing.percentile(0.5);
  rep.timing_p99_ns = timing.percentile(0.99);
  rep.timing_max_ns = timing.max();
  return rep;
}

std::string ReplayReport::describe() const {
  std::ostringstream os;
  os << "replay: " << published << " messages published";
  if (loops) os << " (" << loops << " loops)";
  os << "; timing error (written - due) p50 " << static_cast<double>(timing_p50_ns) * 1e-3 << " us, p99 "
     << static_cast<double>(timing_p99_ns) * 1e-3 << " us, max " << static_cast<double>(timing_max_ns) * 1e-3 << " us\n";
  for (const auto& t : topics) {
    os << "  " << t.topic << ": " << t.published;
    if (t.write_failures) os << " (" << t.write_failures << " writes failed)";
    os << "\n";
  }
  if (answers_awaited) os << "  lockstep: " << answers_awaited << " answers awaited, " << answer_timeouts << " timed out\n";
  if (!readers_found) os << "replay: warning: not every writer had its readers when the replay started\n";
  return os.str();
}

}  // namespace deckhand::replay
