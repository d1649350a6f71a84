// sim_core: the simulation-core process (core_node.hpp). Runs a scenario in lockstep or real
// time against a tire_service (and optionally an RSD controller) over DDS; stops at the end
// of the scenario or on SIGINT/SIGTERM, printing the frame statistics.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "deckhand/realtime/realtime_setup.hpp"
#include "deckhand/sim_core/node/core_node.hpp"
#include "deckhand/tire_model/model_registry.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  using namespace deckhand::sim_core;
  CLI::App app{"Deckhand sim_core: the hard-timed simulation core (docs/dds_contract.md)"};
  node::CoreNodeOptions o;
  std::string mode = "realtime", tire_model, effects;
  double duration = 0.0;
  bool external = false, hold_fallback = false, no_rt = false, quiet = false;
  app.add_option("scenario", o.scenario, "Scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--mode", mode, "realtime | lockstep")->check(CLI::IsMember({"realtime", "lockstep"}));
  app.add_option("--duration", duration, "Simulated time, s (default: the scenario's)")->check(CLI::PositiveNumber);
  app.add_option("--frame-hz", o.session.run.frame_hz, "Frame rate, Hz")->check(CLI::Range(1.0, 20000.0));
  app.add_option("--vehicle-id", o.vehicle_id, "Vehicle id (the DDS key)");
  app.add_option("--tire-model", tire_model, "Tire model on every wheel (the registry's names)")
      ->check(CLI::IsMember(deckhand::tire_model::steady_state_model_names()));
  app.add_option("--effects", effects, "Effects relative to the default model");
  app.add_flag("--external-rsd", external, "The RSD carriage takes RsdCommand from an outside controller");
  app.add_option("--tire-deadline", o.tire_deadline_fraction, "Tire answer deadline, fraction of the frame")
      ->check(CLI::Range(0.05, 0.95));
  app.add_option("--controller-timeout", o.controller_timeout_s, "Safe stop after this long without RsdCommand, s")
      ->check(CLI::PositiveNumber);
  app.add_option("--discovery-timeout", o.discovery_timeout_s, "Wait this long for the peers at start, s")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--extra-readers", o.extra_readers,
                 "At start, wait for this many more readers of every topic the core writes (1: a recorder)")
      ->check(CLI::Range(0, 32));
  app.add_option("--start-gate", o.start_gate,
                 "Before step 0 wait until this file exists (written by `deckhand record --ready-file`)");
  app.add_flag("--hold-on-miss", hold_fallback, "On a late tire answer hold the last one (default: in-process model)");
  app.add_flag("--no-realtime-priority", no_rt, "Do not try SCHED_FIFO / mlockall");
  app.add_flag("--paused", o.start_paused, "Wait for a SimControl START");
  app.add_option("--dds-profile", o.dds_profile, "Participant profile (deckhand_local, deckhand_discovery_client, deckhand_secure)");
  app.add_option("--scenario-dir", o.scenario_dir,
                 "Where SimControl LOAD_SCENARIO names resolve (default: the scenario's folder)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", o.out_csv, "Write the run as a measurement CSV (+ YAML sidecar)");
  app.add_flag("--quiet", quiet, "No status line per second");
  CLI11_PARSE(app, argc, argv);
  o.mode = mode == "lockstep" ? node::TimingMode::kLockstep : node::TimingMode::kRealtime;
  if (duration > 0.0) o.session.run.duration_s = duration;
  if (!tire_model.empty()) o.session.run.tire_model = tire_model;
  o.session.run.effects = effects;
  o.session.run.coupling = Coupling::kFrame;
  o.session.external_rsd_command = external;
  o.fallback_model = !hold_fallback;
  o.realtime_priority = !no_rt;
  o.progress = !quiet;
  try {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // Real-time scheduling before any thread exists, so that the DDS threads inherit it.
    deckhand::realtime::RealtimeReport rt;
    if (o.mode == node::TimingMode::kRealtime && o.realtime_priority) rt = deckhand::realtime::setup_realtime();
    node::CoreNode core(o);
    const node::CoreRunSummary s = core.run(g_stop);
    std::cout << s.statistics;
    if (o.mode == node::TimingMode::kRealtime) std::cout << "real-time setup: " << rt.describe() << "\n";
    std::cout << "simulated " << s.sim_time_s << " s in " << s.wall_time_s << " s wall (" << s.frames << " frames)\n";
    if (!o.out_csv.empty()) std::cout << "wrote " << o.out_csv << "\n";
    if (!s.ok) {
      std::cerr << "sim_core: error: " << s.diagnostic << "\n";
      return 2;
    }
  } catch (const std::exception& e) {
    std::cerr << "sim_core: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
