#include "deckhand/launch/launch.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "deckhand/dds/callback_reader_thread.hpp"
#include "deckhand/dds/participant.hpp"
#include "deckhand/dds/reader.hpp"
#include "deckhand/dds/shm_files.hpp"
#include "deckhand/dds/topic_traits.hpp"
#include "deckhand/launch/process_set.hpp"
#include "deckhand/record/recorder.hpp"
#include "deckhand/record/start_gate.hpp"
#include "deckhand/record/topic_filter.hpp"

namespace deckhand::launch {
namespace {

std::string flags_text(std::uint32_t f) {
  if (f == 0) return "ok";
  std::string s = "DEGRADED:";
  if (f & msg::DEGRADED_TIRE_LATE) s += " tire-late";
  if (f & msg::DEGRADED_TIRE_SERVICE_LOST) s += " tire-service-lost";
  if (f & msg::DEGRADED_CONTROLLER_LOST) s += " controller-lost(safe stop)";
  if (f & msg::DEGRADED_FALLBACK_MODEL) s += " fallback-model";
  if (f & msg::DEGRADED_REJECTED_INPUT) s += " rejected-input";
  return s;
}

// The newest Health of sim_core.
struct HealthView {
  std::mutex m;
  bool have = false;
  msg::Health h;
};

}  // namespace

int run_launch(const LaunchOptions& o, const std::atomic<bool>& stop) {
  const std::string bin = process_bin_dir();
  const std::uint32_t domain = o.domain_id.value_or(100u + static_cast<std::uint32_t>(getpid() % 100));
  const std::map<std::string, std::string> env = {{"DECKHAND_DOMAIN_ID", std::to_string(domain)}};
  const bool lockstep = o.mode == "lockstep";
  auto exe = [&](const std::string& name) {
    const std::string p = (std::filesystem::path(bin) / name).string();
    if (!std::filesystem::exists(p)) throw std::runtime_error("launch: " + p + " not found (build it, or set DECKHAND_BIN_DIR)");
    return p;
  };
  auto log = [&](const std::string& name) {
    return o.log_dir.empty() ? std::string() : (std::filesystem::path(o.log_dir) / (name + ".log")).string();
  };
  if (!o.log_dir.empty()) std::filesystem::create_directories(o.log_dir);

  ProcessSet set;
  std::cout << "launch: DDS domain " << domain << " (this host: loopback + shared memory), mode " << o.mode << "\n";
  ProcessSpec ts{"tire_service", exe("tire_service"), {"--scenario", o.scenario, "--quiet"}, env, log("tire_service"), "stdout"};
  if (lockstep) ts.args.push_back("--lockstep");
  if (!o.tire_model.empty()) ts.args.insert(ts.args.end(), {"--tire-model", o.tire_model});
  if (!o.effects.empty()) ts.args.insert(ts.args.end(), {"--effects", o.effects});
  // The recorder (below) is one more reader of what the helpers write: a helper's first sample
  // waits until its writer has matched the recorder and the core, or the recording misses it
  // (the recorder seeing the writer is not the writer seeing the recorder).
  record::TopicFilter record_filter;
  record_filter.include = record::split_patterns(o.record_topics);
  const auto recorded = [&](const char* topic) { return !o.record_path.empty() && record_filter.selects(topic); };
  if (recorded(dds::TopicTraits<msg::TireForces>::topic)) ts.args.insert(ts.args.end(), {"--wait-readers", "2"});
  const pid_t ts_pid = set.start(ts);
  pid_t ctl_pid = -1;
  if (o.controller != "none") {
    ProcessSpec ctl{"rsd_controller", exe("rsd_controller"), {o.scenario, "--mode", o.controller}, env, log("rsd_controller"), "stdout"};
    if (lockstep) ctl.args.push_back("--lockstep");
    if (o.controller != "operator") ctl.args.push_back("--quiet");
    if (recorded(dds::TopicTraits<msg::RsdCommand>::topic)) ctl.args.insert(ctl.args.end(), {"--wait-readers", "2"});
    ctl_pid = set.start(ctl);
  }
  pid_t station_pid = -1;
  if (o.station) {
    ProcessSpec st{"station", exe("station"), {o.scenario}, env, log("station"), "stdout"};
    st.args.insert(st.args.end(), o.station_args.begin(), o.station_args.end());
    station_pid = set.start(st);
  }
  ProcessSpec core{"sim_core", exe("sim_core"), {o.scenario, "--mode", o.mode, "--quiet"}, env, log("sim_core"), "stdout"};
  if (o.duration_s) core.args.insert(core.args.end(), {"--duration", fmt::format("{}", *o.duration_s)});
  if (o.frame_hz) core.args.insert(core.args.end(), {"--frame-hz", fmt::format("{}", *o.frame_hz)});
  if (!o.out_csv.empty()) core.args.insert(core.args.end(), {"--out", o.out_csv});
  if (o.controller != "none" || o.station) core.args.push_back("--external-rsd");
  if (!o.tire_model.empty()) core.args.insert(core.args.end(), {"--tire-model", o.tire_model});
  if (!o.effects.empty()) core.args.insert(core.args.end(), {"--effects", o.effects});
  core.args.insert(core.args.end(), o.core_args.begin(), o.core_args.end());

  // Recorder (its own participant in this process), before the core so that it sees step 0.
  std::unique_ptr<record::Recorder> recorder;
  std::string start_gate;  // record/start_gate.hpp
  if (!o.record_path.empty()) {
    record::RecorderOptions ro;
    ro.out_path = o.record_path;
    ro.capture.participant.name = "deckhand_recorder";
    ro.capture.participant.domain_id = domain;
    ro.capture.filter.include = record::split_patterns(o.record_topics);
    ro.channel_metadata["scenario"] = o.scenario;
    recorder = std::make_unique<record::Recorder>(ro);
    recorder->start();
    std::vector<std::string> need;
    for (const auto* t : recorder->topics()) {
      if (t->topic == "deckhand/TireForces") need.push_back(t->topic);
      if (t->topic == "deckhand/RsdCommand" && ctl_pid >= 0) need.push_back(t->topic);
    }
    if (!recorder->wait_for_writers(need, 10.0)) {
      std::cout << "launch: warning: the recorder has not found every helper's writer within 10 s\n";
    }
    // The core's side of the match (it waits for one more reader of all three topics it
    // writes, or it would wait in vain), then the recorder's side: the start gate.
    const auto core_topics = record::recorded_core_topics(*recorder);
    if (core_topics.size() == 3) core.args.insert(core.args.end(), {"--extra-readers", "1"});
    if (!core_topics.empty()) {
      start_gate = (std::filesystem::temp_directory_path() /
                    fmt::format("deckhand-start-gate-{}-{}", getpid(), domain)).string();
      std::filesystem::remove(start_gate);
      core.args.insert(core.args.end(), {"--start-gate", start_gate});
    }
    std::cout << "launch: recording " << recorder->topics().size() << " topics to " << o.record_path << "\n";
  }

  // Health monitor (this process joins the domain as one more participant).
  HealthView view;
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Reader<msg::Health>> reader;
  std::unique_ptr<dds::CallbackReaderThread<msg::Health>> health_thread;
  if (o.progress) {
    dds::ParticipantOptions po;
    po.name = "deckhand_launch";
    po.domain_id = domain;
    participant = std::make_unique<dds::Participant>(po);
    reader = std::make_unique<dds::Reader<msg::Health>>(*participant);
    health_thread = std::make_unique<dds::CallbackReaderThread<msg::Health>>(
        *reader, [&view](const msg::Health& h, const eprosima::fastdds::dds::SampleInfo&) {
          if (std::string(h.process().c_str()) != "sim_core") return;
          std::lock_guard<std::mutex> lk(view.m);
          view.h = h;
          view.have = true;
        });
  }
  const pid_t core_pid = set.start(core);
  if (!start_gate.empty()) {
    if (!record::open_start_gate_when_matched(*recorder, start_gate, 10.0)) {
      std::cout << "launch: warning: the recorder has not matched sim_core's writers within 10 s; starting anyway\n";
      record::open_start_gate(start_gate);
    }
  }

  int rc = 0;
  auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  for (;;) {
    const ProcessExit ce = set.poll(core_pid);
    if (ce.exited) {
      rc = ce.ok() ? 0 : (ce.exited && ce.signal == 0 ? ce.exit_code : 2);
      break;
    }
    if (stop.load()) {
      std::cout << "launch: stopping (signal)\n";
      set.signal(core_pid, SIGTERM);  // the core ends its run and writes its output
      const auto e = set.wait(core_pid, std::chrono::seconds(10));
      rc = (e && e->ok()) ? 0 : 2;
      break;
    }
    for (pid_t helper : {ts_pid, ctl_pid, station_pid}) {
      if (helper < 0) continue;
      const ProcessExit he = set.poll(helper);
      if (he.exited) {
        std::cout << "launch: " << set.name_of(helper) << " ended ("
                  << (he.signal ? fmt::format("signal {}", he.signal) : fmt::format("exit {}", he.exit_code)) << ")\n";
      }
    }
    if (o.progress && std::chrono::steady_clock::now() >= next) {
      next += std::chrono::seconds(1);
      std::lock_guard<std::mutex> lk(view.m);
      if (view.have) {
        const msg::Health& h = view.h;
        const double miss = h.frames() ? 100.0 * static_cast<double>(h.deadline_misses()) / static_cast<double>(h.frames()) : 0.0;
        std::cout << fmt::format(
                         "launch: t {:6.1f} s | frames {:7d} | lateness p50 {:5.0f} us p99 {:5.0f} us max {:6.0f} us | "
                         "deadline misses {:.2f} % | tire misses {} | rejected {} | {}",
                         h.stamp().sim_time_s(), h.frames(), h.lateness_p50_s() * 1e6, h.lateness_p99_s() * 1e6,
                         h.lateness_max_s() * 1e6, miss, h.tire_misses(), h.rejected_samples(),
                         flags_text(h.degraded_flags()))
                  << std::endl;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (recorder) {
    // The core has ended (or been stopped): its last samples went out before its participant
    // left, so wait for its writers to be gone (at most 3 s), let the helpers' answers to its
    // last step arrive, then close the file (the capture drains once more on stop).
    const std::vector<std::string> core_topics = record::recorded_core_topics(*recorder);
    if (!recorder->wait_for_writers_gone(core_topics, 3.0)) {
      std::cout << "launch: warning: sim_core's writers still matched at the recorder 3 s after it ended\n";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::cout << recorder->finish().describe();
    recorder.reset();
  }
  health_thread.reset();
  reader.reset();
  participant.reset();
  set.stop_all();
  if (!start_gate.empty()) std::filesystem::remove(start_gate);
  const auto left = dds::list_shm_files();
  std::cout << "launch: all processes stopped; " << left.size() << " Fast DDS shared-memory files left in /dev/shm\n";
  return rc;
}

}  // namespace deckhand::launch
