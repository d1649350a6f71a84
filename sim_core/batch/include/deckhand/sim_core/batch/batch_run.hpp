// Batch runs (README.md, docs/coupling.md: single process, no DDS, as fast as possible): a scenario
// plus run options -> vehicle, effects, tire models, model, CVODE -> output table and
// run info. What `deckhand run`, the benchmarks, the tests and the workbench call.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "deckhand/sim_core/effects/effect_set.hpp"
#include "deckhand/sim_core/integration/cvode_integrator.hpp"
#include "deckhand/sim_core/io/result_writer.hpp"
#include "deckhand/sim_core/io/scenario_file.hpp"
#include "deckhand/sim_core/model/helicopter_model.hpp"
#include "deckhand/sim_core/model/output_table.hpp"
#include "deckhand/tire_model/vehicle_tires.hpp"
#include "deckhand/tire_model/wheel_models.hpp"

namespace deckhand::sim_core {

// How vehicle and tires are coupled (docs/coupling.md).
//  kMonolithic: the tires inside the vehicle's right-hand side, one CVODE system (batch default).
//  kFrame: the frame seam the distributed processes use, run in one process: every frame the
//    tire side steps on the frame's kinematics, the vehicle integrates with that answer held.
enum class Coupling { kMonolithic, kFrame };

struct RunOptions {
  Coupling coupling = Coupling::kMonolithic;
  double frame_hz = 1000.0;                    // kFrame only; the output interval must be whole frames
  bool frame_sensitivity = true;               // kFrame: linearise the held force (false: plain hold)
  std::optional<std::string> tire_model;       // both axles (overrides the scenario)
  std::optional<bool> transient;
  std::string effects;                         // "+a,-b" applied after the scenario's switches
  std::vector<std::tuple<std::string, std::string, double>> effect_parameters;  // (effect, parameter, value)
  IntegratorSettings integrator;
  std::optional<double> output_rate_hz;
  std::optional<double> duration_s;
};

struct RunResult {
  OutputTable table;
  IntegrationResult integration;
  RunInfo info;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;               // simulated seconds per wall second
  int castor_flips = 0;                        // swings of the castor through +-90 deg
};

// Everything fixed before the integration: the vehicle, the effects and the configured
// model switches and tire data.
struct PreparedRun {
  VehicleParams vehicle;
  ModelConfig config;
  std::unique_ptr<EffectSet> effects;
  std::string tire_main, tire_tail;
};

// Loads the vehicle and tire files of the scenario and applies scenario + option switches.
PreparedRun prepare_run(const Scenario& scenario, const RunOptions& options);
// Same with tire data given (tests).
PreparedRun prepare_run(const Scenario& scenario, const RunOptions& options, const VehicleParams& vehicle,
                        const tire_model::TireData& main_tire, const tire_model::TireData& tail_tire);

// The tire models of a prepared run, owned (the one place the three-wheel set is built).
struct TireModels {
  tire_model::WheelModels wheels;   // left main, right main (mirrored), tail
  TireSet set;                      // pointers into `wheels`
};
TireModels build_tire_models(const PreparedRun& prepared);
// The tire side of a prepared run's tires (what tire_service holds per vehicle).
tire_model::VehicleTires make_tire_side(const PreparedRun& prepared, const TireSet& tires, bool with_sensitivity = true);

// Runs with the given tire models (built from prepared.config's tire data by the caller).
RunResult run_with_tires(const Scenario& scenario, const PreparedRun& prepared, const TireSet& tires,
                         const RunOptions& options);

// Builds the registry's tire models (tire_model/model_registry.hpp) and runs.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

// Frames per output interval of a frame-coupled run (the output times fall on frame
// boundaries); throws std::invalid_argument when the frame rate is not a whole multiple.
long frames_per_output(double frame_hz, double output_rate_hz);

// What produced a run, for its sidecar (the integrator statistics and wall time are the caller's).
RunInfo make_run_info(const Scenario& scenario, const PreparedRun& prepared, const RunOptions& options);

// Output channel names, in CSV order, and the row for one output time: time_s and the
// catalogue channels the run writes under `drive` (measurement::run_columns), filled by the
// catalogue's accessors (batch_channels.hpp). The row does not allocate once its capacity
// holds a row.
std::vector<std::string> output_channel_names(DriveMode drive);
void fill_output_row(double t_s, const double* x, const ModelOutputs& o, DriveMode drive, std::vector<double>& row);

// Number of castor swings through +-90 deg (from trailing aft to trailing forward or back),
// with a hysteresis of kCastorFlipHysteresis on cos(castor).
int count_castor_flips(const std::vector<double>& castor_deg);

}  // namespace deckhand::sim_core
