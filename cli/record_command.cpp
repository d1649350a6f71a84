// `deckhand record --out rec.mcap`: records the DDS topics of a running Deckhand system into
// MCAP (recorder/record, recorder/README.md). Stops on SIGINT/SIGTERM or after --duration.
// Signals while recording: SIGUSR1 marks an event (with --event-window: writes the window),
// SIGUSR2 toggles pause/resume; SimControl SET_PARAMETER recorder_pause / recorder_event do the
// same over DDS (docs/dds_contract.md; --no-sim-control turns that off).
#include <signal.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include <cstdlib>
#include <fastdds/dds/log/Log.hpp>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "deckhand/mcap/compression.hpp"
#include "deckhand/record/recorder.hpp"
#include "deckhand/record/start_gate.hpp"

namespace deckhand::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<record::Recorder*> g_recorder{nullptr};

void on_stop(int) { g_stop.store(true); }
void on_event(int) {
  if (record::Recorder* r = g_recorder.load()) r->mark_event();
}
void on_pause_toggle(int) {
  if (record::Recorder* r = g_recorder.load()) {
    if (r->paused()) r->resume();
    else r->pause();
  }
}

struct RecordArgs {
  std::string out;
  std::string topics, exclude;
  int domain = -1;
  std::string dds_profile = record::kRecorderParticipantProfile;
  double duration_s = 0.0;
  std::string compression = "zstd";
  double flush_period_s = 1.0;
  std::size_t chunk_size_bytes = 1u << 20;
  double split_size_mb = 0.0;
  double split_duration_s = 0.0;
  double event_window_s = 0.0;
  bool paused = false;
  bool quiet = false;
  double take_poll_ms = 1.0;
  bool no_sim_control = false;
  std::string scenario;
  std::string ready_file;
};

int run_record(const RecordArgs& a) {
  record::RecorderOptions o;
  o.out_path = a.out;
  o.capture.participant.name = "deckhand_recorder";
  o.capture.participant.profile = a.dds_profile;
  if (a.domain >= 0) o.capture.participant.domain_id = static_cast<std::uint32_t>(a.domain);
  o.capture.filter.include = record::split_patterns(a.topics);
  o.capture.filter.exclude = record::split_patterns(a.exclude);
  o.capture.take_poll_period_s = a.take_poll_ms * 1e-3;
  if (std::getenv("DECKHAND_FASTDDS_WARNINGS")) eprosima::fastdds::dds::Log::SetVerbosity(eprosima::fastdds::dds::Log::Warning);
  o.writer.compression = mcap::parse_compression(a.compression);
  o.writer.flush_period_s = a.flush_period_s;
  o.writer.chunk_size_bytes = a.chunk_size_bytes;
  o.rotation.max_file_bytes = static_cast<std::uint64_t>(a.split_size_mb * 1024.0 * 1024.0);
  o.rotation.max_file_duration_s = a.split_duration_s;
  if (a.duration_s > 0.0) o.duration_s = a.duration_s;
  o.event_window_s = a.event_window_s;
  o.start_paused = a.paused;
  o.sim_control = !a.no_sim_control;
  if (!a.scenario.empty()) o.channel_metadata["scenario"] = a.scenario;

  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  record::Recorder rec(o);
  g_recorder.store(&rec);
  std::signal(SIGUSR1, on_event);
  std::signal(SIGUSR2, on_pause_toggle);
  std::cout << "record: " << rec.topics().size() << " topics (" << o.capture.filter.describe() << ") of DDS domain "
            << (a.domain >= 0 ? std::to_string(a.domain) : std::string("$DECKHAND_DOMAIN_ID")) << " to " << a.out
            << (a.event_window_s > 0.0 ? " (event window: written on SIGUSR1)" : "")
            << (a.paused ? " (paused: SIGUSR2 resumes)" : "") << std::endl;
  std::atomic<bool> status_stop{false};
  std::thread status;
  if (!a.quiet) {
    status = std::thread([&] {
      auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      while (!status_stop.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (std::chrono::steady_clock::now() < next) continue;
        next += std::chrono::seconds(1);
        const record::RecorderReport r = rec.report();
        std::uint64_t received = 0;
        for (const auto& t : r.topics) received += t.received;
        std::cout << "record: received " << received << ", written " << r.written << (rec.paused() ? " (paused)" : "")
                  << std::endl;
      }
    });
  }
  // --ready-file: sim_core --start-gate waits for it (record/start_gate.hpp); polled until stopped.
  std::atomic<bool> recording_done{false};
  std::thread gate;
  if (!a.ready_file.empty()) {
    gate = std::thread([&] {
      while (!g_stop.load() && !recording_done.load()) {
        if (record::open_start_gate_when_matched(rec, a.ready_file, 0.1)) return;
      }
    });
  }
  const record::RecorderReport rep = rec.run(g_stop);
  g_recorder.store(nullptr);
  recording_done.store(true);
  status_stop.store(true);
  if (status.joinable()) status.join();
  if (gate.joinable()) gate.join();
  std::cout << rep.describe();
  return 0;
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto a = std::make_shared<RecordArgs>();
  auto* cmd = app.add_subcommand(
      "record", "Record the DDS topics of a running system into MCAP (Ctrl-C stops; SIGUSR1 marks an event, SIGUSR2 "
                "toggles pause)");
  cmd->add_option("--out", a->out, "MCAP file (written as <name>.part, renamed when closed)")->required();
  cmd->add_option("--topics", a->topics, "Topics to record: comma-separated globs ('Vehicle*,TireForces'); default all");
  cmd->add_option("--exclude", a->exclude, "Topics not to record (globs)");
  cmd->add_option("--domain", a->domain, "DDS domain id (default $DECKHAND_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--dds-profile", a->dds_profile, "Participant profile (default deckhand_recorder_local; deckhand_discovery_client, ...)");
  cmd->add_option("--duration", a->duration_s, "Stop after this long, s (wall clock)")
      ->check(plausible_positive(config::Quantity::kDuration_s));
  cmd->add_option("--compression", a->compression, "Chunk compression")->check(CLI::IsMember({"zstd", "lz4", "none"}));
  cmd->add_option("--flush-period", a->flush_period_s, "Longest time a message waits in memory, s (crash loss bound)")
      ->check(plausible_positive(config::Quantity::kDuration_s));
  cmd->add_option("--chunk-size", a->chunk_size_bytes, "Uncompressed chunk size, bytes")->check(CLI::Range(1024, 1 << 28));
  cmd->add_option("--split-size", a->split_size_mb, "Start a new file after this many MiB")->check(CLI::Range(0.001, 1e6));
  cmd->add_option("--split-duration", a->split_duration_s, "Start a new file after this long (log time), s")
      ->check(plausible_positive(config::Quantity::kDuration_s));
  cmd->add_option("--event-window", a->event_window_s,
                  "Keep only the last N s in memory and write them when an event is marked (SIGUSR1)")
      ->check(plausible_positive(config::Quantity::kDuration_s));
  cmd->add_flag("--paused", a->paused, "Start paused (SIGUSR2 or SimControl recorder_pause 0 resumes)");
  cmd->add_option("--scenario", a->scenario, "Scenario file of the run (kept in the channel metadata, used by mcap export)");
  cmd->add_option("--ready-file", a->ready_file,
                  "Create this file once the recorder has matched sim_core's writers (sim_core --start-gate waits for "
                  "it, so the recording starts at step 0)");
  cmd->add_flag("--quiet", a->quiet, "No status line per second");
  cmd->add_flag("--no-sim-control", a->no_sim_control,
                "Ignore the SimControl commands recorder_pause / recorder_event (no extra participant)");
  cmd->add_option("--take-poll", a->take_poll_ms,
                  "While samples keep coming, take them in batches this often, ms (0: wake up for every sample)")
      ->check(CLI::Range(0.0, 50.0));
  cmd->callback([a] {
    const int rc = run_record(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace deckhand::cli
