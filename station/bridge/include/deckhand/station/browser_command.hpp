// BrowserCommand: what a browser may ask of the station over its WebSocket, parsed from one
// JSON text message and validated before anything reaches DDS (station/README.md, "Protocol").
//   {"type":"take_control","name":"trainee 1"}     become the one RSD controller
//   {"type":"release_control"}
//   {"type":"drive","vx_mps":0.1,"vy_mps":0,"tail_wheel_lock":false}
//        carriage velocity command, deck axes (x forward, y starboard), each axis within
//        +-max_speed_mps; vx = vy = 0 means hold (dead-man: the browser sends drive while a
//        key or stick is held; release or silence = hold)
//   {"type":"estop","on":true}                     emergency stop (latched until on:false)
//   {"type":"sim","command":"start|pause|reset"}
//   {"type":"sim","command":"load","argument":"case7_traverse_reverse.yaml"}
//   {"type":"sim","command":"set","argument":"deck_mu","value":0.3}
//   {"type":"sim","command":"fault","argument":"rsd_axis_x_stuck","value":1}
//   {"type":"mark","label":"claw slipped"}         an event mark in the run
//   {"type":"end_run"}                             score the run now
//   {"type":"replay","action":"list"}              the recordings of --recordings-dir
//   {"type":"replay","action":"open","file":"run1.mcap"}   replay it in the view (paused)
//   {"type":"replay","action":"play|pause|live"}   live: back to the live simulation
//   {"type":"replay","action":"seek","t_s":12.5}   to the recorded VehicleState at sim time t_s
//   {"type":"replay","action":"rate","value":2}    replay rate factor, 1/16 .. 16
//   {"type":"export","from_s":10,"to_s":25}        the replayed recording's sim-time window
//                                                  to the measurement CSV + sidecar
// A refused message yields an error text naming the field and what was expected; nothing of
// it is applied. Pure: no I/O, no DDS.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace deckhand::station {

struct TakeControl {
  std::string name;  // shown to everyone as the controller
};
struct ReleaseControl {};
struct Drive {
  double vx_mps = 0.0;  // deck axes
  double vy_mps = 0.0;
  bool tail_wheel_lock = false;
};
struct EmergencyStop {
  bool on = true;
};
enum class SimAction { kStart, kPause, kReset, kLoad, kSet, kFault };
struct SimRequest {
  SimAction action = SimAction::kStart;
  std::string argument;  // scenario file name, parameter or fault name
  double value = 0.0;
};
struct Mark {
  std::string label;
};
struct EndRun {};
enum class ReplayAction { kList, kOpen, kPlay, kPause, kSeek, kRate, kLive };
struct ReplayRequest {
  ReplayAction action = ReplayAction::kList;
  std::string file;   // kOpen: a plain recording name (valid_recording_name)
  double value = 0.0; // kSeek: sim time, s; kRate: rate factor
};
struct ExportWindow {
  double from_s = 0.0;  // sim time of the replayed recording, s; from_s < to_s
  double to_s = 0.0;
};

constexpr double kMinReplayRate = 1.0 / 16.0;
constexpr double kMaxReplayRate = 16.0;

using BrowserCommand = std::variant<TakeControl, ReleaseControl, Drive, EmergencyStop, SimRequest, Mark, EndRun,
                                    ReplayRequest, ExportWindow>;

// What commands are checked against (the node fills it from sim_core's catalogue and the
// operator parameters).
struct CommandLimits {
  struct Parameter {
    std::string name;
    double min = 0.0;
    double max = 0.0;
  };
  double max_speed_mps = 0.3;          // per axis
  std::vector<Parameter> parameters;   // SET_PARAMETER names and ranges
  std::vector<std::string> faults;     // INJECT_FAULT names
  std::size_t max_text = 64;           // names and labels, characters
};

struct ParsedCommand {
  std::optional<BrowserCommand> command;  // set when accepted
  std::string error;                      // why it was refused (empty when accepted)
  bool ok() const { return command.has_value(); }
};

ParsedCommand parse_browser_command(std::string_view text, const CommandLimits& limits);

// Scenario names a browser may load: a plain "name.yaml" (letters, digits, '_', '-', '.'),
// no path; sim_core resolves it in its --scenario-dir.
bool valid_scenario_name(std::string_view name);
// Recording names a browser may open: a plain "name.mcap" under the same rule (no path, no
// "..", not hidden); the station resolves it in its --recordings-dir.
bool valid_recording_name(std::string_view name);

}  // namespace deckhand::station
