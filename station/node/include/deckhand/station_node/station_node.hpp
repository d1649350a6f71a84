// StationNode: the operator-training station as one more DDS participant (issue 12,
// station/README.md). It bridges the running simulation to browsers:
// Reads   deckhand/VehicleState, deckhand/RsdState, deckhand/TireForces (frame QoS, 1 kHz),
//         deckhand/Health (stream QoS), deckhand/RsdCommand (command QoS, EXCLUSIVE: the
//         stream of the writer that owns the vehicle, i.e. whose commands sim_core obeys).
//         A replay publishes the same topics (the recorder's replay, issue 11): the station
//         shows it as it shows a live core (--view-only: no commands).
// Writes  deckhand/RsdCommand (rsd_controller's QoS, deckhand_command_writer; source
//         "station") at command_hz while a browser holds control or the emergency stop is
//         latched, with ownership strength 100 then (rsd_controller's is 10: every reader
//         takes the station's commands instead), 0 and the vehicle unregistered on release
//         (control goes back to rsd_controller); a killed station loses it after the
//         readers' 20 ms deadline; deckhand/SimControl
//         (reliable) for the instructor's commands.
// Threads: DDS reader threads only copy the newest sample into a snapshot under a short lock
//         and feed the scorer (every sample); a display thread sends the JSON snapshot to every
//         browser at display_hz (the WebSocket sends happen on the server's I/O thread, so a
//         browser never blocks DDS); a command thread writes RsdCommand and queued SimControl
//         (DDS writes never happen on the I/O thread).
// Replay: with recordings_dir the instructor replays a recording in the same view
//         (replay_view.hpp; every browser then sees it and driving is refused until "live"),
//         and exports a sim-time window of it to the measurement CSV (window_export.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

namespace deckhand::station_node {

struct StationOptions {
  std::string scenario;              // the scenario running (vehicle geometry, name)
  std::string scenario_dir;          // scenarios the instructor may load (default: the scenario's folder)
  std::string web_root;              // default: station/web of the source tree
  std::string scoring_file;          // default: data/station/scoring.yaml
  std::string operator_file;         // default: data/controllers/rsd_operator.yaml (max speed)
  std::string score_dir = "out/station";  // scores saved here as JSON
  std::string address = "127.0.0.1";
  std::uint16_t port = 8080;         // 0: any free port (printed)
  std::string dds_profile = "deckhand_local";
  std::uint32_t vehicle_id = 1;
  double display_hz = 30.0;
  // RsdCommand rate while commanding; 0: twice per deadline the command writer's profile offers
  // (sim_core's reader requests the same deadline and skips an owner silent past it: 100 Hz for
  // deckhand_command_writer's 20 ms). A rate that cannot meet that deadline is refused.
  double command_hz = 0.0;
  double deadman_s = 0.5;         // keys send keyup; this catches a frozen or lost browser
  bool view_only = false;            // a replay or an observer: no RsdCommand, no SimControl
  bool require_token = false;        // a token even on loopback (a shared host)
  std::string port_file;             // if set: the bound port is written there (tests)
  // Replay (replay_view.hpp): recordings offered to the instructor (empty: no replay), the DDS
  // domain they are replayed on (-1: the live domain + 1; never the live one), and where the
  // exported windows go.
  std::string recordings_dir;
  int replay_domain = -1;
  std::string export_dir = "out/station/exports";
};

// Runs until `stop`; returns the exit code (0; 1 when the set-up failed, with the reason on stderr).
int run_station(const StationOptions& options, const std::atomic<bool>& stop);

}  // namespace deckhand::station_node
