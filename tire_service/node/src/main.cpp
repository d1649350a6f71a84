// tire_service: the tire-force service process (tire_service_node.hpp). Runs until SIGINT or
// SIGTERM. Usage: tire_service --scenario data/scenarios/case3_straighten.yaml [--lockstep]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "deckhand/realtime/realtime_setup.hpp"
#include "deckhand/tire_service/tire_service_node.hpp"

namespace {
constexpr int kServicePriority = 70;  // SCHED_FIFO priority of the service (the core's frame thread: 80)
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Deckhand tire_service: answers VehicleState with TireForces over DDS (docs/dds_contract.md)"};
  deckhand::tire_service::TireServiceOptions o;
  std::vector<std::string> vehicles;
  std::string tire_model, effects;
  bool quiet = false, no_sensitivity = false, no_rt = false;
  app.add_option("--scenario", o.default_scenario, "Scenario whose tires serve every vehicle not given by --vehicle")
      ->check(CLI::ExistingFile);
  app.add_option("--vehicle", vehicles, "ID=scenario.yaml: the tires of one vehicle id (repeatable)");
  app.add_option("--tire-model", tire_model, "Tire model on every wheel (overrides the scenarios)");
  app.add_option("--effects", effects, "Effects relative to the default model, e.g. +turn_slip");
  app.add_flag("--lockstep", o.lockstep, "Lockstep QoS: every sample reliably (the core waits for each answer)");
  app.add_option("--dds-profile", o.dds_profile, "Participant profile (deckhand_local, deckhand_discovery_client, deckhand_secure)");
  app.add_flag("--no-sensitivity", no_sensitivity, "Do not answer the force sensitivity (plain hold; tests only)");
  app.add_flag("--no-realtime-priority", no_rt, "Do not try SCHED_FIFO / mlockall");
  app.add_flag("--quiet", quiet, "No per-second status line");
  app.add_option("--wait-readers", o.wait_readers,
                 "Before the first answer, wait (at most 10 s) until TireForces has matched this many readers "
                 "(the core's and a recorder's: 2)")
      ->check(CLI::Range(0, 64));
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& v : vehicles) {
      const auto eq = v.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--vehicle expects ID=scenario.yaml, got '" + v + "'");
      o.vehicles[static_cast<std::uint32_t>(std::stoul(v.substr(0, eq)))] = v.substr(eq + 1);
    }
    if (o.default_scenario.empty() && o.vehicles.empty()) {
      throw std::invalid_argument("give --scenario or at least one --vehicle ID=scenario.yaml");
    }
    if (!tire_model.empty()) o.run.tire_model = tire_model;
    o.run.effects = effects;
    o.with_sensitivity = !no_sensitivity;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // Below the core's frame thread (80), above everything else; before any DDS thread starts so
    // that they inherit it. Refused unprivileged: one warning, normal scheduling.
    if (!o.lockstep && !no_rt) {
      deckhand::realtime::RealtimeRequest rq;
      rq.fifo_priority = kServicePriority;
      deckhand::realtime::setup_realtime(rq);
    }
    deckhand::tire_service::TireServiceNode node(o);
    spdlog::info("tire_service: ready ({} QoS)", o.lockstep ? "lockstep" : "real-time");
    node.run(g_stop, !quiet);
    const auto c = node.counters();
    spdlog::info("tire_service: stopped; {} answered, {} rejected, {} stale, {} unknown vehicle, max compute {:.1f} us",
                 c.answered, c.rejected, c.stale, c.unknown_vehicle, c.compute_time_max_s * 1e6);
  } catch (const std::exception& e) {
    std::cerr << "tire_service: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
