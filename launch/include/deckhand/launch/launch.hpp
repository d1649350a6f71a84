// `deckhand launch`: a whole local Deckhand system in one command. Starts tire_service (and an
// RSD controller if asked), then sim_core, all in one DDS domain on this host (loopback and
// shared memory), shows the core's progress from its Health topic (sim time, frame statistics,
// degraded flags) once a second, and stops everything cleanly when the scenario ends or on
// SIGINT/SIGTERM (with --station also the web station, which prints its URL), leaving no
// shared-memory files behind (ProcessSet). The run is written by sim_core as a measurement
// CSV + sidecar (--out), so the workbench compares it as a batch run; --record writes every
// topic to MCAP as well.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace deckhand::launch {

struct LaunchOptions {
  std::string scenario;
  std::string mode = "realtime";          // realtime | lockstep
  std::optional<double> duration_s;
  std::optional<double> frame_hz;
  std::string out_csv;
  std::string controller = "none";        // none | scripted | operator (rsd_controller's modes)
  std::optional<std::uint32_t> domain_id; // default: 100 + pid % 100, printed
  std::string tire_model, effects;
  std::vector<std::string> core_args;     // passed to sim_core as they are
  bool progress = true;
  std::string log_dir;                    // empty: children write to this terminal
  // --record FILE: an MCAP recorder (recorder/record) joins the domain before sim_core starts
  // (sim_core waits for its VehicleState reader), records the selected topics, and closes
  // the file after the core has ended.
  std::string record_path;
  std::string record_topics;              // comma-separated globs; empty: every topic
  // The operator-training station (station/README.md): started with the rest, in the same
  // domain; with controller "none" it is the RSD controller (sim_core gets --external-rsd).
  bool station = false;
  std::vector<std::string> station_args;  // passed to the station as they are (--port, --address, ...)
};

// Runs the system; returns the process exit code (sim_core's; 2 if a process failed to start
// or a helper process died with an error).
int run_launch(const LaunchOptions& options, const std::atomic<bool>& stop);

}  // namespace deckhand::launch
