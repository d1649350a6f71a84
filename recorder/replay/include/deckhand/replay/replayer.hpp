// Replayer: republishes a Deckhand recording (MCAP of raw CDR, recorder/README.md) on DDS with
// the original timing: message i goes out at wall time anchor + (log_time_i - log_anchor) /
// rate. The bytes are written exactly as recorded (dds::RawWriter, profile
// deckhand_replay_writer unless told otherwise), so a display or a controller sees a replayed
// stream as a live one. Channels whose schema is not a contract type are skipped (the
// recorder's event channel among them).
//
// A SimClock (topic deckhand/SimClock) goes out every clock_period_s of replay time and on
// every pause, resume and seek: stamp.sim_time_s = replay position (s since the first message
// of the file), stamp.step = the newest replayed VehicleState step, rate_factor, paused. A
// recorded SimClock channel is not replayed then (the replay's clock replaces it).
//
// Control from any thread (e.g. a keyboard thread): pause(), resume(), toggle_pause(), step()
// (while paused: publish the next message now), seek(position_s), set_rate(factor),
// request_stop(). They are queued and applied by run() between messages.
//
// Lockstep replay (await_topic): each frame sample waits for its answer, as in a lockstep run.
//
// Timing error: for every message, wall time written minus wall time due (after the write
// call returns), in a histogram (p50, p99, max in the report).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "deckhand/dds/participant.hpp"
#include "deckhand/record/dds_capture.hpp"
#include "deckhand/record/topic_filter.hpp"

namespace deckhand::replay {

struct ReplayOptions {
  std::string path;
  dds::ParticipantOptions participant = record::named("deckhand_replay");
  record::TopicFilter filter;
  std::string writer_profile = dds::kReplayWriterProfile;
  double rate = 1.0;                  // > 0; 2 = twice as fast
  double start_s = 0.0;               // position to start from, s after the first message
  std::optional<double> end_s;        // stop at this position (exclusive)
  bool loop = false;
  bool start_paused = false;
  bool publish_clock = true;
  double clock_period_s = 0.01;       // replay time between SimClock samples
  int wait_readers = 0;               // before starting: wait until every writer has this many readers
  double wait_timeout_s = 10.0;
  // Lockstep replay: after each replayed VehicleState / RsdState of step k, wait (up to
  // await_timeout_s) for a sample of this topic (TireForces or RsdCommand) with step k, as
  // sim_core does in lockstep: a consumer then sees every sample however slow it is. Empty: off.
  std::string await_topic;
  double await_timeout_s = 1.0;
};

struct ReplayTopicCount {
  std::string topic;
  std::uint64_t published = 0;
  std::uint64_t write_failures = 0;
};

struct ReplayReport {
  std::vector<ReplayTopicCount> topics;
  std::uint64_t published = 0;
  std::uint64_t loops = 0;
  double duration_s = 0.0;                 // of the recording (first to last message)
  std::int64_t timing_p50_ns = 0, timing_p99_ns = 0, timing_max_ns = 0;  // written - due
  bool readers_found = true;               // wait_readers was met
  std::uint64_t answers_awaited = 0, answer_timeouts = 0;  // lockstep replay (await_topic)
  std::string describe() const;
};

class Replayer {
 public:
  // Opens the file (McapError / std::system_error) and creates a writer per replayed channel
  // (dds::DdsError); std::invalid_argument when no channel is selected or an option is bad.
  explicit Replayer(ReplayOptions options);
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;

  // Replays until the end (once, or forever with loop), request_stop() or `stop`.
  ReplayReport run(const std::atomic<bool>& stop);

  void pause();
  void resume();
  void toggle_pause();
  void step();
  void seek(double position_s);
  void set_rate(double rate);
  void request_stop() { stop_requested_.store(true); }

  bool paused() const { return paused_.load(); }
  double rate() const;
  double position_s() const { return position_s_.load(); }
  double duration_s() const;
  std::vector<std::string> topics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> paused_{false};
  std::atomic<bool> stop_requested_{false};
  std::atomic<double> position_s_{0.0};
};

}  // namespace deckhand::replay
