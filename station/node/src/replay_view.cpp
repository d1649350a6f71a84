#include "deckhand/station_node/replay_view.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "deckhand/dds/callback_reader_thread.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/mcap/reader.hpp"
#include "deckhand/record/cdr_decode.hpp"
#include "deckhand/replay/replayer.hpp"
#include "deckhand/station/browser_command.hpp"

namespace deckhand::station_node {
namespace {

using nlohmann::json;

// Replayed topics: what the view draws (RsdCommand and SimControl are never replayed: the
// first would look like another controller, the second means nothing without a core).
const std::vector<std::string> kReplayedTopics = {"deckhand/VehicleState", "deckhand/RsdState", "deckhand/TireForces",
                                                  "deckhand/Health"};
// Samples a paused seek publishes so that each replayed topic shows its state at the target.
constexpr int kStepsAfterPausedSeek = 8;

struct IndexEntry {
  double t_s;
  std::uint64_t log_ns;
};

}  // namespace

struct ReplayView::Impl {
  ReplayViewOptions o;
  dds::Participant participant;
  dds::Reader<msg::VehicleState> vs_reader;
  dds::Reader<msg::RsdState> rs_reader;
  dds::Reader<msg::TireForces> tf_reader;
  dds::Reader<msg::Health> health_reader;

  mutable std::mutex snap_m;
  ReplaySnapshot snap;

  mutable std::mutex m;  // everything below
  std::string file, path;
  std::vector<IndexEntry> index;  // VehicleState of the vehicle in log-time order
  std::uint64_t first_ns = 0;     // the file's first message (the replay position's origin)
  std::unique_ptr<replay::Replayer> replayer;
  std::thread thread;
  std::atomic<bool> stop{false};
  std::atomic<bool> ended{false};
  double rate = 1.0;

  std::unique_ptr<dds::CallbackReaderThread<msg::VehicleState>> vs_in;
  std::unique_ptr<dds::CallbackReaderThread<msg::RsdState>> rs_in;
  std::unique_ptr<dds::CallbackReaderThread<msg::TireForces>> tf_in;
  std::unique_ptr<dds::CallbackReaderThread<msg::Health>> health_in;

  static dds::ParticipantOptions participant_options(const ReplayViewOptions& o) {
    dds::ParticipantOptions po;
    po.name = "station_replay_view";
    po.profile = o.dds_profile;
    po.domain_id = o.domain_id;
    return po;
  }

  explicit Impl(ReplayViewOptions options)
      : o(std::move(options)),
        participant(participant_options(o)),
        vs_reader(participant),
        rs_reader(participant),
        tf_reader(participant),
        health_reader(participant) {
    const std::uint32_t vid = o.vehicle_id;
    vs_in = std::make_unique<dds::CallbackReaderThread<msg::VehicleState>>(
        vs_reader,
        [this, vid](const msg::VehicleState& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (s.vehicle_id() != vid) return;
          std::lock_guard<std::mutex> lk(snap_m);
          snap.vs = s;
          snap.have_vs = true;
          snap.peak_probe_N = std::max(snap.peak_probe_N, std::hypot(s.probe_fx_N(), s.probe_fy_N()));
        },
        dds::ThreadOptions{"replay-vs", 0});
    rs_in = std::make_unique<dds::CallbackReaderThread<msg::RsdState>>(
        rs_reader,
        [this, vid](const msg::RsdState& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (s.vehicle_id() != vid) return;
          std::lock_guard<std::mutex> lk(snap_m);
          snap.rs = s;
          snap.have_rs = true;
        },
        dds::ThreadOptions{"replay-rs", 0});
    tf_in = std::make_unique<dds::CallbackReaderThread<msg::TireForces>>(
        tf_reader,
        [this, vid](const msg::TireForces& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (s.vehicle_id() != vid) return;
          std::lock_guard<std::mutex> lk(snap_m);
          snap.tf = s;
          snap.have_tf = true;
        },
        dds::ThreadOptions{"replay-tf", 0});
    health_in = std::make_unique<dds::CallbackReaderThread<msg::Health>>(
        health_reader,
        [this](const msg::Health& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (std::string(s.process().c_str()) != "sim_core") return;
          std::lock_guard<std::mutex> lk(snap_m);
          snap.health = s;
          snap.have_health = true;
        },
        dds::ThreadOptions{"replay-health", 0});
  }

  void stop_locked() {
    if (replayer) replayer->request_stop();
    stop.store(true);
    if (thread.joinable()) thread.join();
    replayer.reset();
    stop.store(false);
  }

  // (Re)creates the replayer at `start_s` (replay position) and runs it on its thread.
  void start_locked(double start_s, bool paused) {
    stop_locked();
    replay::ReplayOptions ro;
    ro.path = path;
    ro.participant = participant_options(o);
    ro.participant.name = "station_replay";
    ro.filter.include = kReplayedTopics;
    ro.rate = rate;
    ro.start_s = std::max(0.0, start_s);
    ro.start_paused = paused;
    ro.publish_clock = false;  // the view reads the replayer's position directly
    ro.wait_readers = 1;       // the view's readers matched before the first sample (best effort)
    ro.wait_timeout_s = 30.0;  // discovery of a new replayer's writers on a loaded machine
    replayer = std::make_unique<replay::Replayer>(ro);
    ended.store(false);
    thread = std::thread([this, r = replayer.get()] {
      r->run(stop);
      ended.store(true);
    });
  }

  double position_of(std::uint64_t log_ns) const { return static_cast<double>(log_ns - first_ns) * 1e-9; }

  void seek_locked(double t_s) {
    if (index.empty()) return;
    auto it = std::lower_bound(index.begin(), index.end(), t_s,
                               [](const IndexEntry& e, double t) { return e.t_s < t; });
    if (it == index.end()) it = index.end() - 1;
    const double pos = position_of(it->log_ns);
    const bool paused = !replayer || replayer->paused() || ended.load();
    if (!replayer || ended.load()) {
      start_locked(pos, paused);
    } else {
      replayer->seek(pos);
    }
    if (paused) {
      for (int i = 0; i < kStepsAfterPausedSeek; ++i) replayer->step();
    }
  }
};

ReplayView::ReplayView(ReplayViewOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

ReplayView::~ReplayView() {
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->stop_locked();
}

std::vector<std::string> ReplayView::list() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(impl_->o.recordings_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && station::valid_recording_name(n)) names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void ReplayView::open(const std::string& name) {
  if (!station::valid_recording_name(name)) throw std::runtime_error("'" + name + "' is not a recording name");
  const std::string path = (std::filesystem::path(impl_->o.recordings_dir) / name).string();
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("no recording '" + name + "'");
  std::vector<IndexEntry> index;
  std::uint64_t first_ns = 0;
  {
    const auto r = mcap::McapReader::open(path);
    if (!r.statistics() || r.statistics()->message_count == 0) throw std::runtime_error(name + " holds no message");
    first_ns = r.statistics()->message_start_time_ns;
    r.for_each_message({{"deckhand/VehicleState"}, {}, {}}, [&](const mcap::MessageView& m) {
      msg::VehicleState s;
      if (record::decode_cdr(m.data, m.size, s) && s.vehicle_id() == impl_->o.vehicle_id) {
        index.push_back({s.stamp().sim_time_s(), m.log_time_ns});
      }
    });
  }
  if (index.empty()) {
    throw std::runtime_error(name + " holds no VehicleState of vehicle " + std::to_string(impl_->o.vehicle_id));
  }
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->stop_locked();
  {
    std::lock_guard<std::mutex> sl(impl_->snap_m);
    impl_->snap = ReplaySnapshot{};
  }
  impl_->file = name;
  impl_->path = path;
  impl_->index = std::move(index);
  impl_->first_ns = first_ns;
  impl_->rate = 1.0;
  impl_->start_locked(0.0, /*paused=*/true);
  impl_->seek_locked(impl_->index.front().t_s);
}

void ReplayView::close() {
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->stop_locked();
  impl_->file.clear();
  impl_->path.clear();
  impl_->index.clear();
}

bool ReplayView::active() const {
  std::lock_guard<std::mutex> lk(impl_->m);
  return !impl_->file.empty();
}

void ReplayView::play() {
  std::lock_guard<std::mutex> lk(impl_->m);
  if (impl_->file.empty()) return;
  if (!impl_->replayer || impl_->ended.load()) {
    impl_->start_locked(0.0, false);  // ended: play again from the start
  } else {
    impl_->replayer->resume();
  }
}

void ReplayView::pause() {
  std::lock_guard<std::mutex> lk(impl_->m);
  if (impl_->replayer && !impl_->ended.load()) impl_->replayer->pause();
}

void ReplayView::seek_sim_time(double t_s) {
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->seek_locked(t_s);
}

void ReplayView::set_rate(double rate) {
  std::lock_guard<std::mutex> lk(impl_->m);
  impl_->rate = rate;
  if (impl_->replayer && !impl_->ended.load()) impl_->replayer->set_rate(rate);
}

json ReplayView::status() const {
  std::lock_guard<std::mutex> lk(impl_->m);
  if (impl_->file.empty()) return json();
  const bool ended = impl_->ended.load();
  double t = impl_->index.front().t_s;
  {
    std::lock_guard<std::mutex> sl(impl_->snap_m);
    if (impl_->snap.have_vs) t = impl_->snap.vs.stamp().sim_time_s();
  }
  return {{"file", impl_->file},
          {"t_first_s", impl_->index.front().t_s},
          {"t_last_s", impl_->index.back().t_s},
          {"t_s", t},
          {"position_s", impl_->replayer ? impl_->replayer->position_s() : 0.0},
          {"duration_s", impl_->position_of(impl_->index.back().log_ns)},
          {"rate", impl_->rate},
          {"paused", ended || !impl_->replayer || impl_->replayer->paused()},
          {"ended", ended}};
}

ReplaySnapshot ReplayView::take_snapshot() {
  std::lock_guard<std::mutex> lk(impl_->snap_m);
  ReplaySnapshot s = impl_->snap;
  impl_->snap.peak_probe_N = 0.0;
  return s;
}

std::string ReplayView::path() const {
  std::lock_guard<std::mutex> lk(impl_->m);
  return impl_->path;
}

std::optional<std::uint64_t> ReplayView::log_time_at_or_after(double t_s) const {
  std::lock_guard<std::mutex> lk(impl_->m);
  for (const IndexEntry& e : impl_->index) {
    if (e.t_s >= t_s) return e.log_ns;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> ReplayView::log_time_at_or_before(double t_s) const {
  std::lock_guard<std::mutex> lk(impl_->m);
  std::optional<std::uint64_t> out;
  for (const IndexEntry& e : impl_->index) {
    if (e.t_s <= t_s) out = e.log_ns;
  }
  return out;
}

}  // namespace deckhand::station_node
