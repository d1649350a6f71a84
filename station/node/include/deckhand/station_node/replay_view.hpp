// ReplayView: a recording replayed in the station's view (issue 12, station/README.md
// "Replay"). The instructor picks a recording of --recordings-dir (a plain "name.mcap", never
// a path from the browser); the recorder's replay::Replayer republishes its VehicleState,
// RsdState, TireForces and Health on the replay DDS domain (never the live one: a live core
// would read them) and this view's readers on that domain hold the newest sample of each, which
// the display thread draws exactly as a live frame.
// Time: the browser seeks in the recording's sim time (VehicleState.stamp.sim_time_s); an index
// of the VehicleState samples of the vehicle built at open maps it to the replay position (s of
// log time since the first message), so a seek lands on the first recorded state at or after
// the target. A seek while paused publishes the samples at the target at once.
// Threads: open / close / controls from the server's I/O thread (serialised by a mutex); the
// Replayer runs on a thread of its own; the readers on their DDS threads.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deckhand_idl/deckhand.h"

namespace deckhand::station_node {

struct ReplayViewOptions {
  std::string recordings_dir;      // recordings offered to the browser
  std::uint32_t domain_id = 0;     // replay domain (not the live one)
  std::string dds_profile = "deckhand_local";
  std::uint32_t vehicle_id = 1;
};

// The newest replayed samples (copies).
struct ReplaySnapshot {
  msg::VehicleState vs;
  msg::RsdState rs;
  msg::TireForces tf;
  msg::Health health;
  bool have_vs = false, have_rs = false, have_tf = false, have_health = false;
  double peak_probe_N = 0.0;  // largest |probe force| since the previous snapshot
};

class ReplayView {
 public:
  explicit ReplayView(ReplayViewOptions options);
  ~ReplayView();
  ReplayView(const ReplayView&) = delete;
  ReplayView& operator=(const ReplayView&) = delete;

  // Recording names in the directory (sorted; only valid_recording_name ones).
  std::vector<std::string> list() const;
  // Opens `name` paused at its first state (throws std::runtime_error with the reason).
  void open(const std::string& name);
  void close();  // back to live
  bool active() const;
  void play();
  void pause();
  void seek_sim_time(double t_s);  // clamped to the recording
  void set_rate(double rate);
  // {file, t_first_s, t_last_s, t_s (newest replayed state), position_s, duration_s, rate,
  //  paused, ended}; null when no recording is open.
  nlohmann::json status() const;
  ReplaySnapshot take_snapshot();
  // The open recording's file (empty when none) and the sim time -> log time mapping of its
  // VehicleState samples: the log time (ns) of the first state at or after t_s and of the last
  // state at or before t_s; nullopt when outside.
  std::string path() const;
  std::optional<std::uint64_t> log_time_at_or_after(double t_s) const;
  std::optional<std::uint64_t> log_time_at_or_before(double t_s) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace deckhand::station_node
