// Recorder: records the selected DDS topics of a running Deckhand system into MCAP.
//
// What a recording holds (recorder/README.md): one channel per topic (message encoding `cdr`:
// the serialized bytes as they travelled, encapsulation header included, never decoded), one
// schema per type (encoding `omgidl`, the text of idl/deckhand.idl, name the IDL type);
// log time = DDS reception time, publish time = the writer's source timestamp, both
// nanoseconds since the Unix epoch; the MCAP sequence is the writer's DDS sequence number
// (low 32 bits), so gaps show losses. Event marks go to the channel `deckhand/recorder/event`
// (message encoding `json`, no schema): {"event": n, "label": "..."}.
//
// Threads: DdsCapture's thread takes samples (no file I/O); run() -- the recorder's own thread
// (the caller's, or the one start() makes) -- writes them with mcap::RotatingWriter and calls
// tick() at least every 100 ms, so a chunk reaches the file within flush_period_s of its first
// message even when the topics fall silent.
//
// Control (any thread, async-signal-safe: plain atomics): pause()/resume() (samples that
// arrive while paused are counted and discarded), mark_event(), request_stop(). With
// `sim_control`, also the SimControl commands recorder_pause / recorder_event
// (recorder_commands.hpp), heard on a participant of their own. With an event
// window (event_window_s > 0) nothing is written until an event: then the last
// event_window_s seconds are written (snapshot mode).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "deckhand/mcap/rotating_writer.hpp"
#include "deckhand/record/dds_capture.hpp"

namespace deckhand::record {

class SimControlListener;

inline constexpr const char* kEventTopic = "deckhand/recorder/event";

struct RecorderOptions {
  std::string out_path;                 // rec.mcap (rotation: rec_0000.mcap, ...)
  CaptureOptions capture;               // domain, participant profile, reader profile, topics
  mcap::WriterOptions writer;           // compression, chunk size, flush period
  mcap::RotationOptions rotation;       // by size or log-time duration (0: none)
  std::optional<double> duration_s;     // stop after this long (wall clock from start of run())
  double event_window_s = 0.0;          // > 0: snapshot mode (write only on events)
  bool start_paused = false;
  bool sim_control = false;             // obey recorder_pause / recorder_event over SimControl
  std::size_t queue_max_samples = 1u << 20;
  std::map<std::string, std::string> channel_metadata;  // added to every channel (e.g. scenario)
};

struct TopicReport {
  std::string topic;
  std::uint64_t received = 0;           // taken from DDS
  std::uint64_t written = 0;            // written to the file (or the event window)
  std::uint64_t discarded_paused = 0;
  std::int32_t matched_writers = 0;
  std::uint64_t sequence_gaps = 0;      // missing from the writers' sequence numbers
  std::uint64_t dds_lost = 0;           // SAMPLE_LOST
  std::uint64_t dds_rejected = 0;       // SAMPLE_REJECTED
};

struct RecorderReport {
  std::vector<TopicReport> topics;
  std::uint64_t written = 0;
  std::uint64_t queue_dropped = 0;      // samples the writing thread could not keep up with
  std::size_t queue_high_water = 0;
  std::uint64_t events = 0;
  std::uint64_t window_dropped = 0;
  std::uint64_t sim_control_commands = 0;  // recorder commands obeyed over SimControl
  std::vector<std::string> files;       // files closed
  std::string describe() const;         // multi-line text for the terminal
  bool lossless() const;                // no sequence gap, DDS loss, rejection or queue drop
};

class Recorder {
 public:
  // Joins the domain and creates the readers (samples are taken from then on, but written only
  // once run() starts; they wait in the queue). Creates the first `<name>.part` file.
  explicit Recorder(RecorderOptions options);
  ~Recorder();  // stops a start()ed thread, closes the file
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until request_stop(), `stop` turns true, or the duration has passed; then writes
  // what is still queued and closes the file(s). Call from one thread only.
  RecorderReport run(const std::atomic<bool>& stop);
  // run() on a thread of the recorder's own; finish() requests the stop, joins and reports.
  void start();
  RecorderReport finish();

  void pause() { paused_.store(true); }
  void resume() { paused_.store(false); }
  void mark_event() { events_requested_.fetch_add(1); }
  void request_stop() { stop_requested_.store(true); }
  bool paused() const { return paused_.load(); }

  // Set-up helpers: the selected topics and their matched writers (DDS discovery).
  const std::vector<const ContractTopic*>& topics() const { return capture_->topics(); }
  std::int32_t matched_writers(const std::string& topic) const;
  // Waits until every topic in `topics` has a matched writer, at most `timeout_s`.
  bool wait_for_writers(const std::vector<std::string>& topics, double timeout_s) const;
  // Waits until no topic in `topics` has a matched writer any more (their participants have
  // left, after their last samples), at most `timeout_s`.
  bool wait_for_writers_gone(const std::vector<std::string>& topics, double timeout_s) const;
  // Current report (any thread; counts of the writing thread are relaxed atomics).
  RecorderReport report() const;

 private:
  void write_sample(const CapturedSample& s);
  void write_event(std::uint64_t n, std::uint64_t log_time_ns);

  RecorderOptions options_;
  SampleQueue queue_;
  std::unique_ptr<DdsCapture> capture_;
  std::unique_ptr<mcap::RotatingWriter> writer_;
  std::unique_ptr<SimControlListener> control_;
  std::atomic<std::uint64_t> control_commands_{0};
  std::vector<std::uint16_t> channel_of_topic_;
  std::uint16_t event_channel_ = 0;
  std::unique_ptr<std::atomic<std::uint64_t>[]> written_;
  std::unique_ptr<std::atomic<std::uint64_t>[]> discarded_;
  std::atomic<std::uint64_t> written_total_{0};
  std::atomic<std::uint64_t> events_done_{0};
  std::atomic<bool> paused_{false};
  std::atomic<std::uint64_t> events_requested_{0};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> own_stop_{false};
  std::thread thread_;
  RecorderReport final_;
  bool finished_ = false;
  std::uint64_t window_dropped_ = 0;
};

}  // namespace deckhand::record
