// export_measurement(): a recorded run (MCAP written by deckhand record / launch --record) to
// the measurement file pair (docs/measurement_format.md: <stem>.csv + <stem>.yaml), so that a
// live distributed run goes into `deckhand compare` / `diagnose` like a batch run.
//
// Rows: one per VehicleState sample of `vehicle_id` whose step is a whole multiple of the
// output interval (the scenario's output rate unless given), time_s = sim time since the first
// exported sample (a measurement starts at 0). Columns: the channels of
// docs/measurement_format.md (claw, deck attitude and mu, probe force, heading, castor,
// position, lateral tire deflections, normal loads) from VehicleState and, for the
// deflections, the TireForces answer to the same step; in command
// drive (VehicleState.claw_drive false) also rsd_cmd_vx/vy from the RsdCommand in force. Angles in
// degrees, castor wrapped to (-180, 180].
// Sidecar: what produced the run, from the scenario (the recording's channel metadata
// `scenario`, or options.scenario_path): vehicle, drive, deck_mu, castor lock, effects, tires;
// the initial state from the first exported sample.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace deckhand::record_export {

struct ExportOptions {
  std::string scenario_path;             // empty: the recording's channel metadata "scenario"
  std::uint32_t vehicle_id = 1;
  std::optional<double> output_rate_hz;  // empty: the scenario's
  std::string tire_model;                // as the run used them (sidecar only)
  std::string effects;
};

struct ExportSummary {
  std::size_t rows = 0;
  std::uint64_t first_step = 0, last_step = 0;
  std::uint64_t missing_tire_answers = 0;   // exported rows without a TireForces of their step (empty cells)
  std::uint64_t missing_steps = 0;          // output steps between first and last with no VehicleState
  std::string scenario;
  std::string describe() const;
};

// Throws std::runtime_error naming the file when the recording holds no VehicleState of the
// vehicle, the scenario is unknown, or a message does not decode; mcap::McapError for a damaged
// file. Writes `csv_path` and its sidecar directly (the CLI stages them under temporary names).
ExportSummary export_measurement(const std::string& mcap_path, const std::string& csv_path,
                                 const ExportOptions& options = {});

}  // namespace deckhand::record_export
