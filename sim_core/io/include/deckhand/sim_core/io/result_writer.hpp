// Writes a run as a measurement file pair (docs/measurement_format.md): <stem>.csv with the
// output table (time_s first, `<channel>_<unit>` columns, full double precision) and the
// YAML sidecar <stem>.yaml (vehicle, drive, initial, deck_mu, castor_locked, inputs, and
// what produced it: the effects in the model with their parameters, the tire models, the
// integrator method, tolerances and statistics).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "deckhand/sim_core/integration/cvode_integrator.hpp"
#include "deckhand/sim_core/model/output_table.hpp"

namespace deckhand::sim_core {

struct RunInfo {
  std::string scenario;
  std::string vehicle;
  std::string drive;                      // claw | command
  double heading_deg = 0.0, castor_deg = 0.0, claw_x_m = 0.0, claw_y_m = 0.0;
  double deck_mu = 0.0;
  bool castor_locked = false;
  std::vector<std::string> inputs;        // input columns of the CSV
  std::vector<std::string> effects;       // effects in the model
  std::map<std::string, std::map<std::string, double>> effect_parameters;  // of the active effects
  std::map<std::string, std::string> effect_channels;
  std::string tire_main, tire_tail;
  bool transient = true;
  std::string coupling = "monolithic";    // monolithic | frame (docs/coupling.md)
  double frame_hz = 0.0;                  // frame coupling only
  double rtol = 0.0, atol = 0.0;
  IntegratorStats stats;
  double wall_time_s = 0.0;
  std::string notes;                      // the scenario's notes (appended to the sidecar's notes)
};

// Path of the sidecar of a CSV path (same stem, .yaml).
std::string sidecar_path(const std::string& csv_path);

// Throws std::runtime_error if a file cannot be written or the table holds a non-finite value.
void write_run(const std::string& csv_path, const OutputTable& table, const RunInfo& info);

}  // namespace deckhand::sim_core
