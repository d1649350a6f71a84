// Scenario files (data/scenarios/*.yaml): what users write to describe a run.
//
//   name: case1_lateral
//   description: "..."
//   notes: "..."                     # optional, copied into the output sidecar's notes
//   vehicle: seahawk_dltv            # a known vehicle, or a path to a vehicle file
//   duration_s: 14.0
//   output_rate_hz: 50.0
//   initial: {heading_deg: 0.0, castor_deg: 0.0, claw_x_m: 0.0, claw_y_m: 0.0}
//   castor_locked: false
//   deck_mu: 0.90                    # number | dry | wet | {table: [[t_s, mu], ...]} | {csv: f.csv, column: deck_mu}
//   drive:                           # claw: the claw follows the trajectory exactly
//     mode: claw
//     start_s: 1.0                   # legs are relative moves, one after the other
//     ramp_s: 0.3                    # velocity ramp at each leg's start and end (default 0.3 s)
//     legs:
//       - {dx_m: 0.0, dy_m: 0.4, speed_mps: 0.1, hold_s: 3.0}   # or duration_s instead of speed_mps
//     # or  csv: claw.csv            # columns time_s, claw_x_m, claw_y_m (used as given, linear)
//     # Leg timing: a leg lasts its duration_s, or distance / speed_mps, exactly as written
//     # (so the data sheet's times hold); the claw speed blends in and out with a smoothstep
//     # over ramp_s at both ends and cruises at distance / (duration - ramp_s) in between
//     # (0.4 m in 4 s with 0.3 s ramps: 0.108 m/s instead of 0.1). Each leg starts and
//     # ends at rest and reaches its end point exactly at its end time. ramp_s: 0 gives the
//     # old constant-speed legs (velocity steps); a leg shorter than 2 ramp_s is an error.
//   # drive: {mode: command, commands: [{t_s: 1.0, vx_mps: 0.0, vy_mps: 0.1}, ...]}   # or csv: (rsd_cmd_vx_mps, rsd_cmd_vy_mps)
//   deck_motion:                     # optional
//     roll:  [{amplitude_deg: 6.0, period_s: 9.0, phase_deg: 0.0}]
//     pitch: [{amplitude_deg: 2.0, period_s: 7.0}]
//     heave_accel: [{amplitude_mps2: 0.5, period_s: 8.0}]    # deck acceleration, z down
//     # csv: deck.csv                # columns time_s, deck_roll_deg, deck_pitch_deg
//   brakes: {left_Nm: 0.0, right_Nm: 0.0}                    # optional constant brake torques
//   tires: {main: mf, tail: mf, transient: true}             # optional (these are the defaults)
//   effects: "+turn_slip,-castor_friction"                   # optional switches, relative to the default
//   effect_parameters: {castor_friction: {torque_Nm: 120.0}} # optional
//   effect_channels: {sensor_bias: probe_fy_N}               # optional
//
// Relative paths are against the scenario file's folder. Errors: SimFileError naming
// the file, line and key (missing, unknown, wrong type, non-finite, out of range).
#pragma once

#include <map>
#include <string>

#include "deckhand/sim_core/model/helicopter_model.hpp"
#include "deckhand/sim_core/model/input_schedule.hpp"

namespace deckhand::sim_core {

struct Scenario {
  std::string name;
  std::string description;
  std::string notes;                     // free text for the sidecar (optional)
  std::string source;                    // the scenario file
  std::string vehicle;                   // as written
  std::string vehicle_file;              // resolved path
  double duration_s = 0.0;
  double output_rate_hz = 50.0;
  InitialConditions initial;
  bool castor_locked = false;
  std::string deck_mu_text;              // how deck_mu was given (for the sidecar)
  double deck_mu_nominal = 0.0;          // constant value, or the first value of a varying mu
  InputSchedule inputs;
  double claw_ramp_s = 0.0;              // velocity ramp of scripted claw legs (drive.ramp_s)
  std::string tire_main = "mf";
  std::string tire_tail = "mf";
  bool transient = true;
  std::string effects;                   // switches relative to the default
  std::map<std::string, std::map<std::string, double>> effect_parameters;
  std::map<std::string, std::string> effect_channels;
};

// deck mu values for `dry` / `wet` come from the vehicle file (loaded here).
Scenario load_scenario_file(const std::string& path);

// A scenario named from outside (SimControl LOAD_SCENARIO, a station): a relative path of a
// .yaml file inside `dir`, without ".." (a remote command cannot reach other files).
// Throws std::invalid_argument saying why the name is refused or the file is missing.
std::string resolve_scenario_in(const std::string& dir, const std::string& name);

}  // namespace deckhand::sim_core
