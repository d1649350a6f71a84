// station: the operator-training web station process (station/README.md). Joins the DDS
// domain ($DECKHAND_DOMAIN_ID), serves the page and streams the simulation to browsers.
//   station data/scenarios/case3_straighten.yaml [--port 8080] [--address 127.0.0.1]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <csignal>
#include <iostream>

#include "deckhand/station_node/station_node.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  deckhand::station_node::StationOptions o;
  CLI::App app{"Deckhand station: the operator-training web station (HTTP + WebSocket bridge to DDS)"};
  app.add_option("scenario", o.scenario, "The scenario the simulation runs (vehicle geometry, name)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--scenario-dir", o.scenario_dir, "Scenarios the instructor may load (sim_core's --scenario-dir)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--port", o.port, "HTTP port (0: any free port)");
  app.add_option("--address", o.address, "Bind address (not loopback: commands need the printed token)");
  app.add_option("--web-root", o.web_root, "Folder of the page (default: station/web)")->check(CLI::ExistingDirectory);
  app.add_option("--scoring", o.scoring_file, "Scoring limits (default: data/station/scoring.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--score-dir", o.score_dir, "Where run scores are saved as JSON");
  app.add_option("--vehicle-id", o.vehicle_id, "Vehicle id (the DDS key)");
  app.add_option("--dds-profile", o.dds_profile, "Participant profile");
  app.add_option("--display-hz", o.display_hz, "State frames to browsers per second")->check(CLI::Range(1.0, 120.0));
  app.add_option("--deadman", o.deadman_s, "Hold the carriage when the controller's input is silent this long, s")
      ->check(CLI::Range(0.05, 2.0));
  app.add_flag("--view-only", o.view_only, "Watch only (a replay or an observer): no RsdCommand, no SimControl");
  app.add_flag("--require-token", o.require_token, "Require the printed token even on a loopback address (a shared host)");
  app.add_option("--port-file", o.port_file, "Write the bound port to this file");
  app.add_option("--recordings-dir", o.recordings_dir,
                 "Recordings (MCAP of deckhand record / launch --record) the instructor may replay")
      ->check(CLI::ExistingDirectory);
  app.add_option("--replay-domain", o.replay_domain, "DDS domain of the replay (default: the live domain + 1)")
      ->check(CLI::Range(0, 232));
  app.add_option("--export-dir", o.export_dir, "Where exported windows (measurement CSV + sidecar) go");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return deckhand::station_node::run_station(o, g_stop);
  } catch (const std::exception& e) {
    std::cerr << "station: error: " << e.what() << "\n";
    return 1;
  }
}
